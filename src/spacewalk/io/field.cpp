// Scalar-field readers (PGM, PNG, NRRD, VTK STRUCTURED_POINTS) and the graph of a field as a
// height surface or a tetrahedral 3-manifold (see field.hpp).
#include <spacewalk/io/field.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/number_text.hpp>
#include <spacewalk/io/detail/scanner.hpp>
#include <spacewalk/mesh/kuhn.hpp>

#include <fmt/format.h>
#include <stb_image.h>
#if !SPACEWALK_NO_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace sw::io {

namespace {

/// zlib's largest deflate expansion ratio (RFC 1951 blocks: 258 bytes per 2 bits, ~1032:1):
/// a compressed stream shorter than needed / kMaxInflateRatio cannot hold the data.
constexpr long long kMaxInflateRatio = 1032;

/// Sample types of the binary encodings.
enum class Sample { kU8, kI8, kU16, kI16, kU32, kI32, kU64, kI64, kF32, kF64 };

int sample_bytes(Sample t) {
  switch (t) {
    case Sample::kU8:
    case Sample::kI8:
      return 1;
    case Sample::kU16:
    case Sample::kI16:
      return 2;
    case Sample::kU32:
    case Sample::kI32:
    case Sample::kF32:
      return 4;
    default:
      return 8;
  }
}

/// One sample of type t at p, big- or little-endian.
double decode(const unsigned char* p, Sample t, bool big_endian) {
  const int n = sample_bytes(t);
  std::uint64_t u = 0;
  for (int i = 0; i < n; ++i) u |= std::uint64_t(p[big_endian ? n - 1 - i : i]) << (8 * i);
  switch (t) {
    case Sample::kU8:
      return double(std::uint8_t(u));
    case Sample::kI8:
      return double(std::int8_t(std::uint8_t(u)));
    case Sample::kU16:
      return double(std::uint16_t(u));
    case Sample::kI16:
      return double(std::int16_t(std::uint16_t(u)));
    case Sample::kU32:
      return double(std::uint32_t(u));
    case Sample::kI32:
      return double(std::int32_t(std::uint32_t(u)));
    case Sample::kU64:
      return double(u);
    case Sample::kI64:
      return double(std::int64_t(u));
    case Sample::kF32:
      return double(detail::bit_cast<float>(std::uint32_t(u)));
    case Sample::kF64:
      return detail::bit_cast<double>(u);
  }
  return 0;
}

/// Line-by-line reading of a text header with 1-based line numbers for ParseError.
struct Cursor {
  std::string_view s;
  std::string name;
  size_t pos = 0;
  long line = 0;  ///< line of the last line returned

