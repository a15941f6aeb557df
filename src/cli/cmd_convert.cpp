// `spacewalk convert IN OUT [--format F] [--force] [--homogeneous]`: translate between the
// supported file formats (IN may also be a built-in shape spec). See docs/formats.md.
#include "command.hpp"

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
};

}  // namespace

SW_COMMAND(
    "convert", "Convert a mesh file (or built-in shape) to another format", 40, [](CLI::App& sub) {
      auto a = std::make_shared<ConvertArgs>();
      sub.add_option("IN", a->in, "input file or shape spec (e.g. torus:res=64)")->required();
      sub.add_option("OUT", a->out,
                     "output file; format from its extension: .off .obj .ply .vect "
                     ".mesh .swc")
          ->required();
      sub.add_option("--format,-f", a->format,
                     "off, noff, obj, ply (binary), ply-ascii, ply-binary, vect, medit, "
                     "swc (default: from OUT's extension)");
      sub.add_flag("--force", a->force, "overwrite OUT if it exists");
      sub.add_flag("--homogeneous", a->homogeneous,
                   "read 4OFF/4MESH/4SKEL/4VECT 4th coordinates as homogeneous divisors");
      sub.add_flag("--quiet,-q", a->quiet, "print nothing on success");
      return [a]() -> int {
        sw::io::WriteOptions wo;
        wo.format = sw::io::parse_format(a->format);
        wo.force = a->force;
        std::vector<std::string> warnings;
        sw::io::ReadOptions ro;
        ro.homogeneous_4off = a->homogeneous;
        ro.warnings = &warnings;
        sw::MeshData m = sw::open_mesh_data(a->in, ro);
        for (auto& w : warnings) std::fprintf(stderr, "spacewalk: warning: %s\n", w.c_str());
        sw::io::write_mesh(m, a->out, wo);
        if (!a->quiet)
          std::printf("%s -> %s: %d vertices, %d simplices (K=%d, N=%d)\n", a->in.c_str(),
                      a->out.c_str(), m.num_vertices(), m.num_simplices(), m.K, m.N);
        return 0;
      };
    });
