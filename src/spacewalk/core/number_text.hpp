#pragma once
/// \file number_text.hpp
/// A whole string as a floating-point number, as std::from_chars reads it (no leading '+' or
/// blanks, nothing after the number), on every standard library: where floating-point
/// from_chars is missing (libc++ of emscripten 3.1), through strtod in the "C" notation.
#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>

namespace sw {

/// \return true and the value in `out` when all of `s` is one number (finite or not; callers
/// check the range), else false
/// Read a whole string as one floating-point number.
/// \param s    the text
/// \param out  set to the value when the text is a number
inline bool parse_double(std::string_view s, double& out) {
  if (s.empty() || s.front() == '+' || s.front() == ' ' || s.front() == '\t') return false;
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
#else
  const std::string copy(s);
  char* end = nullptr;
  out = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size();
#endif
}

}  // namespace sw
