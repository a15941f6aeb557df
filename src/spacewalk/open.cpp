#include <spacewalk/open.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/suggest.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace sw {

namespace {

/// `field:PATH[,scale=S][,step=K]`: options are peeled off the end, so PATH may hold commas.
MeshData open_field(const std::string& spec) {
  std::string path = spec.substr(6);
  io::FieldMeshOptions o;
  for (;;) {
    const size_t comma = path.rfind(',');
    if (comma == std::string::npos) break;
    const std::string opt = path.substr(comma + 1);
    const size_t eq = opt.find('=');
    const std::string key = opt.substr(0, eq),
                      val = eq == std::string::npos ? "" : opt.substr(eq + 1);
    if (key != "scale" && key != "step") break;
    char* end = nullptr;
    errno = 0;
    if (key == "scale") {
      o.scale = std::strtod(val.c_str(), &end);
      if (val.empty() || *end || errno || !std::isfinite(o.scale))
        throw ArgumentError(spec + ": scale= expects a finite number, got '" + val + "'");
    } else {
      const long k = std::strtol(val.c_str(), &end, 10);
      if (val.empty() || *end || errno || k < 1 || k > 1000000)
        throw ArgumentError(spec + ": step= expects an integer 1..1000000, got '" + val + "'");
      o.step = static_cast<int>(k);
    }
    path.resize(comma);
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ArgumentError(spec + ": '" + path + "' is a directory, not a field file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw ArgumentError(spec + ": no such field file '" + path + "'");
  MeshData d = io::field_mesh(io::read_field(path), o);
  d.name = spec;
  return d;
}

}  // namespace

MeshData open_mesh_data(const std::string& spec, const io::ReadOptions& read) {
  std::error_code ec;
  // Only a regular file wins over a built-in shape: a folder named `torus` hides nothing.
  if (std::filesystem::is_regular_file(spec, ec)) return io::read_mesh(spec, read);
  if (spec.rfind("field:", 0) == 0) return open_field(spec);
  if (shapes::is_shape_spec(spec)) return shapes::make_shape(spec);
  if (std::filesystem::is_directory(spec, ec))
    throw ArgumentError(spec + ": is a directory, not a mesh file");
  if (std::filesystem::exists(spec, ec)) throw ArgumentError(spec + ": not a regular file");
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
