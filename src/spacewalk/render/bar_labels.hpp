#pragma once
/// \file bar_labels.hpp
/// The labels of a colour bar over a data range, rounded to what the range resolves: a range
/// of width 2 reads "+1.0 / 0.0 / -1.0", never "+5.55e-17"; a constant range is one value.
#include <string>

namespace sw::render {

/// Values and ranges below this fraction of the data's scale are round-off: a value that
/// small is 0, a range that narrow is constant.
inline constexpr double kBarResolution = 1e-6;

/// The three labels of a colour bar (top, middle, bottom), or one when the range is constant.
struct BarLabels {
  bool constant = false;  ///< the range is one value: only `middle` is meant to be shown
  std::string high,       ///< top label
      middle,             ///< middle label (the value of a constant range)
      low;                ///< bottom label
};

/// Labels for a bar from `lo` (bottom) to `hi` (top). Every label has the same number of
/// decimals, enough to tell the three apart (two significant digits of the half range); when
/// that would take more than kMaxBarDecimals decimals, or a value reaches 1e6, the labels use
/// scientific notation with as many digits. Non-zero values carry their sign; zero is "0"
/// (with the decimals, without a sign). A constant range shows its value to three
/// significant digits of the scale.
/// \param lo     the value at the bottom of the bar
/// \param hi     the value at the top of the bar
/// \param scale the data's natural size (e.g. the object radius); a range narrower than
///        kBarResolution × scale is constant, values smaller than that are 0. Not positive or
///        not finite: the larger of |lo| and |hi| (1 when both are 0).
/// \return all three labels "?" when lo or hi is not finite
BarLabels bar_labels(double lo, double hi, double scale);

/// Fixed-point labels have at most this many decimals.
inline constexpr int kMaxBarDecimals = 5;

/// One value in the bar's rounding: `digits` after the point (of the mantissa when
/// `scientific`), the sign unless it rounds to zero.
/// \param value       the number
/// \param digits      decimals, clamped to 0..17
/// \param scientific  scientific notation instead of fixed point
/// \return the label; a value that rounds to zero is "0" (scientific) or 0 with the decimals
std::string bar_number(double value, int digits, bool scientific = false);

}  // namespace sw::render
