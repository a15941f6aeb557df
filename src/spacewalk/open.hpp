#pragma once
/// \file open.hpp
/// One entry point for "a mesh named on the command line": a file path when it exists,
/// otherwise a built-in shape spec (`NAME` or `NAME:key=value,...`).
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <string>

namespace sw {

/// How open_mesh() reads and builds.
struct OpenOptions {
  io::ReadOptions read;  ///< format options (e.g. 4OFF homogeneous)
  BuildOptions build;    ///< welding
};

/// Raw data of a file or shape. A path wins when a regular file of that name exists (a
/// directory never hides a built-in shape, and is refused as a mesh in one line). The spec
/// `field:PATH[,scale=S][,step=K]` reads a scalar field (io/field.hpp) and gives its graph: an
/// image's height surface in R^3 or a volume's tetrahedral 3-manifold in R^4.
/// \throw ParseError for a bad file, ArgumentError for an unknown name or bad shape spec.
/// \param spec  a file path, a shape spec or `field:PATH[,scale=S][,step=K]`
/// \param read  format options and where reader notes go
/// \return the raw mesh, named `spec`
MeshData open_mesh_data(const std::string& spec, const io::ReadOptions& read = {});

/// open_mesh_data followed by SimplicialComplex::build.
/// \throw as open_mesh_data, and MeshError when the complex cannot be built.
/// \param spec  as open_mesh_data()
/// \param opts  reading and welding
/// \return the built complex
SimplicialComplex open_mesh(const std::string& spec, const OpenOptions& opts = {});

}  // namespace sw