  bool at_end() const { return pos >= s.size(); }
  /// Next line without its terminator ("\n" or "\r\n"). \pre !at_end()
  std::string_view next() {
    const size_t e = s.find('\n', pos);
    std::string_view l = s.substr(pos, e == std::string_view::npos ? s.size() - pos : e - pos);
    pos = e == std::string_view::npos ? s.size() : e + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    ++line;
    return l;
  }
  [[noreturn]] void fail(const std::string& m, long at = -1) const {
    throw ParseError(name, at < 0 ? line : at, m);
  }
};

std::string_view trim(std::string_view v) {
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
  return v;
}

std::vector<std::string_view> words(std::string_view v) {
  std::vector<std::string_view> w;
  size_t i = 0;
  while (i < v.size()) {
    while (i < v.size() && std::isspace(static_cast<unsigned char>(v[i]))) ++i;
    size_t j = i;
    while (j < v.size() && !std::isspace(static_cast<unsigned char>(v[j]))) ++j;
    if (j > i) w.push_back(v.substr(i, j - i));
    i = j;
  }
  return w;
}

std::string lower(std::string_view v) {
  std::string r(v);
  std::transform(r.begin(), r.end(), r.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return r;
}

bool parse_double(std::string_view w, double& x) {
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  return sw::parse_double(w, x);
}

bool parse_count(std::string_view w, long long& n) {
  auto r = std::from_chars(w.data(), w.data() + w.size(), n);
  return r.ec == std::errc() && r.ptr == w.data() + w.size();
}

/// Axis sizes (1..3 entries after dropping size-1 axes): each ≥ 1, product ≤
/// kMaxFieldSamples; checked before any allocation.
void set_size(ScalarField& f, std::vector<long long> sizes, std::vector<double> spacing,
              const Cursor& c, long at) {
  if (spacing.size() != sizes.size()) c.fail("spacings and sizes differ in length", at);
  std::vector<long long> keep;
  std::vector<double> keep_sp;
  long long total = 1;
  for (size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] < 1) c.fail(fmt::format("axis size {} must be >= 1", sizes[i]), at);
    if (sizes[i] > kMaxFieldSamples || total > kMaxFieldSamples / sizes[i])
      c.fail(fmt::format("more than {} samples", kMaxFieldSamples), at);
    total *= sizes[i];
    if (sizes[i] > 1) keep.push_back(sizes[i]), keep_sp.push_back(spacing[i]);
  }
  if (keep.size() < 2 || keep.size() > 3)
    c.fail(fmt::format("a field needs 2 or 3 axes of more than one sample, got {}", keep.size()),
           at);
  f.dimension = static_cast<int>(keep.size());
  f.size = {1, 1, 1};
  f.spacing = {1, 1, 1};
  for (size_t i = 0; i < keep.size(); ++i) {
    f.size[i] = keep[i];
    if (!(keep_sp[i] > 0) || !std::isfinite(keep_sp[i]))
      c.fail(fmt::format("spacing {} must be positive and finite", keep_sp[i]), at);
    f.spacing[i] = keep_sp[i];
  }
}

long long total_samples(const ScalarField& f) {
  return f.size[0] * f.size[1] * f.size[2];
}

/// Binary samples starting at c.pos (bytes at hand must suffice: checked before allocating).
void read_binary(ScalarField& f, std::string_view data, Sample t, bool big, const Cursor& c,
                 long at) {
  const long long n = total_samples(f), bytes = n * sample_bytes(t);
  if (static_cast<long long>(data.size()) < bytes)
    c.fail(fmt::format("data ends after {} of {} bytes", data.size(), bytes), at);
  f.values.resize(static_cast<size_t>(n));
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  for (long long i = 0; i < n; ++i) {
    f.values[size_t(i)] = decode(p + i * sample_bytes(t), t, big);
    if (!std::isfinite(f.values[size_t(i)])) c.fail(fmt::format("sample {} is not finite", i), at);
  }
}

/// Whitespace-separated text samples from c.pos on; line numbers continue the header's.
void read_ascii(ScalarField& f, Cursor& c) {
  const long long n = total_samples(f);
  // Every sample needs a digit and a separator: refuse a short file before allocating.
  if (static_cast<long long>(c.s.size() - c.pos) < 2 * n - 1)
    c.fail(fmt::format("too little data for {} samples", n), c.line + 1);
  f.values.clear();
  f.values.reserve(static_cast<size_t>(n));
  while (!c.at_end() && static_cast<long long>(f.values.size()) < n) {
    for (std::string_view w : words(c.next())) {
      if (w.front() == '#') break;
      if (static_cast<long long>(f.values.size()) == n) break;
      double x;
      if (!parse_double(w, x) || !std::isfinite(x))
        c.fail(fmt::format("bad sample '{}'", std::string(w.substr(0, 40))));
      f.values.push_back(x);
    }
  }
  if (static_cast<long long>(f.values.size()) < n)
    c.fail(fmt::format("data ends after {} of {} samples", f.values.size(), n));
}

// ---- PGM ---------------------------------------------------------------------------------

