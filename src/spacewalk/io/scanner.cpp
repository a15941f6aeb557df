#include <spacewalk/io/detail/scanner.hpp>

#include <spacewalk/core/number_text.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sw::io::detail {

bool parse_double(std::string_view tok, double& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  return sw::parse_double(tok, out);
}

bool parse_int(std::string_view tok, long long& out) {
  if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  // Fast path for up to 18 digits (cannot overflow); longer tokens go to from_chars.
  {
    size_t i = tok[0] == '-' ? 1 : 0;
    if (tok.size() > i && tok.size() - i <= 18) {
      long long v = 0;
      size_t j = i;
      for (; j < tok.size() && unsigned(tok[j] - '0') < 10; ++j) v = v * 10 + (tok[j] - '0');
      if (j == tok.size()) {
        out = i ? -v : v;
        return true;
      }
      return false;
    }
  }
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

bool is_integer_literal(std::string_view tok) {
  if (!tok.empty() && (tok[0] == '+' || tok[0] == '-')) tok.remove_prefix(1);
  if (tok.empty()) return false;
  for (char c : tok)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string quote(std::string_view tok) {
  if (tok.size() > 40) return "'" + std::string(tok.substr(0, 37)) + "...'";
  return "'" + std::string(tok) + "'";
}

void append_double(std::string& out, double x) {
  char buf[32];
#if defined(__cpp_lib_to_chars)
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
#else  // the shortest %g that reads back as x (to_chars' round trip, not always its spelling)
  int n = 0;
  for (int digits = 1; digits <= 17; ++digits) {
    n = std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x || !std::isfinite(x)) break;
  }
  out.append(buf, size_t(n));
#endif
}

void append_int(std::string& out, long long x) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void Scanner::skip_blanks(bool stop_at_newline) {
  const size_t n = text_.size();
  while (pos_ < n) {
    char c = text_[pos_];
    if (c == '\n') {
      if (stop_at_newline) return;
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comments_ && c == '#') {
      const void* nl = std::memchr(text_.data() + pos_, '\n', n - pos_);
      pos_ = nl ? static_cast<size_t>(static_cast<const char*>(nl) - text_.data()) : n;
    } else {
      return;
    }
  }
}

bool Scanner::at_end() {
  skip_blanks(false);
  return pos_ >= text_.size();
}

std::string_view Scanner::next(std::string_view what) {
  skip_blanks(false);
  const size_t n = text_.size();
  if (pos_ >= n) fail("unexpected end of file (expected " + std::string(what) + ")");
  size_t start = pos_;
  char c = text_[pos_];
  if (punct_ && (c == '{' || c == '}' || c == '<')) {
    ++pos_;
  } else {
    while (pos_ < n && !is_delim(text_[pos_])) ++pos_;
  }
  return text_.substr(start, pos_ - start);
}

std::string_view Scanner::peek() {
  if (at_end()) return {};
  size_t p = pos_;
  long l = line_;
  auto t = next("token");
  pos_ = p;
  line_ = l;
  return t;
}

bool Scanner::token_on_line() {
  skip_blanks(true);
  return pos_ < text_.size() && text_[pos_] != '\n';
}

void Scanner::skip_line() {
  const size_t n = text_.size();
  const void* nl = pos_ < n ? std::memchr(text_.data() + pos_, '\n', n - pos_) : nullptr;
  if (nl) {
    pos_ = static_cast<size_t>(static_cast<const char*>(nl) - text_.data()) + 1;
    ++line_;
  } else {
    pos_ = n;
  }
}

void Scanner::skip_bytes(size_t n) {
  const char* b = text_.data() + pos_;
  line_ += long(std::count(b, b + n, '\n'));
  pos_ += n;
}

void Scanner::begin_binary(std::string_view what) {
  if (token_on_line())
    fail("unexpected " + quote(peek()) + " before the binary " + std::string(what));
  skip_line();
}

namespace {

/// Clinger's fast path: "[-]digits[.digits]" with at most 15 significant digits and at most
/// 22 decimals is the correctly rounded quotient of two exactly representable doubles.
/// Returns the end of the number, or nullptr when the text needs the general parser.
const char* fast_decimal(const char* p, const char* e, double& out) {
  bool neg = false;
  if (p < e && *p == '-') neg = true, ++p;
  std::uint64_t mant = 0;
  int digits = 0, frac = 0;
  const char* start = p;
  while (p < e && unsigned(*p - '0') < 10) {
    mant = mant * 10 + unsigned(*p - '0');
    if (mant) ++digits;
    ++p;
  }
  bool any = p != start;
  if (p < e && *p == '.') {
    ++p;
    const char* fs = p;
    while (p < e && unsigned(*p - '0') < 10) {
      mant = mant * 10 + unsigned(*p - '0');
      if (mant) ++digits;
      ++p;
    }
    frac = int(p - fs);
    any = any || frac > 0;
  }
  if (!any || digits > 15 || frac > 22) return nullptr;
  if (p < e && (*p == 'e' || *p == 'E' || *p == 'n' || *p == 'i' || *p == 'x' || *p == 'X'))
    return nullptr;
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  double v = double(mant) / kPow10[frac];
  out = neg ? -v : v;
  return p;
}

}  // namespace

double Scanner::number(std::string_view what) {
  // Fast paths: parse straight from the buffer; anything unusual takes the token path below.
  skip_blanks(false);
  const char* b = text_.data() + pos_;
  const char* e = text_.data() + text_.size();
  double v;
  if (const char* p = fast_decimal(b, e, v); p && (p == e || is_delim(*p))) {
    pos_ = size_t(p - text_.data());
    return v;
  }
#if defined(__cpp_lib_to_chars)  // else the token path below (number_text.hpp)
  auto r = std::from_chars(b, e, v);
  if (r.ec == std::errc() && (r.ptr == e || is_delim(*r.ptr)) && std::isfinite(v)) {
    pos_ = size_t(r.ptr - text_.data());
    return v;
  }
#endif
  auto t = next(what);
  if (!parse_double(t, v)) fail("bad number " + quote(t) + " (expected " + std::string(what) + ")");
  if (!std::isfinite(v)) fail("non-finite " + std::string(what) + " " + quote(t));
  return v;
}

long long Scanner::integer(std::string_view what) {
  skip_blanks(false);
  const char* b = text_.data() + pos_;
  const char* e = text_.data() + text_.size();
  {
    const char* p = b;
    bool neg = p < e && *p == '-';
    if (neg) ++p;
    const char* ds = p;
    long long v = 0;
    while (p < e && unsigned(*p - '0') < 10 && p - ds < 18) v = v * 10 + (*p++ - '0');
    if (p != ds && (p == e || is_delim(*p))) {
      pos_ = size_t(p - text_.data());
      return neg ? -v : v;
    }
  }
  long long v;
  auto t = next(what);
  if (!parse_int(t, v)) fail("bad integer " + quote(t) + " (expected " + std::string(what) + ")");
  return v;
}

void Scanner::check_count(long long n, std::string_view what, double min_bytes_each,
                          long line) const {
  if (n < 0) fail_at(line, "negative " + std::string(what) + " count " + std::to_string(n));
  if (n > kMaxCount)
    fail_at(line, std::string(what) + " count " + std::to_string(n) + " exceeds 2^31-1");
  double need = static_cast<double>(n) * min_bytes_each;
  if (need > static_cast<double>(remaining()))
    fail_at(line, "header announces " + std::to_string(n) + " " + std::string(what) + " but only " +
                      std::to_string(remaining()) + " bytes remain (truncated file?)");
}

long long Scanner::count(std::string_view what, double min_bytes_each) {
  long long n = integer(std::string(what) + " count");
  check_count(n, what, min_bytes_each, line_);
  return n;
}

Index Scanner::index(Index n, std::string_view what) {
  long long v = integer(what);
  if (v < 0 || v >= n)
    fail(std::string(what) + " " + std::to_string(v) + " out of range [0, " + std::to_string(n) +
         ")");
  return static_cast<Index>(v);
}

void BinReader::fail(const std::string& msg) const {
  throw ParseError(file_, line_, "binary data at byte " + std::to_string(pos_) + ": " + msg);
}

void BinReader::need(size_t n, std::string_view what) {
  if (remaining() < n) fail("unexpected end of data (expected " + std::string(what) + ")");
}

std::uint64_t BinReader::raw(int size) {
  std::uint64_t v = 0;
  const auto* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
  if (big_)
    for (int i = 0; i < size; ++i) v = (v << 8) | p[i];
  else
    for (int i = size - 1; i >= 0; --i) v = (v << 8) | p[i];
  pos_ += size;
  return v;
}

std::int32_t BinReader::i32(std::string_view what) {
  need(4, what);
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(raw(4)));
}

float BinReader::f32(std::string_view what) {
  need(4, what);
  std::uint32_t u = static_cast<std::uint32_t>(raw(4));
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

double BinReader::scalar(int size, bool is_float, bool is_signed, std::string_view what) {
  need(size, what);
  std::uint64_t u = raw(size);
  if (is_float) {
    if (size == 4) {
      std::uint32_t u32 = static_cast<std::uint32_t>(u);
      float f;
      std::memcpy(&f, &u32, 4);
      return f;
    }
    double d;
    std::memcpy(&d, &u, 8);
    return d;
  }
  if (!is_signed) return static_cast<double>(u);
  switch (size) {
    case 1:
      return static_cast<std::int8_t>(u);
    case 2:
      return static_cast<std::int16_t>(u);
    case 4:
      return static_cast<std::int32_t>(u);
    default:
      return static_cast<double>(static_cast<std::int64_t>(u));
  }
}

}  // namespace sw::io::detail
