#pragma once
/// \file scanner.hpp
/// In-memory tokenizer and binary reader shared by the file readers (internal to io/).
///
/// Every reader loads its file into memory once and walks it with a Scanner: tokens are
/// whitespace-delimited views into the buffer, numbers are parsed with std::from_chars (no
/// iostream per token), and the 1-based line number is tracked so every error can be
/// reported as `file:line: problem` (sw::ParseError). Counts announced by headers are checked
/// against the bytes that remain BEFORE anything is reserved.
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/read_file.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

namespace sw::io::detail {

/// Largest element count a header may announce; anything larger is rejected (fits Index).
inline constexpr long long kMaxCount = (1LL << 31) - 1;
/// Largest ambient dimension N accepted from a file header (nOFF, nMESH, .swc, PLY, MEDIT).
inline constexpr int kMaxDimension = 64;

using sw::read_file;  // core/read_file.hpp

/// std::bit_cast, which the libc++ of emscripten 3.1 lacks: the bytes of `from` as a `To`.
template <class To, class From>
To bit_cast(const From& from) {
  static_assert(sizeof(To) == sizeof(From) && std::is_trivially_copyable_v<From>);
  To to;
  std::memcpy(&to, &from, sizeof to);
  return to;
}

/// Parse a floating-point token (accepts a leading '+'; rejects trailing junk).
/// \return false when the token is not a number
bool parse_double(std::string_view tok, double& out);
/// Parse a decimal integer token (accepts a leading '+'; rejects trailing junk).
bool parse_int(std::string_view tok, long long& out);
/// True when the token is written as an integer (no '.', exponent, nan or inf).
bool is_integer_literal(std::string_view tok);
/// `'tok'`, shortened to 40 characters, for error messages.
std::string quote(std::string_view tok);
/// Shortest decimal text that reads back as exactly `x` (std::to_chars), appended to out.
void append_double(std::string& out, double x);
/// Decimal text of an integer, appended to out.
void append_int(std::string& out, long long x);

/// Whitespace tokenizer over a text buffer with '#' comments and line tracking.
class Scanner {
 public:
  /// \param text  whole buffer (must outlive the scanner)
  /// \param file  name used in error messages
  Scanner(std::string_view text, std::string file, size_t pos = 0, long line = 1)
      : text_(text), file_(std::move(file)), pos_(pos), line_(line) {}

  /// Geomview mode: '{', '}' and '<' are tokens of their own even when glued to others.
  void set_punctuation(bool on) { punct_ = on; }
  /// Whether '#' starts a comment (default true; PLY bodies have no comments).
  void set_comments(bool on) { comments_ = on; }

  /// Skip blanks and comments; true when no token is left.
  bool at_end();
  /// Next token, or an error naming `what` at end of file.
  std::string_view next(std::string_view what);
  /// Next token without consuming it (empty at end of file).
  std::string_view peek();
  /// Skip blanks and a comment on the current line only; true when a token follows on it.
  bool token_on_line();
  /// Move to the start of the next line.
  void skip_line();
  /// Step over n bytes of binary data, counting the newline bytes among them (so later lines
  /// keep their numbers in the file). \pre n <= remaining()
  void skip_bytes(size_t n);
  /// Binary data starts after the end of the current line: nothing but blanks may remain on
  /// it. 	hrow ParseError naming `what` when a token follows
  void begin_binary(std::string_view what);

  /// A finite double. \throw ParseError on a bad token, NaN/Inf or end of file
  double number(std::string_view what);
  /// A decimal integer. \throw ParseError on a bad token or end of file
  long long integer(std::string_view what);
  /// An element count in [0, 2^31-1] whose elements (each at least `min_bytes_each` bytes)
  /// can fit in the rest of the buffer; checked before the caller reserves anything.
  long long count(std::string_view what, double min_bytes_each);
  /// Check a count read elsewhere (binary headers) the same way.
  void check_count(long long n, std::string_view what, double min_bytes_each, long line) const;
  /// An index in [0, n). \throw ParseError when out of range or negative
  Index index(Index n, std::string_view what);

  size_t pos() const { return pos_; }
  long line() const { return line_; }
  void set_pos(size_t pos, long line) {
    pos_ = pos;
    line_ = line;
  }
  size_t remaining() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }
  std::string_view text() const { return text_; }
  const std::string& file() const { return file_; }

  /// \throw ParseError at the current line
  [[noreturn]] void fail(const std::string& msg) const { throw ParseError(file_, line_, msg); }
  [[noreturn]] void fail_at(long line, const std::string& msg) const {
    throw ParseError(file_, line, msg);
  }

 private:
  void skip_blanks(bool stop_at_newline);
  bool is_delim(char c) const {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' ||
           (comments_ && c == '#') || (punct_ && (c == '{' || c == '}' || c == '<'));
  }

  std::string_view text_;
  std::string file_;
  size_t pos_ = 0;
  long line_ = 1;
  bool punct_ = false;
  bool comments_ = true;
};

/// Reader of fixed-size binary values (Geomview binary OFF, binary PLY) with bounds checks.
class BinReader {
 public:
  BinReader(std::string_view data, size_t pos, bool big_endian, std::string file, long line)
      : data_(data), pos_(pos), big_(big_endian), file_(std::move(file)), line_(line) {}
  std::int32_t i32(std::string_view what);
  float f32(std::string_view what);
  /// One value of a PLY scalar type (size 1, 2, 4 or 8; is_float/is_signed pick the kind).
  double scalar(int size, bool is_float, bool is_signed, std::string_view what);
  size_t pos() const { return pos_; }
  size_t remaining() const { return pos_ < data_.size() ? data_.size() - pos_ : 0; }
  [[noreturn]] void fail(const std::string& msg) const;
  const std::string& file() const { return file_; }
  long line() const { return line_; }

 private:
  void need(size_t n, std::string_view what);
  std::uint64_t raw(int size);

  std::string_view data_;
  size_t pos_;
  bool big_;
  std::string file_;
  long line_;  ///< line of the header that introduced the binary data
};

}  // namespace sw::io::detail
