// The vocabulary every K shares: one result type and its JSON (the documented keys, for
// curves, surfaces and 3-manifolds), and locating an ambient point on a complex of any K.
// Oracles: the key lists of README.md ("spacewalk trace --format json keys") and
// docs/curves-and-volumes.md ("JSON keys"), checked against both the output and the docs;
// exact geometry of points placed on known simplices.
#include <spacewalk/core/error.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/volume.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace sw;
using namespace sw::walk;

namespace {

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

std::string read_doc(const std::string& relative) {
  std::ifstream in(std::string(SPACEWALK_TEST_DIR) + "/../" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The keys every K writes (README.md, "spacewalk trace --format json keys (stable)"), the
// ones each K adds (README.md for surfaces, docs/curves-and-volumes.md for curves and
// 3-manifolds), and the keys of `start` / `end`.
const std::set<std::string> kCommon = {
    "dimension",   "start",   "end",  "length",     "requested_length", "crossings",
    "vertex_hits", "stopped", "path", "path_faces", "holonomy_angle",   "frame"};
const std::set<std::string> kSurface = {"reflections", "non_manifold_crossings"};
const std::set<std::string> kCurve = {"simplex_dimension", "branch_choices", "turning_angle",
                                      "curve_mode",        "frenet",         "nd_choice"};
const std::set<std::string> kVolume = {"simplex_dimension", "edge_hits", "events"};
const std::set<std::string> kWhere = {"face", "barycentric", "point", "direction"};

std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

void expect_documented(const std::set<std::string>& ks, const std::string& doc,
                       const std::string& name) {
  for (const std::string& k : ks)
    EXPECT_NE(doc.find("`" + k + "`"), std::string::npos) << name << " does not document " << k;
}

void expect_where(const nlohmann::json& j, size_t n, size_t bary) {
  for (const char* w : {"start", "end"}) {
    EXPECT_EQ(keys(j[w]), kWhere) << w;
    EXPECT_EQ(j[w]["point"].size(), n) << w;
    EXPECT_EQ(j[w]["direction"].size(), n) << w;
    EXPECT_EQ(j[w]["barycentric"].size(), bary) << w;
  }
}

}  // namespace

TEST(WalkVocabulary, DocumentedKeysAreInTheDocs) {
  const std::string readme = read_doc("README.md");
  const std::string volumes = read_doc("docs/curves-and-volumes.md");
  ASSERT_FALSE(readme.empty());
  ASSERT_FALSE(volumes.empty());
  expect_documented(with(with(kCommon, kSurface), {"frames"}), readme, "README.md");
  expect_documented(with(with(with(kCommon, kCurve), kVolume), {"frames"}), volumes,
                    "docs/curves-and-volumes.md");
}

TEST(WalkVocabulary, SurfaceJsonHasTheDocumentedKeys) {
  const auto c = SimplicialComplex::build(shapes::make_shape("torus"));
  const WalkMesh wm(c);
  TraceOptions o;
  o.length = 3;
  o.compute_frame = true;
  const WalkResult r = trace_geodesic(wm, {0, Vec3(0.3, 0.3, 0.4)}, Vec2(1, 0), o);
  EXPECT_EQ(r.simplex_dimension, 2);
  const nlohmann::json j = trace_to_json(r);
  EXPECT_EQ(keys(j), with(kCommon, kSurface));
  expect_where(j, 3, 3);
  EXPECT_EQ(j["path"].size(), j["path_faces"].size() + 1);
  EXPECT_EQ(j["frame"].size(), 3u);
  o.record_frames = true;
  const nlohmann::json jf = trace_to_json(trace_geodesic(wm, {0, Vec3(1, 1, 1)}, Vec2(1, 0), o));
  EXPECT_EQ(keys(jf), with(with(kCommon, kSurface), {"frames"}));
  EXPECT_EQ(jf["frames"].size(), size_t(jf["crossings"].get<long long>()));
  // Without a frame the key stays, null (README.md: "frame ... null without one").
  o.compute_frame = o.record_frames = false;
  EXPECT_TRUE(
      trace_to_json(trace_geodesic(wm, {0, Vec3(1, 1, 1)}, Vec2(1, 0), o))["frame"].is_null());
}

TEST(WalkVocabulary, CurveJsonHasTheDocumentedKeys) {
  const auto c = SimplicialComplex::build(shapes::make_shape("torus-knot"));
  CurveWalkOptions o;
  const WalkResult r = walk_curve(c, {2, 0.3}, 2.0, o);
  EXPECT_EQ(r.simplex_dimension, 1);
  const nlohmann::json j = trace_to_json(r);
  EXPECT_EQ(keys(j), with(kCommon, kCurve));
  expect_where(j, 3, 2);
  // The start parameter t = 0.3 of segment 2 is written as barycentrics (1 − t, t).
  EXPECT_EQ(j["start"]["face"], 2);
  EXPECT_DOUBLE_EQ(j["start"]["barycentric"][0].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j["start"]["barycentric"][1].get<double>(), 0.3);
  EXPECT_EQ(j["simplex_dimension"], 1);
  EXPECT_EQ(j["curve_mode"], "3d-3d");
  o.record_frames = true;
  EXPECT_EQ(keys(trace_to_json(walk_curve(c, {2, 0.3}, 2.0, o))),
            with(with(kCommon, kCurve), {"frames"}));
}

TEST(WalkVocabulary, VolumeJsonHasTheDocumentedKeys) {
  const auto c = SimplicialComplex::build(shapes::make_shape("s3:res=3"));
  const VolumeWalker w(c);
  VolumeStart st;
  st.tet = 0;
  st.barycentric = Vec4(0.1, 0.2, 0.3, 0.4);
  st.direction = Vec4(1, 0.3, 0.2, 0.1);
  VolumeWalkOptions o;
  const WalkResult r = w.walk(st, 2.0, o);
  EXPECT_EQ(r.simplex_dimension, 3);
  const nlohmann::json j = trace_to_json(r);
  EXPECT_EQ(keys(j), with(kCommon, kVolume));
  expect_where(j, 4, 4);
  // One event letter per path point after the start (docs/curves-and-volumes.md).
  EXPECT_EQ(j["events"].get<std::string>().size() + 1, j["path"].size() - 1);
  o.record_frames = true;
  EXPECT_EQ(keys(trace_to_json(w.walk(st, 2.0, o))), with(with(kCommon, kVolume), {"frames"}));
}

TEST(WalkVocabulary, ResultOfAnotherKIsRefused) {
  WalkResult r;
  r.simplex_dimension = 4;
  EXPECT_THROW(trace_to_json(r), ArgumentError);
}

// A point on a known simplex is found there, with its barycentrics, for every K; a point
// off a curve or surface goes to its nearest point.
TEST(WalkVocabulary, LocateFindsThePointOnEveryK) {
  // K = 1: a circle of radius 2 in the plane (a polygon of 64 vertices).
  MeshData curve;
  curve.N = 2;
  const int m = 64;
  for (int i = 0; i < m; ++i) {
    curve.positions.push_back(2 * std::cos(2 * M_PI * i / m));
    curve.positions.push_back(2 * std::sin(2 * M_PI * i / m));
    curve.simplices.push_back(i);
    curve.simplices.push_back((i + 1) % m);
  }
  curve.K = 1;
  const auto circle = SimplicialComplex::build(curve);
  const Vec a = circle.position(5), b = circle.position(6);
  const SimplexPoint on = locate(circle, 0.75 * a + 0.25 * b);
  EXPECT_EQ(on.simplex, 5);
  EXPECT_NEAR(on.bary[0], 0.75, 1e-12);
  EXPECT_NEAR(on.bary[1], 0.25, 1e-12);
  // From outside, along the bisector of segment 5: its midpoint is the nearest point.
  const SimplexPoint off = locate(circle, 3.0 * (a + b).normalized());
  EXPECT_EQ(off.simplex, 5);
  EXPECT_NEAR(off.bary[1], 0.5, 1e-12);

  // K = 2: a point inside a triangle, and one above it (nearest = its foot).
  const auto torus = SimplicialComplex::build(shapes::make_shape("torus"));
  const auto s = torus.simplex(17);
  const Vec p =
      0.2 * torus.position(s[0]) + 0.3 * torus.position(s[1]) + 0.5 * torus.position(s[2]);
  const SimplexPoint in = locate(torus, p);
  EXPECT_EQ(in.simplex, 17);
  EXPECT_NEAR(in.bary[0], 0.2, 1e-9);
  EXPECT_NEAR(in.bary[2], 0.5, 1e-9);

  // K = 3: inside a tetrahedron of s3; off every tetrahedron (the origin) it is refused.
  const auto s3 = SimplicialComplex::build(shapes::make_shape("s3:res=3"));
  const auto t = s3.simplex(40);
  const Vec q = 0.1 * s3.position(t[0]) + 0.2 * s3.position(t[1]) + 0.3 * s3.position(t[2]) +
                0.4 * s3.position(t[3]);
  const SimplexPoint vol = locate(s3, q);
  EXPECT_EQ(vol.simplex, 40);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(vol.bary[i], 0.1 * (i + 1), 1e-9) << i;
  EXPECT_THROW(locate(s3, Vec::Zero(4)), ArgumentError);
  // The wrong size and non-finite points are refused on every K.
  EXPECT_THROW(locate(circle, Vec::Zero(3)), ArgumentError);
  EXPECT_THROW(locate(torus, Vec3(NAN, 0, 0)), ArgumentError);
}

// The completion of a partial orthonormal set of rows: unit, orthogonal to the rows given,
// along the coordinate axis that is most outside their span.
TEST(WalkVocabulary, AxisCompletionIsOrthonormal) {
  Mat f = Mat::Zero(5, 5);
  f.row(0) = Vec(Vec::Ones(5)).normalized().transpose();
  Vec r1(5);
  r1 << 1, -1, 0, 0, 0;
  f.row(1) = r1.normalized().transpose();
  for (int k = 2; k < 5; ++k) f.row(k) = axis_completion(f, k).transpose();
  EXPECT_LT((f * f.transpose() - Mat::Identity(5, 5)).cwiseAbs().maxCoeff(), 1e-12);
  // Rows e0, e1 given: the completion is ±e2 (the first axis with a full residual).
  Mat g = Mat::Zero(3, 3);
  g(0, 0) = 1;
  g(1, 1) = 1;
  EXPECT_NEAR(std::abs(axis_completion(g, 2)(2)), 1.0, 1e-15);
}
