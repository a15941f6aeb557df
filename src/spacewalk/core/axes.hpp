#pragma once
/// \file axes.hpp
/// The names of the view axes, one grammar for every place a user names them (`rotate4 xw`
/// in scripts, `render --rotate4 xw:30`, the viewer's hidden-axis choice): Hanson's x, y, z,
/// w, then on down the alphabet (v u t s r q p o n m l k), `e<k>` for any axis k, and a single
/// digit 0–9 for frame row k.
#include <string>
#include <string_view>
#include <utility>

namespace sw {

/// \param k  an axis index (>= 0)
/// \return its name: x y z w v u t s r q p o n m l k for k = 0..15, "e<k>" beyond
std::string axis_name(int k);

/// Parse one axis name (a letter of axis_name(), `e<k>`, or a digit 0–9).
/// \param s  the name
/// \return the axis index, or −1 when `s` is not exactly one axis name
int parse_axis(std::string_view s);

/// Parse an axis pair: two axis names written together ("xw", "yv", "x3", "e4e17") or with
/// a comma between them ("e2,e17").
/// \param s  the pair
/// \return the two axis indices, in order
/// \throw ArgumentError for an unknown name, a wrong count, or equal axes
std::pair<int, int> parse_axis_pair(std::string_view s);

}  // namespace sw