ScalarField read_pgm(std::string_view bytes, const std::string& name) {
  Cursor c{bytes, name};
  ScalarField f;
  f.name = name;
  const bool binary = bytes[1] == '5';
  // Header: magic, width, height, maxval, separated by whitespace and '#' comments.
  size_t p = 2;
  long line = 1;
  long long v[3];
  for (int k = 0; k < 3; ++k) {
    for (;;) {
      while (p < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[p])))
        line += bytes[p++] == '\n';
      if (p < bytes.size() && bytes[p] == '#') {
        while (p < bytes.size() && bytes[p] != '\n') ++p;
        continue;
      }
      break;
    }
    size_t q = p;
    while (q < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[q]))) ++q;
    if (q == p || !parse_count(bytes.substr(p, q - p), v[k]))
      c.fail(k == 0   ? "PGM: expected the width"
             : k == 1 ? "PGM: expected the height"
                      : "PGM: expected maxval",
             line);
    p = q;
  }
  if (v[2] < 1 || v[2] > 65535) c.fail(fmt::format("PGM: maxval {} not in 1..65535", v[2]), line);
  set_size(f, {v[0], v[1]}, {1.0, 1.0}, c, line);
  if (p >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[p])))
    c.fail("PGM: expected whitespace after maxval", line);
  line += bytes[p] == '\n';
  ++p;
  if (binary) {
    read_binary(f, bytes.substr(p), v[2] < 256 ? Sample::kU8 : Sample::kU16, true, c, line);
  } else {
    c.pos = p;
    c.line = line - 1;
    read_ascii(f, c);
  }
  const double maxval = static_cast<double>(v[2]);
  for (double& x : f.values) {
    if (x < 0 || x > maxval) c.fail(fmt::format("PGM: sample {} outside 0..{}", x, v[2]), line);
    x /= maxval;
  }
  return f;
}

// ---- PNG (stb_image) ---------------------------------------------------------------------

ScalarField read_png(std::string_view bytes, const std::string& name) {
  Cursor c{bytes, name};
  ScalarField f;
  f.name = name;
  const auto* p = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = bytes.size() > size_t(std::numeric_limits<int>::max())
                      ? std::numeric_limits<int>::max()
                      : static_cast<int>(bytes.size());
  int w = 0, h = 0, ch = 0;
  if (!stbi_info_from_memory(p, len, &w, &h, &ch))
    c.fail(std::string("PNG: ") + stbi_failure_reason(), 0);
  set_size(f, {w, h}, {1.0, 1.0}, c, 0);  // bounded before stb allocates
  const bool deep = stbi_is_16_bit_from_memory(p, len);
  const double top = deep ? 65535.0 : 255.0;
  f.values.resize(size_t(w) * size_t(h));
  if (deep) {
    stbi_us* d = stbi_load_16_from_memory(p, len, &w, &h, &ch, 1);
    if (!d) c.fail(std::string("PNG: ") + stbi_failure_reason(), 0);
    for (size_t i = 0; i < f.values.size(); ++i) f.values[i] = d[i] / top;
    stbi_image_free(d);
  } else {
    stbi_uc* d = stbi_load_from_memory(p, len, &w, &h, &ch, 1);
    if (!d) c.fail(std::string("PNG: ") + stbi_failure_reason(), 0);
    for (size_t i = 0; i < f.values.size(); ++i) f.values[i] = d[i] / top;
    stbi_image_free(d);
  }
  return f;
}

// ---- NRRD --------------------------------------------------------------------------------

