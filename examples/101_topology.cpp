// 101: load a mesh (a file or a built-in shape) and print its topology.
//   101_topology [MESH]        e.g. 101_topology torus, 101_topology bunny.off
#include "example_support.hpp"

#include <spacewalk/io/info_json.hpp>
#include <spacewalk/open.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) try {
  const example::Args args =
      example::parse_args(argc, argv, "Print the topology of a mesh", "torus", false);
  const sw::SimplicialComplex mesh = sw::open_mesh(args.mesh);
  const nlohmann::json info = sw::io::info_to_json(mesh);  // what `spacewalk info --json` says
  std::printf("%s: %d-simplices in R^%d\n", mesh.name().c_str(), mesh.simplex_dimension(),
              mesh.ambient_dimension());
  for (const char* key : {"vertices", "edges", "faces", "euler_characteristic", "components",
                          "boundary_components", "orientable", "manifold", "genus", "surface_type"})
    std::printf("  %-22s %s\n", key, info[key].dump().c_str());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "101_topology: %s\n", e.what());
  return 1;
}
