#include <spacewalk/io/info_json.hpp>

#include <cmath>
#include <vector>

namespace sw::io {

namespace {

std::vector<double> to_std(const Vec& v) {
  return {v.data(), v.data() + v.size()};
}

}  // namespace

nlohmann::json info_to_json(const SimplicialComplex& c, const TopologyInfo& t) {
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
  return j;
}

nlohmann::json info_to_json(const SimplicialComplex& c) {
  return info_to_json(c, compute_topology(c));
}

}  // namespace sw::io