bool nrrd_type(std::string_view v, Sample& t) {
  static const std::pair<const char*, Sample> names[] = {{"signed char", Sample::kI8},
                                                         {"int8", Sample::kI8},
                                                         {"int8_t", Sample::kI8},
                                                         {"uchar", Sample::kU8},
                                                         {"unsigned char", Sample::kU8},
                                                         {"uint8", Sample::kU8},
                                                         {"uint8_t", Sample::kU8},
                                                         {"short", Sample::kI16},
                                                         {"short int", Sample::kI16},
                                                         {"signed short", Sample::kI16},
                                                         {"signed short int", Sample::kI16},
                                                         {"int16", Sample::kI16},
                                                         {"int16_t", Sample::kI16},
                                                         {"ushort", Sample::kU16},
                                                         {"unsigned short", Sample::kU16},
                                                         {"unsigned short int", Sample::kU16},
                                                         {"uint16", Sample::kU16},
                                                         {"uint16_t", Sample::kU16},
                                                         {"int", Sample::kI32},
                                                         {"signed int", Sample::kI32},
                                                         {"int32", Sample::kI32},
                                                         {"int32_t", Sample::kI32},
                                                         {"uint", Sample::kU32},
                                                         {"unsigned int", Sample::kU32},
                                                         {"uint32", Sample::kU32},
                                                         {"uint32_t", Sample::kU32},
                                                         {"longlong", Sample::kI64},
                                                         {"long long", Sample::kI64},
                                                         {"long long int", Sample::kI64},
                                                         {"signed long long", Sample::kI64},
                                                         {"int64", Sample::kI64},
                                                         {"int64_t", Sample::kI64},
                                                         {"ulonglong", Sample::kU64},
                                                         {"unsigned long long", Sample::kU64},
                                                         {"unsigned long long int", Sample::kU64},
                                                         {"uint64", Sample::kU64},
                                                         {"uint64_t", Sample::kU64},
                                                         {"float", Sample::kF32},
                                                         {"double", Sample::kF64}};
  const std::string l = lower(v);
  for (const auto& [n, s] : names)
    if (l == n) return t = s, true;
  return false;
}

ScalarField read_nrrd(std::string_view bytes, const std::string& name) {
  Cursor c{bytes, name};
  ScalarField f;
  f.name = name;
  const std::string_view magic = c.next();
  if (magic.size() != 8 || magic.substr(0, 7) != "NRRD000" || magic[7] < '1' || magic[7] > '5')
    c.fail("NRRD: expected the magic NRRD0001..NRRD0005");
  long long dim = -1;
  std::vector<long long> sizes;
  std::vector<double> spacings;
  Sample type = Sample::kU8;
  bool have_type = false, have_endian = false, big = false;
  std::string encoding;
  long size_line = 0, enc_line = 0;
  while (true) {
    if (c.at_end()) c.fail("NRRD: header ends without the blank line before the data");
    const std::string_view l = c.next();
    if (l.empty()) break;
    if (l.front() == '#') continue;
    if (l.find(":=") != std::string_view::npos) continue;  // key/value pairs: free text
    const size_t colon = l.find(": ");
    if (colon == std::string_view::npos) c.fail("NRRD: expected 'field: value'");
    const std::string key = lower(trim(l.substr(0, colon)));
    const std::string_view val = trim(l.substr(colon + 2));
    if (key == "dimension") {
      if (!parse_count(val, dim) || dim < 1 || dim > 16) c.fail("NRRD: bad dimension");
    } else if (key == "type") {
      if (!nrrd_type(val, type)) c.fail("NRRD: unsupported type '" + std::string(val) + "'");
      have_type = true;
    } else if (key == "sizes") {
      size_line = c.line;
      for (auto w : words(val)) {
        long long n;
        if (!parse_count(w, n)) c.fail("NRRD: bad size '" + std::string(w) + "'");
        sizes.push_back(n);
      }
    } else if (key == "spacings") {
      for (auto w : words(val)) {
        double x;
        if (lower(w) == "nan")
          x = 1.0;  // an axis without spacing
        else if (!parse_double(w, x))
          c.fail("NRRD: bad spacing '" + std::string(w) + "'");
        spacings.push_back(x);
      }
    } else if (key == "encoding") {
      encoding = lower(val);
      enc_line = c.line;
    } else if (key == "endian") {
      const std::string e = lower(val);
      if (e != "little" && e != "big") c.fail("NRRD: endian must be little or big");
      big = e == "big";
      have_endian = true;
    } else if (key == "data file" || key == "datafile") {
      c.fail("NRRD: detached data files are not supported (attach the data)");
    } else if (key == "line skip" || key == "lineskip" || key == "byte skip" || key == "byteskip") {
      long long n;
      if (!parse_count(val, n) || n != 0) c.fail("NRRD: line/byte skip is not supported");
    }
  }
  const long data_line = c.line + 1;
  if (dim < 0) c.fail("NRRD: missing 'dimension'", data_line - 1);
  if (!have_type) c.fail("NRRD: missing 'type'", data_line - 1);
  if (static_cast<long long>(sizes.size()) != dim)
    c.fail(fmt::format("NRRD: 'sizes' has {} entries, dimension is {}", sizes.size(), dim),
           size_line ? size_line : data_line - 1);
  if (spacings.empty()) spacings.assign(sizes.size(), 1.0);
  if (spacings.size() != sizes.size()) c.fail("NRRD: 'spacings' and 'sizes' differ in length");
  set_size(f, sizes, spacings, c, size_line);
  const long long n = total_samples(f), bytes_needed = n * sample_bytes(type);
  if (sample_bytes(type) > 1 && !have_endian && encoding != "ascii" && encoding != "text" &&
      encoding != "txt")
    c.fail("NRRD: missing 'endian' for a multi-byte type", enc_line);
  const std::string_view data = bytes.substr(c.pos);
  if (encoding == "raw") {
    read_binary(f, data, type, big, c, data_line);
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    read_ascii(f, c);
  } else if (encoding == "gzip" || encoding == "gz") {
    if (static_cast<long long>(data.size()) * kMaxInflateRatio < bytes_needed)
      c.fail(
          fmt::format("NRRD: {} compressed bytes cannot hold {} bytes", data.size(), bytes_needed),
          data_line);
#if SPACEWALK_NO_ZLIB
    c.fail("NRRD: gzip data is not read in this build (no zlib): save it with encoding raw",
           enc_line);
#else
    std::string out(static_cast<size_t>(bytes_needed), '\0');
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) c.fail("NRRD: zlib init failed", data_line);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = static_cast<uInt>(std::min<size_t>(data.size(), std::numeric_limits<uInt>::max()));
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int rc = inflate(&z, Z_FINISH);
    const size_t got = out.size() - z.avail_out;
    inflateEnd(&z);
    if (rc != Z_STREAM_END && !(rc == Z_BUF_ERROR && got == out.size()) && rc != Z_OK)
      c.fail(fmt::format("NRRD: gzip data is corrupt ({})", z.msg ? z.msg : "zlib error"),
             data_line);
    if (got < out.size())
      c.fail(fmt::format("NRRD: gzip data ends after {} of {} bytes", got, out.size()), data_line);
    read_binary(f, out, type, big, c, data_line);
#endif
  } else if (encoding.empty()) {
    c.fail("NRRD: missing 'encoding'", data_line - 1);
  } else {
    c.fail("NRRD: unsupported encoding '" + encoding + "' (raw, ascii or gzip)", enc_line);
  }
  return f;
}

