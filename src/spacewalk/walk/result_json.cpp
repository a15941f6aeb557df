#include <spacewalk/walk/result_json.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/mesh_record.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sw::walk {

nlohmann::json vec_json(const Eigen::Ref<const Vec>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json mat_json(const Mat& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) rows.push_back(vec_json(m.row(i).transpose()));
  return rows;
}

namespace {

nlohmann::json where_json(const SimplexPoint& p, const Vec& point, const Vec& dir) {
  return {{"face", p.simplex},
          {"barycentric", vec_json(p.bary)},
          {"point", vec_json(point)},
          {"direction", vec_json(dir)}};
}

}  // namespace

nlohmann::json trace_to_json(const WalkResult& r) {
  const int k = r.simplex_dimension;
  if (k < 1 || k > 3)
    throw ArgumentError("a walk result of simplex dimension " + std::to_string(k) +
                        " (1, 2 or 3 expected)");
  nlohmann::json j;
  j["dimension"] = r.dimension;
  // The surface JSON predates the other K and has no simplex_dimension key (README.md).
  if (k != 2) j["simplex_dimension"] = k;
  j["start"] = where_json(r.start, r.start_point, r.start_direction);
  j["end"] = where_json(r.end, r.end_point, r.end_direction);
  j["length"] = r.length;
  j["requested_length"] = r.requested_length;
  j["crossings"] = r.crossings;
  j["vertex_hits"] = r.vertex_hits;
  j["stopped"] = to_string(r.stopped);
  j["holonomy_angle"] =
      r.holonomy_angle ? nlohmann::json(*r.holonomy_angle) : nlohmann::json(nullptr);
  if (k == 1) {
    j["branch_choices"] = r.branch_choices;
    j["turning_angle"] = r.turning_angle;
    j["curve_mode"] = r.curve_mode;
    j["frenet"] = r.frenet;
    j["nd_choice"] = r.nd_choice;
  } else if (k == 2) {
    j["reflections"] = r.reflections;
    j["non_manifold_crossings"] = r.non_manifold_crossings;
  } else {
    j["edge_hits"] = r.edge_hits;
    std::string events;
    events.reserve(r.path.events.size());
    for (PathEvent e : r.path.events) events.push_back(static_cast<char>(e));
    j["events"] = std::move(events);
  }
  nlohmann::json path = nlohmann::json::array();
  for (const auto& x : r.path) path.push_back(vec_json(x));
  j["path"] = std::move(path);
  j["path_faces"] = r.path.simplices;
  j["frame"] = r.has_frame ? mat_json(r.frame.rotation) : nlohmann::json(nullptr);
  if (!r.frames.empty()) {
    nlohmann::json fs = nlohmann::json::array();
    for (const Mat& f : r.frames) fs.push_back(mat_json(f));
    j["frames"] = std::move(fs);
  }
  if (r.mesh) j["mesh"] = mesh_record_json(*r.mesh);
  return j;
}

nlohmann::json family_to_json(const FamilyResult& fr) {
  nlohmann::json j;
  j["paths"] = nlohmann::json::array();
  for (const auto& p : fr.paths) j["paths"].push_back(trace_to_json(p));
  j["stats"] = {{"crossings", fr.crossings},
                {"seconds", fr.seconds},
                {"threads", fr.threads},
                {"worker_cpu_seconds", fr.cpu_seconds}};
  if (fr.mesh) j["mesh"] = mesh_record_json(*fr.mesh);
  return j;
}

}  // namespace sw::walk
