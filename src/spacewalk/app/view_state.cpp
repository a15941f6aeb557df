// The view state as JSON (see session.hpp): what the viewer copies with Ctrl+C, pastes
// with Ctrl+V, and `spacewalk walk` writes to DIR/state.json.
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/scene_io.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace sw::app {
namespace {

// A 3-manifold's view as one word: whole, slice, or the cut-away's shape.
std::string volume_word(const Settings& s) {
  switch (s.volume_view) {
    case VolumeView::kWhole:
      return "whole";
    case VolumeView::kSlice:
      return "slice";
    case VolumeView::kCut:
      break;
  }
  switch (s.cut_shape) {
    case render::CutShape::kBall:
      return "ball";
    case render::CutShape::kGeodesic:
      return "geodesic";
    case render::CutShape::kSlab:
      return "slab";
  }
  return "ball";
}

using json = nlohmann::json;

json mat_json(const Mat& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

Mat json_mat(const json& j, int n, const char* what) {
  if (!j.is_array() || int(j.size()) != n)
    throw ParseError("view state", 0, fmt::format("{} must have {} rows", what, n));
  Mat m(n, n);
  for (int r = 0; r < n; ++r) {
    if (!j[r].is_array() || int(j[r].size()) != n)
      throw ParseError("view state", 0, fmt::format("{} row {} must have {} numbers", what, r, n));
    for (int c = 0; c < n; ++c) {
      if (!j[r][c].is_number())
        throw ParseError("view state", 0, fmt::format("{} has a non-number", what));
      m(r, c) = j[r][c].get<double>();
    }
  }
  if (orthonormality_error(m) > render::kFrameFileOrthonormality)
    throw ParseError("view state", 0, fmt::format("{} is not orthonormal", what));
  orthonormalize_rows(m);
  return m;
}

}  // namespace

json Session::state_json() const {
  json j;
  j["spacewalk_view_state"] = 1;
  j["mesh"] = spec_;
  if (walker_) {
    const walk::SimplexPoint w = walker_->where();
    j["face"] = w.simplex;
    j["barycentric"] = std::vector<double>(w.bary.data(), w.bary.data() + w.bary.size());
    const Vec p = walker_->point();
    j["point"] = std::vector<double>(p.data(), p.data() + p.size());
    j["rotation"] = mat_json(walker_->frame().rotation);
    Vec o = walker_->frame().origin;
    j["origin"] = std::vector<double>(o.data(), o.data() + o.size());
  }
  if (view4_.size()) j["rotation4"] = mat_json(view4_);
  j["global_turn"] = mat_json(global_turn_);
  const Settings& s = settings;
  j["settings"] = {{"push", s.push},
                   {"mode", name_of(walk::kModeNames, s.frame_mode)},
                   {"strategy", s.strategy},
                   {"curve_mode", name_of(walk::kCurveModeNames, s.curve_mode)},
                   {"frenet", s.frenet},
                   {"nd_choice", s.nd_choice},
                   {"orientation", name_of(render::kOrientationNames, s.orientation)},
                   {"shading", name_of(render::kShadingNames, s.shading)},
                   {"projection", name_of(render::kProjectionNames, s.projection)},
                   {"surface", s.surface},
                   {"trail", s.trail},
                   {"depth", s.depth},
                   {"wireframe", s.wireframe},
                   {"tubes", s.tubes},
                   {"inset", s.inset},
                   {"ui", s.ui},
                   {"marker", s.marker},
                   {"eye4", s.eye4},
                   {"distance", s.distance},
                   {"anim_seconds", s.anim_seconds},
                   {"speed", s.speed},
                   {"opacity", s.opacity},
                   {"volume", volume_word(s)},
                   {"cut_radius", s.cut_radius},
                   {"max_crossings", s.max_crossings}};
  return j;
}

void Session::apply_state_json(const json& j) {
  if (!j.is_object() || !j.contains("spacewalk_view_state"))
    throw ParseError("view state", 0,
                     "not a spacewalk view state (no \"spacewalk_view_state\" key)");
  if (j.contains("mesh") && j["mesh"].is_string() && j["mesh"].get<std::string>() != spec_)
    open(j["mesh"].get<std::string>());
  const int n = mesh().ambient_dimension();
  auto get_bool = [](const json& o, const char* k, bool& v) {
    if (o.contains(k) && o[k].is_boolean()) v = o[k].get<bool>();
  };
  auto get_num = [](const json& o, const char* k, double& v, double lo, double hi) {
    if (o.contains(k) && o[k].is_number()) v = std::clamp(o[k].get<double>(), lo, hi);
  };
  if (j.contains("settings") && j["settings"].is_object()) {
    const json& s = j["settings"];
    Settings& t = settings;
    get_bool(s, "push", t.push);
    // Unknown words leave the setting as it was (a state from a newer viewer still pastes).
    auto get_word = [&s](const char* k, const auto& table, auto& v) {
      if (!s.contains(k) || !s[k].is_string()) return;
      if (auto e = value_of(table, s[k].get<std::string>())) v = *e;
    };
    get_word("mode", walk::kModeNames, t.frame_mode);
    if (s.contains("strategy") && s["strategy"].is_number_integer())
      t.strategy = std::clamp(s["strategy"].get<int>(), 1, 3);
    walk::CurveMode curve_mode = t.curve_mode;
    bool frenet = t.frenet;
    get_word("curve_mode", walk::kCurveModeNames, curve_mode);
    get_bool(s, "frenet", frenet);
    if (frenet && curve_mode == walk::CurveMode::kTangent2D)
      throw ParseError("view state", 0,
                       "frenet needs a 3D tangent curve mode: 2d-tangent keeps its projection "
                       "plane fixed (§2)");
    t.curve_mode = curve_mode;
    t.frenet = frenet;
    if (s.contains("nd_choice") && s["nd_choice"].is_number_integer())
      t.nd_choice = std::clamp(s["nd_choice"].get<int>(), 1, 3);
    get_word("orientation", render::kOrientationNames, t.orientation);
    get_word("shading", render::kShadingNames, t.shading);
    get_word("projection", render::kProjectionNames, t.projection);
    get_bool(s, "surface", t.surface);
    get_bool(s, "trail", t.trail);
    get_bool(s, "depth", t.depth);
    get_bool(s, "wireframe", t.wireframe);
    get_bool(s, "tubes", t.tubes);
    get_bool(s, "inset", t.inset);
    get_bool(s, "ui", t.ui);
    get_bool(s, "marker", t.marker);
    get_num(s, "eye4", t.eye4, 0.05, 1e6);
    get_num(s, "distance", t.distance, 0.01, 1e6);
    get_num(s, "anim_seconds", t.anim_seconds, 0.0, 60.0);
    get_num(s, "speed", t.speed, 0.0, 1e6);
    get_num(s, "opacity", t.opacity, 0.0, 1.0);
    if (s.contains("volume")) {
      const std::string w = s["volume"].is_string() ? s["volume"].get<std::string>() : "";
      if (w == "whole") {
        t.volume_view = VolumeView::kWhole;
      } else if (w == "slice") {
        t.volume_view = VolumeView::kSlice;
      } else if (render::parse_cut_shape(w, t.cut_shape)) {
        t.volume_view = VolumeView::kCut;
      } else {
        throw ParseError(
            "view state", 0,
            "volume must be whole, ball, geodesic, slab or slice, not " + s["volume"].dump());
      }
    }
    get_num(s, "cut_radius", t.cut_radius, 0.0, 10.0);
    if (s.contains("max_crossings") && s["max_crossings"].is_number_integer())
      t.max_crossings =
          std::clamp<long long>(s["max_crossings"].get<long long>(), 1, walk::kLargestMaxCrossings);
    apply_settings();
  }
  if (walker_ && j.contains("face") && j.contains("barycentric")) {
    if (!j["face"].is_number_integer() || !j["barycentric"].is_array())
      throw ParseError("view state", 0, "face must be an integer and barycentric an array");
    std::vector<double> b;
    for (auto& x : j["barycentric"]) {
      if (!x.is_number()) throw ParseError("view state", 0, "barycentric has a non-number");
      b.push_back(x.get<double>());
    }
    try {
      place(j["face"].get<Index>(), Eigen::Map<Vec>(b.data(), Index(b.size())));
    } catch (const ArgumentError& e) {
      throw ParseError("view state", 0, e.what());
    }
    if (j.contains("rotation")) walker_->set_rotation(json_mat(j["rotation"], n, "rotation"));
  }
  view4_ = j.contains("rotation4") ? json_mat(j["rotation4"], n, "rotation4") : Mat();
  if (j.contains("global_turn")) {
    Mat g = json_mat(j["global_turn"], 3, "global_turn");
    global_turn_ = g;
  }
  anim_t_ = 1.0;
}

std::string Session::state_string() const {
  return state_json().dump(2);
}

void Session::apply_state_string(const std::string& s) {
  json j;
  try {
    j = json::parse(s);
  } catch (const json::parse_error& e) {
    throw ParseError("view state", 0, fmt::format("invalid JSON: {}", e.what()));
  }
  apply_state_json(j);
}

}  // namespace sw::app
