// View-axis names (see axes.hpp).
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>

#include <fmt/format.h>

namespace sw {
namespace {

constexpr std::string_view kAxisNames = "xyzwvutsrqponmlk";
/// Axis indices above this are refused as names (no frame has a million rows).
constexpr int kMaxAxis = 1'000'000;

/// Length of the axis name at the start of s (0: none there).
size_t name_length(std::string_view s) {
  if (s.empty()) return 0;
  if (kAxisNames.find(s[0]) != std::string_view::npos || (s[0] >= '0' && s[0] <= '9')) return 1;
  if (s[0] != 'e') return 0;
  size_t n = 1;
  while (n < s.size() && s[n] >= '0' && s[n] <= '9') ++n;
  return n > 1 ? n : 0;
}

[[noreturn]] void bad_pair(std::string_view s, const char* why) {
  throw ArgumentError(fmt::format("axis pair '{}': {}", s, why));
}

}  // namespace

std::string axis_name(int k) {
  if (k >= 0 && k < static_cast<int>(kAxisNames.size())) return std::string(1, kAxisNames[k]);
  return fmt::format("e{}", k);
}

int parse_axis(std::string_view s) {
  if (s.empty() || name_length(s) != s.size()) return -1;
  if (s.size() == 1) {
    const auto k = kAxisNames.find(s[0]);
    return k != std::string_view::npos ? static_cast<int>(k) : s[0] - '0';
  }
  long long k = 0;
  for (char ch : s.substr(1)) {
    k = 10 * k + (ch - '0');
    if (k > kMaxAxis) return -1;
  }
  return static_cast<int>(k);
}

std::pair<int, int> parse_axis_pair(std::string_view s) {
  constexpr const char* kExpected =
      "expected two of x y z w v u t s r q p o n m l k (or e<i>, or a digit 0-9)";
  std::string_view a, b;
  if (const auto comma = s.find(','); comma != std::string_view::npos) {
    a = s.substr(0, comma);
    b = s.substr(comma + 1);
  } else {
    const size_t n = name_length(s);
    a = s.substr(0, n);
    b = s.substr(n);
  }
  const int i = parse_axis(a), j = parse_axis(b);
  if (i < 0 || j < 0) bad_pair(s, kExpected);
  if (i == j) bad_pair(s, "the two axes must differ");
  return {i, j};
}

}  // namespace sw
