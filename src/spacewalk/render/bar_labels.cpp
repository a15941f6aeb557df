// Colour-bar labels rounded to the data (bar_labels.hpp).
#include <spacewalk/render/bar_labels.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sw::render {
namespace {

int exponent(double v) {
  return int(std::floor(std::log10(v)));
}

// Labels at `digits` decimals, or in scientific notation where they would be too many.
std::string label(double v, int decimals, double top) {
  if (decimals <= kMaxBarDecimals && top < 1e6) return bar_number(v, std::max(decimals, 0));
  // The mantissa keeps the same resolution: the top value's exponent plus the decimals.
  return bar_number(v, std::max(1, exponent(top) + decimals), true);
}

}  // namespace

std::string bar_number(double value, int digits, bool scientific) {
  digits = std::clamp(digits, 0, 17);
  const std::string s =
      scientific ? fmt::format("{:+.{}e}", value, digits) : fmt::format("{:+.{}f}", value, digits);
  if (std::stod(s) != 0) return s;
  return scientific ? "0" : fmt::format("{:.{}f}", 0.0, digits);  // no "-0.0", no "+0.0"
}

BarLabels bar_labels(double lo, double hi, double scale) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {false, "?", "?", "?"};
  BarLabels b;
  if (lo > hi) std::swap(lo, hi);
  if (!(scale > 0) || !std::isfinite(scale)) scale = std::max(std::abs(lo), std::abs(hi));
  if (!(scale > 0)) scale = 1;
  const double eps = kBarResolution * scale;
  auto snap = [eps](double v) { return std::abs(v) < eps ? 0.0 : v; };
  const double mid = snap(0.5 * (lo + hi));
  if (hi - lo < eps) {
    const std::string one = label(mid, 2 - exponent(scale), std::max(std::abs(mid), scale));
    return {true, one, one, one};
  }
  const double half = 0.5 * (hi - lo), top = std::max(std::abs(lo), std::abs(hi));
  const int decimals = 1 - exponent(half);
  b.high = label(snap(hi), decimals, top);
  b.middle = label(mid, decimals, top);
  b.low = label(snap(lo), decimals, top);
  return b;
}

}  // namespace sw::render
