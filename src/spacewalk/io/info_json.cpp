#include <spacewalk/io/info_json.hpp>

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace sw::io {

namespace {

std::vector<double> to_std(const Vec& v) {
  return {v.data(), v.data() + v.size()};
}

std::string plural(long long n, const std::string& one, const std::string& many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

}  // namespace

// The name of the topological type, when the invariants determine it: a connected
// manifold surface is fixed by orientability, χ and the number b of boundary circles
// (classification of compact surfaces; capping the circles gives χ + b); a connected
// manifold curve is a circle or an arc. Null otherwise.
nlohmann::json surface_type(const TopologyInfo& t) {
  if (t.simplices == 0 || t.components != 1 || !t.manifold) return nullptr;
  const long long b = t.boundary_components;
  if (t.simplex_dimension == 1) return b == 0 ? "circle" : "arc";
  if (t.simplex_dimension != 2) return nullptr;
  const long long capped = t.euler_characteristic + b;  // χ of the closed surface
  std::string name;
  if (t.orientable) {
    if ((2 - capped) % 2 != 0 || capped > 2) return nullptr;
    const long long g = (2 - capped) / 2;
    if (g == 0 && b == 0) return "sphere";
    if (g == 1 && b == 0) return "torus";
    if (g == 0 && b == 1) return "disk";
    if (g == 0 && b == 2) return "annulus";
    name = fmt::format("genus-{} orientable surface", g);
  } else {
    const long long k = 2 - capped;  // crosscaps
    if (k < 1) return nullptr;
    if (k == 1 && b == 0) return "RP^2 (projective plane)";
    if (k == 2 && b == 0) return "Klein bottle";
    if (k == 1 && b == 1) return "Möbius strip";
    name = fmt::format("non-orientable surface with {}", plural(k, "crosscap", "crosscaps"));
  }
  if (b > 0) name += fmt::format(", {}", plural(b, "boundary circle", "boundary circles"));
  return name;
}

nlohmann::json info_to_json(const SimplicialComplex& c, const TopologyInfo& t,
                            long long near_coincident) {
  nlohmann::json j;
  j["name"] = c.name();
  j["dimension"] = t.dimension;
  j["simplex_dimension"] = t.simplex_dimension;
  j["vertices"] = t.vertices;
  j["isolated_vertices"] = t.isolated_vertices;
  j["edges"] = t.edges;
  j["faces"] = t.faces;
  j["tetrahedra"] = t.tetrahedra;
  j["simplices"] = t.simplices;
  j["euler_characteristic"] = t.euler_characteristic;
  j["components"] = t.components;
  j["boundary_facets"] = t.boundary_facets;
  j["boundary_components"] = t.boundary_components;
  j["orientable"] = t.orientable;
  j["manifold"] = t.manifold;
  j["nonmanifold_facets"] = t.nonmanifold_facets;
  j["nonmanifold_vertices"] = t.nonmanifold_vertices;
  j["genus"] = t.genus ? nlohmann::json(*t.genus) : nlohmann::json(nullptr);
  if (t.simplex_dimension == 2) {
    j["total_angle_deficit"] = t.total_angle_deficit;
    j["gauss_bonnet_expected"] = t.gauss_bonnet_expected;
    j["gauss_bonnet_error"] = std::abs(t.total_angle_deficit - t.gauss_bonnet_expected);
  }
  j["bbox_min"] = to_std(t.bbox_min);
  j["bbox_max"] = to_std(t.bbox_max);
  j["mean_edge_length"] = t.mean_edge_length;
  j["welded_vertices"] = c.num_welded_vertices();
  j["collapsed_simplices"] = c.num_collapsed_simplices();
  j["surface_type"] = surface_type(t);
  j["near_coincident_vertices"] = near_coincident;
  return j;
}

long long count_near_coincident(const SimplicialComplex& c) {
  return c.num_vertices() > 0 ? count_weld_merges(c, default_weld_tolerance(c)) : 0;
}

nlohmann::json info_to_json(const SimplicialComplex& c) {
  return info_to_json(c, compute_topology(c), count_near_coincident(c));
}

}  // namespace sw::io
