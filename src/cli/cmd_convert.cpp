// `spacewalk convert IN OUT [--format F] [-f] [--weld [TOL]] [--homogeneous]`: translate between
// the supported file formats (IN may also be a built-in shape spec). See docs/formats.md.
#include "command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/open.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

struct ConvertArgs {
  std::string in, out, format = "auto";
  bool force = false, homogeneous = false, quiet = false;
  sw::cli::WeldOption weld;
};

}  // namespace

SW_COMMAND(
    "convert", "Convert a mesh file (or built-in shape) to another format", 40, [](CLI::App& sub) {
      auto a = std::make_shared<ConvertArgs>();
      sub.add_option("IN", a->in, "input file or shape spec (e.g. torus:res=64)")->required();
      sub.add_option("OUT", a->out,
                     "output file; format from its extension: .off .obj .ply .vect "
                     ".mesh .swc .stl .vtk")
          ->required();
      sub.add_option("--format", a->format,
                     "off, noff, obj, ply (binary), ply-ascii, ply-binary, vect, medit, "
                     "swc, stl (binary), stl-ascii, stl-binary, vtk (ASCII), vtk-binary "
                     "(default: from OUT's extension)");
      sw::cli::add_force_flag(sub, a->force, "OUT");
      sw::cli::add_weld_option(sub, a->weld);
      sub.add_flag("--homogeneous", a->homogeneous,
                   "read 4OFF/4MESH/4SKEL/4VECT 4th coordinates as homogeneous divisors");
      sub.add_flag("--quiet,-q", a->quiet, "print nothing on success");
      return [a]() -> int {
        sw::io::WriteOptions wo;
        wo.format = sw::io::parse_format(a->format);
        wo.force = a->force;
        // One convention: the extension names the format; --format may refine it (noff for
        // .off, ply-ascii for .ply, stl-ascii for .stl, vtk-binary for .vtk) but not contradict
        // it.
        const sw::io::Format by_ext = sw::io::format_from_extension(a->out);
        auto family = [](sw::io::Format f) {
          return f == sw::io::Format::kNoff        ? sw::io::Format::kOff
                 : f == sw::io::Format::kPlyAscii  ? sw::io::Format::kPlyBinary
                 : f == sw::io::Format::kStlAscii  ? sw::io::Format::kStlBinary
                 : f == sw::io::Format::kVtkBinary ? sw::io::Format::kVtk
                                                   : f;
        };
        if (wo.format != sw::io::Format::kAuto && by_ext != sw::io::Format::kAuto &&
            family(wo.format) != family(by_ext))
          throw sw::ArgumentError("--format " + a->format + " does not match the extension of " +
                                  a->out);
        if (wo.format == sw::io::Format::kAuto && by_ext == sw::io::Format::kAuto)
          throw sw::ArgumentError(a->out +
                                  ": cannot tell the output format from its extension (use "
                                  ".off .obj .ply .vect .mesh .swc .stl .vtk, or --format)");
        std::vector<std::string> warnings;
        sw::io::ReadOptions ro;
        ro.homogeneous_4off = a->homogeneous;
        ro.warnings = &warnings;
        sw::MeshData m = sw::open_mesh_data(a->in, ro);
        for (auto& w : warnings) std::fprintf(stderr, "spacewalk: warning: %s\n", w.c_str());
        if (a->weld.on) {
          if (m.name.empty()) m.name = a->in;
          m = sw::SimplicialComplex::build(std::move(m), sw::cli::build_options(a->weld)).to_data();
        }
        sw::io::write_mesh(m, a->out, wo);
        if (!a->quiet)
          std::printf("%s -> %s: %d vertices, %d simplices (K=%d, N=%d)\n", a->in.c_str(),
                      a->out.c_str(), m.num_vertices(), m.num_simplices(), m.K, m.N);
        return 0;
      };
    });
