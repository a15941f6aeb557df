#include <spacewalk/core/error.hpp>
#include <spacewalk/render/scene_io.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace sw::render {
namespace {

using json = nlohmann::json;

json load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ParseError(file.string(), 0, "cannot open");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw ParseError(file.string(), 0, fmt::format("invalid JSON: {}", e.what()));
  }
}

Polyline to_polyline(const json& pts, const std::string& f, size_t& total) {
  Polyline p;
  if (!pts.is_array()) throw ParseError(f, 0, "a path must be an array of points");
  p.dimension = 0;
  for (auto& q : pts) {
    if (!q.is_array() || q.empty())
      throw ParseError(f, 0, "a path point must be a non-empty array of numbers");
    if (p.dimension == 0) p.dimension = int(q.size());
    if (int(q.size()) != p.dimension) throw ParseError(f, 0, "path points of different dimensions");
    if (++total > kMaxPathPoints)
      throw ParseError(f, 0, fmt::format("more than {} path points", kMaxPathPoints));
    for (auto& x : q) {
      if (!x.is_number()) throw ParseError(f, 0, "a path coordinate is not a number");
      p.points.push_back(x.get<double>());
    }
  }
  return p;
}

}  // namespace

Rgba family_color(size_t i) {
  // Twelve distinct hues, dark enough to read on white and on the light surface colour.
  static const Rgba kPalette[] = {
      {0.84f, 0.15f, 0.16f, 1}, {0.12f, 0.47f, 0.71f, 1}, {0.17f, 0.63f, 0.17f, 1},
      {0.95f, 0.50f, 0.05f, 1}, {0.58f, 0.40f, 0.74f, 1}, {0.55f, 0.34f, 0.29f, 1},
      {0.89f, 0.37f, 0.70f, 1}, {0.60f, 0.60f, 0.05f, 1}, {0.05f, 0.68f, 0.75f, 1},
      {0.10f, 0.10f, 0.45f, 1}, {0.00f, 0.42f, 0.33f, 1}, {0.40f, 0.40f, 0.40f, 1}};
  return kPalette[i % std::size(kPalette)];
}

std::vector<Polyline> read_paths_json(const std::filesystem::path& file) {
  const std::string f = file.string();
  json j = load(file);
  std::vector<Polyline> out;
  size_t total = 0;
  auto add = [&](const json& pts) {
    Polyline p = to_polyline(pts, f, total);
    if (p.size() == 0) return;
    p.color = family_color(out.size());
    if (!out.empty() && out.front().dimension != p.dimension)
      throw ParseError(f, 0, "paths of different dimensions");
    out.push_back(std::move(p));
  };
  if (j.is_object() && j.contains("paths")) {
    if (!j["paths"].is_array()) throw ParseError(f, 0, "\"paths\" must be an array");
    for (auto& t : j["paths"]) {
      if (t.is_object()) {
        if (!t.contains("path")) throw ParseError(f, 0, "a member of \"paths\" has no \"path\"");
        add(t["path"]);
      } else {
        add(t);
      }
    }
  } else if (j.is_object() && j.contains("path")) {
    add(j["path"]);
  } else if (j.is_array()) {
    for (auto& t : j) add(t);
  } else {
    throw ParseError(
        f, 0, "expected a trace {\"path\": ...}, a family {\"paths\": [...]} or an array of paths");
  }
  return out;
}

ViewFrame read_frame_json(const std::filesystem::path& file, Index& face) {
  const std::string f = file.string();
  json j = load(file);
  face = -1;
  if (!j.is_object())
    throw ParseError(f, 0, "expected a JSON object with \"rotation\"/\"origin\" or a trace");
  const json* rows = nullptr;
  const json* origin = nullptr;
  if (j.contains("rotation")) {
    rows = &j["rotation"];
    if (j.contains("origin")) origin = &j["origin"];
    if (j.contains("face") && j["face"].is_number_integer()) face = j["face"].get<Index>();
  } else if (j.contains("frame")) {
    rows = &j["frame"];
    if (j.contains("end") && j["end"].is_object()) {
      if (j["end"].contains("point")) origin = &j["end"]["point"];
      if (j["end"].contains("face") && j["end"]["face"].is_number_integer())
        face = j["end"]["face"].get<Index>();
    }
  } else {
    throw ParseError(f, 0, "no \"rotation\" or \"frame\" in the file");
  }
  if (!rows->is_array() || rows->empty() || rows->size() > 4096)
    throw ParseError(f, 0, "the rotation must be N rows");
  const int n = int(rows->size());
  ViewFrame fr = ViewFrame::identity(n);
  for (int r = 0; r < n; ++r) {
    const json& row = (*rows)[r];
    if (!row.is_array() || int(row.size()) != n)
      throw ParseError(f, 0, fmt::format("rotation row {} must have {} numbers", r, n));
    for (int c = 0; c < n; ++c) {
      if (!row[c].is_number()) throw ParseError(f, 0, "a rotation entry is not a number");
      fr.rotation(r, c) = row[c].get<double>();
    }
  }
  if (!fr.rotation.allFinite()) throw ParseError(f, 0, "the rotation is not finite");
  const double err = orthonormality_error(fr.rotation);
  if (err > kFrameFileOrthonormality)
    throw ParseError(
        f, 0, fmt::format("the rotation is not orthonormal (max |R R^T - I| = {:.3g})", err));
  orthonormalize_rows(fr.rotation);
  if (origin) {
    if (!origin->is_array() || int(origin->size()) != n)
      throw ParseError(f, 0, fmt::format("the origin must have {} numbers", n));
    for (int c = 0; c < n; ++c) {
      if (!(*origin)[c].is_number()) throw ParseError(f, 0, "an origin entry is not a number");
      fr.origin[c] = (*origin)[c].get<double>();
    }
  }
  return fr;
}

}  // namespace sw::render
