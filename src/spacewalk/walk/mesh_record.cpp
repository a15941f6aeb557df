// The mesh record of the walk JSON (see mesh_record.hpp).
#include <spacewalk/walk/mesh_record.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/simplex_names.hpp>

#include <fmt/format.h>

#include <fstream>

namespace sw::walk {
namespace {

using json = nlohmann::json;

std::string describe(const MeshRecord& m) {
  return fmt::format("{} ({} vertices, {} {} in R^{})", m.source, m.vertices, m.simplices,
                     simplex_plural(m.simplex_dimension), m.dimension);
}

/// Streams through a document and keeps the top-level "mesh" and "dimension"; stops once
/// the mesh record has been read.
struct RecordReader : json::json_sax_t {
  WalkedOn out;
  int depth = 0;
  std::string last_key;  // the last key at the current depth
  bool in_mesh = false;  // inside the top-level "mesh" object
  bool done = false;
  MeshRecord m;

  template <class T>
  bool number(T v) {
    if (depth == 1 && last_key == "dimension") out.dimension = int(v);
    if (in_mesh && depth == 2) {
      if (last_key == "dimension") m.dimension = int(v);
      if (last_key == "simplex_dimension") m.simplex_dimension = int(v);
      if (last_key == "vertices") m.vertices = (long long)v;
      if (last_key == "simplices") m.simplices = (long long)v;
    }
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t v) override { return number(v); }
  bool number_unsigned(number_unsigned_t v) override { return number(v); }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t& s) override {
    if (depth == 1 && last_key == "mesh") {  // a view state names its mesh by spec alone
      MeshRecord r;
      r.source = s;
      out.mesh = r;
    }
    if (in_mesh && depth == 2 && last_key == "source") m.source = s;
    return true;
  }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    if (depth == 1 && last_key == "mesh") in_mesh = true;
    ++depth;
    last_key.clear();
    return true;
  }
  bool key(string_t& k) override {
    last_key = k;
    return true;
  }
  bool end_object() override {
    --depth;
    if (in_mesh && depth == 1) {
      in_mesh = false;
      out.mesh = m;
      done = true;
      return false;  // the record is read: stop
    }
    return true;
  }
  bool start_array(std::size_t) override {
    ++depth;
    return true;
  }
  bool end_array() override {
    --depth;
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error = e.what();
    return false;
  }
  std::string error;
};

}  // namespace

MeshRecord mesh_record(const SimplicialComplex& mesh, const std::string& source) {
  MeshRecord r;
  r.source = source.empty() ? mesh.name() : source;
  r.dimension = mesh.ambient_dimension();
  r.simplex_dimension = mesh.simplex_dimension();
  r.vertices = mesh.num_vertices();
  r.simplices = mesh.num_simplices();
  return r;
}

json mesh_record_json(const MeshRecord& m) {
  return {{"source", m.source},
          {"dimension", m.dimension},
          {"simplex_dimension", m.simplex_dimension},
          {"vertices", m.vertices},
          {"simplices", m.simplices}};
}

WalkedOn read_walked_on(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParseError(file.string(), 0, "cannot open");
  RecordReader r;
  json::sax_parse(in, &r);
  if (!r.error.empty() && !r.done)
    throw ParseError(file.string(), 0, fmt::format("invalid JSON: {}", r.error));
  return r.out;
}

void check_walked_on(const std::filesystem::path& file, const char* what,
                     const SimplicialComplex& mesh, const std::string& source) {
  const WalkedOn w = read_walked_on(file);
  const MeshRecord here = mesh_record(mesh, source);
  if (w.mesh && w.mesh->vertices > 0) {
    const MeshRecord& m = *w.mesh;
    if (m.dimension != here.dimension || m.simplex_dimension != here.simplex_dimension ||
        m.vertices != here.vertices || m.simplices != here.simplices)
      throw ArgumentError(fmt::format("{}: {} walked on {}, not on {}", file.string(), what,
                                      describe(m), describe(here)));
  }
  if (w.dimension > 0 && w.dimension != here.dimension)
    throw ArgumentError(fmt::format("{}: {} in R^{}, but {} lives in R^{}", file.string(), what,
                                    w.dimension, here.source, here.dimension));
}

}  // namespace sw::walk
