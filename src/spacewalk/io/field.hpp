#pragma once
/// \file field.hpp
/// Scalar fields on regular grids as manifolds (Hanson & Ma §5, §7; Hanson & Heng's 4D
/// terrain): a 2D image f(x, y) becomes the height surface (x, y, s·f) in R^3, a 3D volume
/// f(x, y, z) the tetrahedral 3-manifold (x, y, z, s·f) in R^4, walked by the volume walker.
///
/// Readers (chosen by content): PGM P2 / P5 (8 or 16 bit, values / maxval), PNG through
/// stb_image (grey, or the mean of R, G, B; values / 255 or / 65535), NRRD (raw, ASCII or gzip
/// encoding, attached data, dimension 2 or 3, spacings honoured), VTK legacy
/// STRUCTURED_POINTS (ASCII or BINARY, one scalar component). A size-1 axis is dropped, so a
/// one-slice volume is an image.
#include <spacewalk/mesh/complex.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace sw::io {

/// Largest number of samples a field file may declare: checked against the header before
/// anything is allocated (and against the bytes actually present).
inline constexpr long long kMaxFieldSamples = 1LL << 26;

/// A scalar field on a regular grid, x fastest: values[i + nx (j + ny k)].
struct ScalarField {
  int dimension = 2;                             ///< 2 (image) or 3 (volume)
  std::array<long long, 3> size{1, 1, 1};        ///< samples per axis (size[2] = 1 for images)
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  ///< sample distance per axis (> 0)
  std::vector<double> values;                    ///< size[0] × size[1] × size[2] samples
  std::string name;                              ///< file it came from
};

/// Read a PGM, PNG, NRRD or VTK STRUCTURED_POINTS file.
/// \throw ParseError "file:line: problem" for a malformed header, a size over
///        kMaxFieldSamples, missing or non-finite data, an unsupported variant
/// \param path  the file
/// \return the field, named `path`
ScalarField read_field(const std::string& path);

/// Parse a buffer as if it were the file `name` (tests and fuzzers).
/// \throw ParseError as read_field
/// \param bytes  the file's content
/// \param name   the file name for messages (its extension does not choose the reader)
/// \return the field, named `name`
ScalarField read_field_from_memory(std::string_view bytes, const std::string& name);

/// How a field becomes a mesh.
struct FieldMeshOptions {
  double scale = 1.0;  ///< s: the height coordinate is s·f
  int step = 1;        ///< use every step-th sample per axis (the last one always)
};

/// The graph of the field over its grid: an image gives the height surface (x, y, s·f) in
/// R^3, two triangles per cell, all with the same diagonal (a disk); a volume gives the
/// tetrahedral 3-manifold (x, y, z, s·f) in R^4, each cube cut into the 6 Kuhn (Freudenthal)
/// tetrahedra along its main diagonal, consistently oriented (a 3-ball). The grid is scaled
/// so that its longest side has length 1, keeping the spacing ratios.
/// \pre f.values.size() matches f.size
/// \throw ArgumentError for scale not finite, step < 1, fewer than 2 samples on an axis after
///        subsampling, or more than kMaxFieldSamples vertices
/// \param f     the field
/// \param opts  height scale and subsampling
/// \return the surface (K = 2, N = 3) of an image or the 3-manifold (K = 3, N = 4) of a volume,
///         named after the field
MeshData field_mesh(const ScalarField& f, const FieldMeshOptions& opts = {});

}  // namespace sw::io