// ---- VTK legacy STRUCTURED_POINTS --------------------------------------------------------

bool vtk_type(std::string_view v, Sample& t) {
  static const std::pair<const char*, Sample> names[] = {
      {"bit", Sample::kU8},    {"unsigned_char", Sample::kU8},
      {"char", Sample::kI8},   {"unsigned_short", Sample::kU16},
      {"short", Sample::kI16}, {"unsigned_int", Sample::kU32},
      {"int", Sample::kI32},   {"unsigned_long", Sample::kU64},
      {"long", Sample::kI64},  {"float", Sample::kF32},
      {"double", Sample::kF64}};
  const std::string l = lower(v);
  if (l == "bit") return false;  // packed bits: not a scalar field
  for (const auto& [n, s] : names)
    if (l == n) return t = s, true;
  return false;
}

ScalarField read_vtk(std::string_view bytes, const std::string& name) {
  Cursor c{bytes, name};
  ScalarField f;
  f.name = name;
  c.next();  // "# vtk DataFile Version x.y", checked by the caller
  if (c.at_end()) c.fail("VTK: missing the title line");
  c.next();
  if (c.at_end()) c.fail("VTK: missing ASCII or BINARY");
  const std::string mode = lower(trim(c.next()));
  if (mode != "ascii" && mode != "binary") c.fail("VTK: expected ASCII or BINARY");
  std::vector<long long> dims;
  std::vector<double> spacing{1, 1, 1};
  long long point_data = -1;
  long dims_line = 0;
  bool dataset = false;
  Sample type = Sample::kF32;
  for (;;) {
    if (c.at_end()) c.fail("VTK: no SCALARS section");
    const std::string_view l = c.next();
    const auto w = words(l);
    if (w.empty()) continue;
    const std::string key = lower(w[0]);
    auto need = [&](size_t k) {
      if (w.size() != k + 1) c.fail(fmt::format("VTK: {} expects {} values", w[0], k));
    };
    if (key == "dataset") {
      if (w.size() != 2 || lower(w[1]) != "structured_points")
        c.fail(w.size() == 2 && (lower(w[1]) == "unstructured_grid" || lower(w[1]) == "polydata")
                   ? "VTK: DATASET " + std::string(w[1]) +
                         " is a mesh, not a scalar field: open it without field:"
                   : "VTK: only DATASET STRUCTURED_POINTS is a scalar field");
      dataset = true;
    } else if (key == "dimensions") {
      need(3);
      if (!dims.empty()) c.fail("VTK: DIMENSIONS given twice");
      dims_line = c.line;
      for (int i = 0; i < 3; ++i) {
        long long n;
        if (!parse_count(w[1 + i], n)) c.fail("VTK: bad dimension '" + std::string(w[1 + i]) + "'");
        dims.push_back(n);
      }
    } else if (key == "spacing" || key == "aspect_ratio") {
      need(3);
      for (int i = 0; i < 3; ++i)
        if (!parse_double(w[1 + i], spacing[i])) c.fail("VTK: bad spacing");
    } else if (key == "origin") {
      need(3);
      for (int i = 0; i < 3; ++i) {
        double x;
        if (!parse_double(w[1 + i], x)) c.fail("VTK: bad origin");
      }
    } else if (key == "point_data") {
      need(1);
      if (!parse_count(w[1], point_data)) c.fail("VTK: bad POINT_DATA count");
    } else if (key == "scalars") {
      if (!dataset) c.fail("VTK: SCALARS before DATASET STRUCTURED_POINTS");
      if (dims.empty()) c.fail("VTK: SCALARS before DIMENSIONS");
      if (point_data < 0) c.fail("VTK: SCALARS outside POINT_DATA");
      if (w.size() < 3 || w.size() > 4) c.fail("VTK: expected SCALARS name type [components]");
      if (!vtk_type(w[2], type)) c.fail("VTK: unsupported scalar type '" + std::string(w[2]) + "'");
      long long comps = 1;
      if (w.size() == 4 && (!parse_count(w[3], comps) || comps != 1))
        c.fail("VTK: only one scalar component is supported");
      break;
    } else if (key == "cell_data" || key == "field" || key == "vectors" || key == "tensors" ||
               key == "normals" || key == "color_scalars" || key == "texture_coordinates") {
      c.fail("VTK: " + std::string(w[0]) + " is not a point scalar field");
    } else {
      c.fail("VTK: unknown keyword '" + std::string(w[0].substr(0, 40)) + "'");
    }
  }
  set_size(f, dims, spacing, c, dims_line);
  if (point_data != total_samples(f))
    c.fail(fmt::format("VTK: POINT_DATA {} differs from the {} grid points", point_data,
                       total_samples(f)));
  // Optional LOOKUP_TABLE line; else the data starts here.
  const size_t save = c.pos;
  const long save_line = c.line;
  if (!c.at_end()) {
    const auto w = words(c.next());
    if (w.empty() || lower(w[0]) != "lookup_table") c.pos = save, c.line = save_line;
  }
  if (mode == "binary")
    read_binary(f, bytes.substr(c.pos), type, true, c, c.line + 1);
  else
    read_ascii(f, c);
  return f;
}

}  // namespace

