// `spacewalk info MESH [--json] [--weld [TOL]]`: topology and metric summary of a file or built-in
// shape.
#include "command.hpp"

#include <spacewalk/io/info_json.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

namespace {

struct InfoArgs {
  std::string mesh;
  bool json = false;
  bool homogeneous = false;
  sw::cli::WeldOption weld;
};

std::string plural(long long n, const std::string& one, const std::string& many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

std::string vec_str(const sw::Vec& v) {
  std::string s = "(";
  for (int i = 0; i < v.size(); ++i) s += fmt::format("{}{:.6g}", i ? ", " : "", v[i]);
  return s + ")";
}

void print_text(const sw::SimplicialComplex& c, const sw::TopologyInfo& t, long long near) {
  static const char* kind[] = {"", "curve", "surface", "3-manifold"};
  static const char* facet[][2] = {
      {"", ""}, {"end point", "end points"}, {"edge", "edges"}, {"triangle", "triangles"}};
  const int k = t.simplex_dimension;
  fmt::print("{}\n", c.name());
  fmt::print("  {} ({}-simplices) in R^{}\n", kind[k], k, t.dimension);
  const auto type = sw::io::surface_type(t);
  if (!type.is_null()) fmt::print("  type                  {}\n", type.get<std::string>());
  fmt::print(
      "  vertices     {}{}\n", t.vertices,
      t.isolated_vertices ? fmt::format(" (+{} isolated, ignored)", t.isolated_vertices) : "");
  fmt::print("  edges        {}\n", t.edges);
  if (k >= 2) fmt::print("  triangles    {}\n", t.faces);
  if (k == 3) fmt::print("  tetrahedra   {}\n", t.tetrahedra);
  fmt::print("  Euler characteristic  {}\n", t.euler_characteristic);
  fmt::print("  components            {}\n", t.components);
  if (t.boundary_facets == 0)
    fmt::print("  boundary              none\n");
  else
    fmt::print("  boundary              {} in {}\n",
               plural(t.boundary_facets, facet[k][0], facet[k][1]),
               plural(t.boundary_components, "component", "components"));
  // Orientability is a property of manifolds; across a facet of 3+ simplices it is undefined.
  fmt::print("  orientable            {}\n", !t.manifold    ? "n/a (not a manifold)"
                                             : t.orientable ? "yes"
                                                            : "no");
  fmt::print(
      "  manifold              {}\n",
      t.manifold
          ? std::string("yes")
          : fmt::format("no ({}, {})",
                        plural(t.nonmanifold_facets, "non-manifold facet", "non-manifold facets"),
                        plural(t.nonmanifold_vertices, "pinched vertex", "pinched vertices")));
  if (t.genus)
    fmt::print("  {}  {}\n", t.orientable ? "genus               " : "demigenus (crosscaps)",
               *t.genus);
  if (k == 2)
    fmt::print(
        "  total angle deficit   {:.12g}  (Gauss–Bonnet 2πχ = {:.12g}, difference {:.2e}{})\n",
        t.total_angle_deficit, t.gauss_bonnet_expected,
        std::abs(t.total_angle_deficit - t.gauss_bonnet_expected),
        t.manifold ? "" : "; not expected to hold on a non-manifold mesh");
  fmt::print("  bounding box          {} .. {}\n", vec_str(t.bbox_min), vec_str(t.bbox_max));
  fmt::print("  mean edge length      {:.6g}\n", t.mean_edge_length);
  if (c.num_welded_vertices() || c.num_collapsed_simplices())
    fmt::print("  welding               {} merged, {} collapsed and removed\n",
               plural(c.num_welded_vertices(), "vertex", "vertices"),
               plural(c.num_collapsed_simplices(), "simplex", "simplices"));
  if (near > 0)
    fmt::print("  note: {} within the default weld distance of another; --weld merges them\n",
               plural(near, "vertex lies", "vertices lie"));
}

}  // namespace

SW_COMMAND("info",
           "Describe a mesh: counts, Euler characteristic, boundary, orientability, Gauss–Bonnet",
           10, [](CLI::App& sub) {
             auto a = std::make_shared<InfoArgs>();
             sub.add_option("mesh", a->mesh, "file or built-in shape (NAME or NAME:key=value,...)")
                 ->required();
             sub.add_flag("--json", a->json, "print JSON (keys documented in the README)");
             sub.add_flag("--homogeneous", a->homogeneous,
                          "4OFF: read the 4th coordinate as a homogeneous divisor");
             sw::cli::add_weld_option(sub, a->weld);
             return [a]() -> int {
               sw::io::ReadOptions ro;
               ro.homogeneous_4off = a->homogeneous;
               sw::MeshData data = sw::open_mesh_data(a->mesh, ro);
               if (data.name.empty()) data.name = a->mesh;
               const auto c =
                   sw::SimplicialComplex::build(std::move(data), sw::cli::build_options(a->weld));
               // Without --weld: how many vertices the default weld would merge, so a file
               // with seams printed to a few digits is not silently read as having holes.
               const long long near = a->weld.on ? 0 : sw::io::count_near_coincident(c);
               const auto t = sw::compute_topology(c);
               if (a->json)
                 std::cout << sw::io::info_to_json(c, t, near).dump(2) << "\n";
               else
                 print_text(c, t, near);
               return 0;
             };
           });
