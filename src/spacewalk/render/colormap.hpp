#pragma once
/// \file colormap.hpp
/// Colours of the 4D depth w (blue near → red far, the colouring of the paper's Figures 9–10)
/// and of path families coloured by their index. The shaders hold the same maps
/// (detail/shaders.hpp, kColormap).
#include <array>
#include <cstddef>
#include <string>

namespace sw::render {

/// A colour: red, green, blue, alpha, each in [0, 1].
using Rgba = std::array<float, 4>;

/// Colour maps of the 4D depth: coolwarm (Moreland's perceptual diverging map, the default),
/// viridis (perceptual sequential), bwr (the plain blue-white-red of the paper's figures).
enum class ColorMap { kCoolwarm = 0, kViridis = 1, kBlueWhiteRed = 2 };

/// Parse a colour map name (coolwarm, viridis, bwr). \throw ArgumentError naming the choices
/// \param name  the map's name
/// \return the map
ColorMap parse_colormap(const std::string& name);

/// Colour of a 4D depth t in [0,1] (0 near, 1 far; clamped) in map `m`.
/// \param t  the depth, 0 near, 1 far
/// \param m  the map
/// \return the opaque colour
Rgba depth_colormap(double t, ColorMap m = ColorMap::kCoolwarm);

/// Colour of path i of a family of n paths coloured by index: viridis((i / (n − 1)) · 0.85),
/// the light end left out to stay readable on white.
/// \param i  the path's index, < n
/// \param n  the number of paths
/// \return the opaque colour
Rgba path_index_color(size_t i, size_t n);

}  // namespace sw::render
