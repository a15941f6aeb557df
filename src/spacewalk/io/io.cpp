#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/io/detail/common.hpp>
#include <spacewalk/io/geomview.hpp>
#include <spacewalk/io/gmsh.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/io/medit.hpp>
#include <spacewalk/io/obj.hpp>
#include <spacewalk/io/ply.hpp>
#include <spacewalk/io/stl.hpp>
#include <spacewalk/io/swc.hpp>
#include <spacewalk/io/tetgen.hpp>
#include <spacewalk/io/vtk.hpp>
#include <spacewalk/io/vtu.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace sw::io {
namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool starts_with_line(std::string_view text, std::string_view word) {
  if (text.substr(0, word.size()) != word) return false;
  return text.size() == word.size() || text[word.size()] == '\n' || text[word.size()] == '\r' ||
         text[word.size()] == ' ';
}

/// First token of the text after blanks and '#' comments.
std::string_view first_token(std::string_view text) {
  detail::Scanner sc(text, "");
  return sc.at_end() ? std::string_view{} : sc.next("");
}

MeshData dispatch(std::string_view text, const std::string& name, const ReadOptions& opts) {
  if (starts_with_line(text, "ply")) return read_ply(text, name, opts);
  if (looks_like_vtk_legacy(text)) return read_vtk(text, name, opts);
  if (looks_like_vtk_xml(text)) return read_vtu(text, name, opts);
  if (looks_like_gmsh(text)) return read_gmsh(text, name, opts);
  if (is_tetgen_path(name)) return read_tetgen(name, text, opts);
  if (looks_like_binary_stl(text) || lower_extension(name) == ".stl")
    return read_stl(text, name, opts);
  auto first = first_token(text);
  if (first == "solid") return read_stl(text, name, opts);
  if (first == kSwcMagic) return read_swc(text, name, opts);
  if (first == "MeshVersionFormatted") return read_medit(text, name, opts);
  if (lower_extension(name) == ".obj") return read_obj(text, name, opts);
  if (looks_like_geomview(text)) return read_geomview(text, name, opts);
  static constexpr std::string_view kObjStarts[] = {"v", "f", "l",      "vt",     "vn",
                                                    "o", "g", "mtllib", "usemtl", "s"};
  for (auto s : kObjStarts)
    if (first == s) return read_obj(text, name, opts);
  if (first.empty()) throw ParseError(name, 0, "empty file");
  // Report the line of the first token.
  detail::Scanner sc(text, name);
  sc.at_end();
  sc.fail(
      "unrecognised file format: first token " + detail::quote(first) +
      " is not a known keyword (OFF/MESH/SKEL/VECT/LIST, ply, OBJ, MeshVersionFormatted, solid, " +
      std::string(kSwcMagic) + ", # vtk DataFile, <VTKFile, $MeshFormat)");
}

}  // namespace

MeshData read_mesh_from_memory(std::string_view text, const std::string& name,
                               const ReadOptions& opts) {
  MeshData m = dispatch(text, name, opts);
  // One policy for every reader: colour components are clamped to [0, 1], so a colour that
  // does not fit a float (1e39 -> inf) or is out of range cannot reach a writer or the GPU.
  detail::clamp_colors(m);
  return m;
}

MeshData read_mesh(const std::string& path, const ReadOptions& opts) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ParseError(path, 0, "is a directory, not a mesh file");
  std::string text = detail::read_file(path);
  return read_mesh_from_memory(text, path, opts);
}

Format format_from_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".off") return Format::kOff;
  if (ext == ".obj") return Format::kObj;
  if (ext == ".ply") return Format::kPlyBinary;
  if (ext == ".vect") return Format::kVect;
  if (ext == ".mesh") return Format::kMedit;
  if (ext == ".swc") return Format::kSimplex;
  if (ext == ".stl") return Format::kStlBinary;
  if (ext == ".vtk") return Format::kVtk;
  return Format::kAuto;
}

Format parse_format(std::string_view name) {
  std::string n(name);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "auto") return Format::kAuto;
  if (n == "off") return Format::kOff;
  if (n == "noff") return Format::kNoff;
  if (n == "obj") return Format::kObj;
  if (n == "ply" || n == "ply-binary") return Format::kPlyBinary;
  if (n == "ply-ascii") return Format::kPlyAscii;
  if (n == "vect") return Format::kVect;
  if (n == "medit" || n == "mesh") return Format::kMedit;
  if (n == "swc" || n == "simplex") return Format::kSimplex;
  if (n == "stl" || n == "stl-binary") return Format::kStlBinary;
  if (n == "stl-ascii") return Format::kStlAscii;
  if (n == "vtk" || n == "vtk-ascii") return Format::kVtk;
  if (n == "vtk-binary") return Format::kVtkBinary;
  throw ArgumentError("unknown format '" + std::string(name) +
                      "' (expected off, noff, obj, ply, ply-ascii, ply-binary, vect, medit, swc, "
                      "stl, stl-ascii, stl-binary, vtk, vtk-binary)");
}

std::string format_name(Format f) {
  switch (f) {
    case Format::kAuto:
      return "auto";
    case Format::kOff:
      return "off";
    case Format::kNoff:
      return "noff";
    case Format::kObj:
      return "obj";
    case Format::kPlyAscii:
      return "ply-ascii";
    case Format::kPlyBinary:
      return "ply-binary";
    case Format::kVect:
      return "vect";
    case Format::kMedit:
      return "medit";
    case Format::kSimplex:
      return "swc";
    case Format::kStlBinary:
      return "stl-binary";
    case Format::kStlAscii:
      return "stl-ascii";
    case Format::kVtk:
      return "vtk";
    case Format::kVtkBinary:
      return "vtk-binary";
  }
  return "?";
}

std::string write_mesh_to_string(const MeshData& m, Format format) {
  switch (format) {
    case Format::kOff:
      return write_off(m, false);
    case Format::kNoff:
      return write_off(m, true);
    case Format::kObj:
      return write_obj(m);
    case Format::kPlyAscii:
      return write_ply(m, false);
    case Format::kPlyBinary:
      return write_ply(m, true);
    case Format::kVect:
      return write_vect(m);
    case Format::kMedit:
      return write_medit(m);
    case Format::kSimplex:
      return write_swc(m);
    case Format::kStlBinary:
      return write_stl(m, true);
    case Format::kStlAscii:
      return write_stl(m, false);
    case Format::kVtk:
      return write_vtk(m, false);
    case Format::kVtkBinary:
      return write_vtk(m, true);
    case Format::kAuto:
      break;
  }
  throw IoError("write_mesh_to_string needs an explicit format");
}

void write_mesh(const MeshData& m, const std::string& path, const WriteOptions& opts) {
  Format f = opts.format == Format::kAuto ? format_from_extension(path) : opts.format;
  if (f == Format::kAuto)
    throw IoError(path + ": cannot tell the output format from the extension '" +
                  fs::path(path).extension().string() +
                  "' (use .off .obj .ply .vect .mesh .swc .stl .vtk, or name the format)");
  std::error_code ec;
  if (!opts.force && fs::exists(fs::symlink_status(path, ec))) throw FileExistsError(path);
  if (fs::is_directory(path, ec)) throw IoError(path + ": is a folder, not a file");
  const std::string data = write_mesh_to_string(m, f);  // may throw before touching disk
  write_file_atomic(path, opts.force, data);
}

}  // namespace sw::io
