#include <spacewalk/open.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/suggest.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sw {

MeshData open_mesh_data(const std::string& spec, const io::ReadOptions& read) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(spec, ec)) return io::read_mesh(spec, read);
  if (std::filesystem::exists(spec, ec)) throw ArgumentError(spec + ": not a regular file");
  if (shapes::is_shape_spec(spec)) return shapes::make_shape(spec);
  const std::string name = spec.substr(0, spec.find(':'));
  std::vector<std::string> known;
  for (const auto& info : shapes::list_shapes()) known.push_back(info.name);
  const std::string near = closest_name(name, known);
  if (!near.empty() && near != name)
    throw ArgumentError(spec + ": no such file, and not a built-in shape (did you mean '" + near +
                        "'?)");
  throw ArgumentError(spec + ": no such file, and not a built-in shape (see `spacewalk shapes`)");
}

SimplicialComplex open_mesh(const std::string& spec, const OpenOptions& opts) {
  MeshData d = open_mesh_data(spec, opts.read);
  if (d.name.empty()) d.name = spec;
  return SimplicialComplex::build(std::move(d), opts.build);
}

}  // namespace sw
