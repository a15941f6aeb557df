#pragma once
/// \file open.hpp
/// One entry point for "a mesh named on the command line": a file path when it exists,
/// otherwise a built-in shape spec (`NAME` or `NAME:key=value,...`).
#include <spacewalk/io/io.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <string>

namespace sw {

struct OpenOptions {
  io::ReadOptions read;  ///< format options (e.g. 4OFF homogeneous)
  BuildOptions build;    ///< welding
};

/// Raw data of a file or shape. A path wins when a file of that name exists.
/// \throw ParseError for a bad file, ArgumentError for an unknown name or bad shape spec.
MeshData open_mesh_data(const std::string& spec, const io::ReadOptions& read = {});

/// open_mesh_data followed by SimplicialComplex::build.
/// \throw as open_mesh_data, and MeshError when the complex cannot be built.
SimplicialComplex open_mesh(const std::string& spec, const OpenOptions& opts = {});

}  // namespace sw
