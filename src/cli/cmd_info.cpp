// `spacewalk info MESH [--json]`: topology and metric summary of a file or built-in shape.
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
  bool weld_flag = false;
  double weld = -1;  // > 0: explicit weld distance
};

std::string vec_str(const sw::Vec& v) {
  std::string s = "(";
  for (int i = 0; i < v.size(); ++i) s += fmt::format("{}{:.6g}", i ? ", " : "", v[i]);
  return s + ")";
}

void print_text(const sw::SimplicialComplex& c, const sw::TopologyInfo& t) {
  static const char* kind[] = {"", "curve", "surface", "3-manifold"};
  fmt::print("{}\n", c.name());
  fmt::print("  {} ({}-simplices) in R^{}\n", kind[t.simplex_dimension], t.simplex_dimension,
             t.dimension);
  fmt::print(
      "  vertices     {}{}\n", t.vertices,
      t.isolated_vertices ? fmt::format(" (+{} isolated, ignored)", t.isolated_vertices) : "");
  fmt::print("  edges        {}\n", t.edges);
  if (t.simplex_dimension >= 2) fmt::print("  triangles    {}\n", t.faces);
  if (t.simplex_dimension == 3) fmt::print("  tetrahedra   {}\n", t.tetrahedra);
  fmt::print("  Euler characteristic  {}\n", t.euler_characteristic);
  fmt::print("  components            {}\n", t.components);
  fmt::print("  boundary              {} facets in {} components\n", t.boundary_facets,
             t.boundary_components);
  fmt::print("  orientable            {}\n", t.orientable ? "yes" : "no");
  fmt::print("  manifold              {}\n",
             t.manifold ? std::string("yes")
                        : fmt::format("no ({} non-manifold facets, {} pinched vertices)",
                                      t.nonmanifold_facets, t.nonmanifold_vertices));
  if (t.genus)
    fmt::print("  {}  {}\n", t.orientable ? "genus               " : "demigenus (crosscaps)",
               *t.genus);
  if (t.simplex_dimension == 2)
    fmt::print(
        "  total angle deficit   {:.12g}  (Gauss–Bonnet 2πχ = {:.12g}, difference {:.2e}{})\n",
        t.total_angle_deficit, t.gauss_bonnet_expected,
        std::abs(t.total_angle_deficit - t.gauss_bonnet_expected),
        t.manifold ? "" : "; not expected to hold on a non-manifold mesh");
  fmt::print("  bounding box          {} .. {}\n", vec_str(t.bbox_min), vec_str(t.bbox_max));
  fmt::print("  mean edge length      {:.6g}\n", t.mean_edge_length);
  if (c.num_welded_vertices() || c.num_collapsed_simplices())
    fmt::print("  welding               {} vertices merged, {} simplices collapsed and removed\n",
               c.num_welded_vertices(), c.num_collapsed_simplices());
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
             sub.add_flag("--weld", a->weld_flag,
                          "merge coincident vertices (within 1e-9 × bbox diagonal)");
             sub.add_option("--weld-tolerance", a->weld,
                            "merge vertices closer than this distance (implies --weld)")
                 ->check(CLI::PositiveNumber);
             return [a, &sub]() -> int {
               sw::OpenOptions opt;
               opt.read.homogeneous_4off = a->homogeneous;
               if (a->weld_flag || a->weld > 0) {
                 opt.build.weld = true;
                 opt.build.weld_tolerance = a->weld > 0 ? a->weld : 0;
               }
               auto c = sw::open_mesh(a->mesh, opt);
               auto t = sw::compute_topology(c);
               if (a->json)
                 std::cout << sw::io::info_to_json(c, t).dump(2) << "\n";
               else
                 print_text(c, t);
               return 0;
             };
           });
