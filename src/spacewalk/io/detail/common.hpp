#pragma once
/// \file common.hpp
/// Small helpers shared by the readers and writers (internal to io/): colours, fan
/// triangulation, consistency checks of MeshData before writing.
#include <spacewalk/io/detail/scanner.hpp>
#include <spacewalk/mesh/complex.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace sw::io::detail {

using Rgba = std::array<float, 4>;

/// Colour given to elements without one when others in the same mesh have one.
inline constexpr Rgba kDefaultColor{1.0f, 1.0f, 1.0f, 1.0f};

/// Colour for a Geomview colormap index (no colormap file is read): a deterministic
/// golden-ratio hue wheel, so distinct indices get distinct, stable colours.
Rgba palette_color(long long index);

/// Colour from 3 or 4 tokens: floats in [0,1] are taken as they are; when every token is
/// an integer literal and one exceeds 1 they are bytes 0..255 and scaled by 1/255.
/// \throw ParseError (through sc) on a bad number
Rgba parse_color(const Scanner& sc, const std::string_view* toks, int n);

/// Append the fan triangles (v0 v_i v_{i+1}) of a polygon to `simplices`.
inline void fan_triangulate(const Index* poly, int m, std::vector<Index>& simplices) {
  for (int i = 1; i + 1 < m; ++i) {
    simplices.push_back(poly[0]);
    simplices.push_back(poly[i]);
    simplices.push_back(poly[i + 1]);
  }
}

/// First repeated index of a polygon, or -1 (a repeated vertex would make a degenerate
/// simplex that SimplicialComplex::build rejects; the reader reports it with its line).
Index repeated_vertex(const Index* poly, int m);

/// Clamp every colour component of m to [0, 1]; non-finite components become 1.
void clamp_colors(MeshData& m);

/// Make the colour arrays of m either empty or complete (4 floats per vertex / simplex),
/// filling missing entries with kDefaultColor.
void complete_colors(MeshData& m);

/// Check a MeshData before writing: N, K, array sizes, index ranges.
/// \throw IoError describing the first inconsistency
void check_mesh_for_writing(const MeshData& m);

}  // namespace sw::io::detail
