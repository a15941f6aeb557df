// `spacewalk shapes [--json]`: list the built-in manifolds with N, K, parameters, defaults.
#include "command.hpp"

#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/shapes/shapes_json.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace {

// Word-wrap `text` to lines of at most `width` columns, each starting with `indent`.
void print_wrapped(const std::string& text, const std::string& indent, size_t width) {
  std::string line = indent;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(pos, end - pos);
    if (line.size() > indent.size() && line.size() + 1 + word.size() > width) {
      fmt::print("{}\n", line);
      line = indent;
    }
    if (line.size() > indent.size()) line += ' ';
    line += word;
    pos = end + 1;
  }
  if (line.size() > indent.size()) fmt::print("{}\n", line);
}

void print_text() {
  static const char* kKind[] = {"", "curve", "surface", "3-manifold"};
  fmt::print(
      "Built-in shapes: use NAME or NAME:key=value,... wherever a mesh file is accepted\n"
      "(a file of that name wins). Every shape takes res=; chi and orientability are at\n"
      "the defaults.\n");
  for (const auto& s : sw::shapes::list_shapes()) {
    fmt::print("\n{}  ({} in R^{}, {}, chi={}, {})\n", s.name, kKind[s.K], s.N,
               s.closed ? "closed" : "with boundary", s.expected_euler,
               s.orientable ? "orientable" : "non-orientable");
    print_wrapped(s.description, "    ", 96);
    for (const auto& p : s.params)
      fmt::print("    {:<8} = {:<10} {}\n", p.name, p.default_value, p.doc);
  }
  fmt::print("\nfield:PATH[,scale=S][,step=K]  (scalar field as a manifold; docs/formats.md)\n");
  print_wrapped(
      "the graph of a scalar field read from PATH: a 2D image (PGM P2/P5, PNG) becomes the "
      "height surface (x, y, S f) in R^3 (chi=1, a disk), a 3D volume (NRRD raw/ascii/gzip, VTK "
      "STRUCTURED_POINTS) the tetrahedral 3-manifold (x, y, z, S f) in R^4 (chi=1, a 3-ball; "
      "6 Kuhn tetrahedra per cube), Hanson and Heng's 4D terrain; the grid's longest side is 1, "
      "images have f in [0, 1]",
      "    ", 96);
  fmt::print("    {:<8} = {:<10} {}\n", "scale", "1", "S, height factor");
  fmt::print("    {:<8} = {:<10} {}\n", "step", "1",
             "K, use every K-th sample per axis (and the last)");
}

SW_COMMAND("shapes", "List the built-in shapes with their parameters and defaults", 30,
           [](CLI::App& sub) {
             auto json = std::make_shared<bool>(false);
             sub.add_flag("--json", *json,
                          "print a JSON array (name, description, dimension, simplex_dimension, "
                          "closed, euler_characteristic, orientable, params[name, default, doc])");
             return [json]() -> int {
               if (*json)
                 std::cout << sw::shapes::shapes_to_json().dump(2) << "\n";
               else
                 print_text();
               return 0;
             };
           });

}  // namespace