ScalarField read_field_from_memory(std::string_view bytes, const std::string& name) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
    return read_pgm(bytes, name);
  if (bytes.size() >= 8 && bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8))
    return read_png(bytes, name);
  if (bytes.substr(0, 4) == "NRRD") return read_nrrd(bytes, name);
  if (lower(bytes.substr(0, 22)) == "# vtk datafile version") return read_vtk(bytes, name);
  throw ParseError(name, 1,
                   "not a scalar field (PGM P2/P5, PNG, NRRD or VTK STRUCTURED_POINTS expected)");
}

ScalarField read_field(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw ParseError(path, 0, "read error");
  return read_field_from_memory(bytes, path);
}

MeshData field_mesh(const ScalarField& f, const FieldMeshOptions& opts) {
  if (!std::isfinite(opts.scale)) throw ArgumentError("field: scale must be finite");
  if (opts.step < 1) throw ArgumentError("field: step must be >= 1");
  if (f.dimension != 2 && f.dimension != 3) throw ArgumentError("field: dimension must be 2 or 3");
  if (static_cast<long long>(f.values.size()) != f.size[0] * f.size[1] * f.size[2])
    throw ArgumentError("field: value count does not match the grid");
  const int D = f.dimension;
  // Sample indices kept per axis: every step-th, and the last one.
  std::array<std::vector<long long>, 3> idx;
  long long nverts = 1;
  double extent = 0;
  for (int a = 0; a < 3; ++a) {
    if (a >= D) {
      idx[a] = {0};
      continue;
    }
    for (long long i = 0; i < f.size[a]; i += opts.step) idx[a].push_back(i);
    if (idx[a].back() != f.size[a] - 1) idx[a].push_back(f.size[a] - 1);
    if (idx[a].size() < 2)
      throw ArgumentError(fmt::format("field {}: axis {} has fewer than 2 samples", f.name, a));
    nverts *= static_cast<long long>(idx[a].size());
    extent = std::max(extent, double(f.size[a] - 1) * f.spacing[a]);
  }
  if (nverts > kMaxFieldSamples)
    throw ArgumentError(fmt::format("field {}: {} vertices, more than {} (use step=)", f.name,
                                    nverts, kMaxFieldSamples));
  const long long nx = idx[0].size(), ny = idx[1].size(), nz = idx[2].size();
  MeshData m;
  m.N = D + 1;
  m.K = D;
  m.name = f.name;
  m.positions.reserve(static_cast<size_t>(nverts * m.N));
  for (long long k = 0; k < nz; ++k)
    for (long long j = 0; j < ny; ++j)
      for (long long i = 0; i < nx; ++i) {
        const long long g = idx[0][i] + f.size[0] * (idx[1][j] + f.size[1] * idx[2][k]);
        m.positions.push_back(double(idx[0][i]) * f.spacing[0] / extent);
        m.positions.push_back(double(idx[1][j]) * f.spacing[1] / extent);
        if (D == 3) m.positions.push_back(double(idx[2][k]) * f.spacing[2] / extent);
        m.positions.push_back(opts.scale * f.values[size_t(g)]);
      }
  auto v = [&](long long i, long long j, long long k) {
    return static_cast<Index>(i + nx * (j + ny * k));
  };
  if (D == 2) {
    m.simplices.reserve(static_cast<size_t>(6 * (nx - 1) * (ny - 1)));
    for (long long j = 0; j + 1 < ny; ++j)
      for (long long i = 0; i + 1 < nx; ++i) {  // both triangles counter-clockwise in x–y
        for (Index x : {v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0)}) m.simplices.push_back(x);
        for (Index x : {v(i, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0)}) m.simplices.push_back(x);
      }
    return m;
  }
  m.simplices.reserve(static_cast<size_t>(24 * (nx - 1) * (ny - 1) * (nz - 1)));
  for (long long k = 0; k + 1 < nz; ++k)
    for (long long j = 0; j + 1 < ny; ++j)
      for (long long i = 0; i + 1 < nx; ++i) {
        Index c[8];
        for (int b = 0; b < 8; ++b) c[b] = v(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
        kuhn_tetrahedra(c, m.simplices);
      }
  return m;
}

}  // namespace sw::io
