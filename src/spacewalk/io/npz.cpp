// NumPy .npy arrays in a .npz archive (an uncompressed ZIP), written in one pass; a member may be
// streamed, its headers rewritten in place at its end.
#include <spacewalk/io/npz.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/detail/npz_writer.hpp>

#if !SPACEWALK_NO_ZLIB
#include <zlib.h>
#endif

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <set>

namespace sw::io {

namespace {

constexpr std::uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEnd = 0x06054b50,
                        kEnd64 = 0x06064b50, kEnd64Locator = 0x07064b50;
// ZIP "version needed to extract": 2.0 for stored members, 4.5 for ZIP64 records.
constexpr std::uint16_t kVersion = 20, kVersion64 = 45;
// Made by a Unix system (high byte 3), so the external attributes are its file mode.
constexpr std::uint16_t kMadeByUnix = 3 << 8;
constexpr std::uint32_t kRegularFile644 = 0100644u << 16;
// MS-DOS date of 1980-01-01 (the earliest a ZIP can hold), time 00:00.
constexpr std::uint16_t kDate = (0 << 9) | (1 << 5) | 1, kTime = 0;
constexpr std::uint32_t kMax32 = 0xffffffffu;
constexpr std::uint16_t kMax16 = 0xffff;

size_t element_size(NpyArray::Type t) {
  return t == NpyArray::Type::kInt32 ? 4 : 8;
}

const char* descr(NpyArray::Type t) {
  constexpr bool little = std::endian::native == std::endian::little;
  switch (t) {
    case NpyArray::Type::kFloat64:
      return little ? "<f8" : ">f8";
    case NpyArray::Type::kInt64:
      return little ? "<i8" : ">i8";
    case NpyArray::Type::kInt32:
      return little ? "<i4" : ">i4";
  }
  return "?";
}

/// Little-endian fields of the ZIP records.
class Bytes {
 public:
  void u16(std::uint16_t v) { append(v, 2); }
  void u32(std::uint32_t v) { append(v, 4); }
  void u64(std::uint64_t v) { append(v, 8); }
  void text(std::string_view t) { s_.append(t); }
  const std::string& str() const { return s_; }
  void clear() { s_.clear(); }

 private:
  void append(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) s_.push_back(char((v >> (8 * i)) & 0xff));
  }
  std::string s_;
};

#if SPACEWALK_NO_ZLIB
// A build without zlib (the web page): ZIP's CRC-32 (reflected polynomial 0xEDB88320), by table.
std::uint32_t crc_of(std::uint32_t crc, std::string_view b) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (const char ch : b) crc = table[(crc ^ std::uint8_t(ch)) & 0xff] ^ (crc >> 8);
  return ~crc;
}
#else
std::uint32_t crc_of(std::uint32_t crc, std::string_view b) {
  while (!b.empty()) {  // zlib's length is a uInt
    const size_t n = std::min<size_t>(b.size(), size_t(1) << 30);
    crc = std::uint32_t(crc32(crc, reinterpret_cast<const Bytef*>(b.data()), uInt(n)));
    b.remove_prefix(n);
  }
  return crc;
}
#endif

/// CRC-32 of A followed by B, from the CRCs of both and B's length.
std::uint32_t crc_combine(std::uint32_t crc_a, std::uint32_t crc_b, std::uint64_t len_b) {
#if SPACEWALK_NO_ZLIB
  // CRC-32 is affine: the raw register of A fed len_b zero bytes, plus B's CRC.
  static const std::string zeros(4096, '\0');
  std::uint32_t r = crc_a;
  while (len_b > 0) {
    const size_t n = size_t(std::min<std::uint64_t>(len_b, zeros.size()));
    r = ~crc_of(~r, std::string_view(zeros.data(), n));
    len_b -= n;
  }
  return r ^ crc_b;
#else
  return std::uint32_t(crc32_combine(crc_a, crc_b, z_off_t(len_b)));
#endif
}

/// The fields a member's local and central headers share, from "version needed" to the name's
/// length (the sizes 0xffffffff where the ZIP64 extra field holds them).
void common_fields(Bytes& b, bool zip64, std::uint32_t crc, std::uint64_t size,
                   const std::string& name) {
  b.u16(zip64 ? kVersion64 : kVersion);
  b.u16(0);  // flags
  b.u16(0);  // stored
  b.u16(kTime);
  b.u16(kDate);
  b.u32(crc);
  b.u32(zip64 ? kMax32 : std::uint32_t(size));
  b.u32(zip64 ? kMax32 : std::uint32_t(size));
  b.u16(std::uint16_t(name.size()));
}

}  // namespace

std::string npy_header(NpyArray::Type type, const std::vector<std::int64_t>& shape) {
  std::string dict =
      std::string("{'descr': '") + descr(type) + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (shape[i] < 0) throw ArgumentError("npy: a negative dimension in the shape");
    dict += std::to_string(shape[i]);
    if (shape.size() == 1 || i + 1 < shape.size()) dict += shape.size() == 1 ? "," : ", ";
  }
  dict += "), }";
  // Magic (6), version (2), header length (2), then the dict padded to a multiple of 64.
  constexpr size_t kPrefix = 10;
  const size_t total = (kPrefix + dict.size() + 1 + 63) / 64 * 64;
  dict.append(total - kPrefix - dict.size() - 1, ' ');
  dict.push_back('\n');
  std::string h("\x93NUMPY\x01\x00", 8);
  h.push_back(char(dict.size() & 0xff));
  h.push_back(char(dict.size() >> 8));
  h.append(dict);
  return h;
}

namespace detail {

NpzWriter::NpzWriter(TextPut put, bool zip64) : put_(std::move(put)), zip64_(zip64) {}

void NpzWriter::emit(std::string_view t) {
  put_(t);
  offset_ += t.size();
}

std::string NpzWriter::local_header(const Member& m) const {
  Bytes b;
  b.u32(kLocalHeader);
  common_fields(b, m.zip64, m.crc, m.size, m.name);
  b.u16(m.zip64 ? 20 : 0);
  b.text(m.name);
  if (m.zip64) {  // ZIP64 extra field: both sizes
    b.u16(1);
    b.u16(16);
    b.u64(m.size);
    b.u64(m.size);
  }
  return b.str();
}

void NpzWriter::add(const NpyArray& a) {
  Member m;
  m.name = a.name + ".npy";
  m.header = npy_header(a.type, a.shape);
  m.size = m.header.size();
  for (std::string_view p : a.pieces) m.size += p.size();
  m.crc = crc_of(0, m.header);
  for (std::string_view p : a.pieces) m.crc = crc_of(m.crc, p);
  m.offset = offset_;
  m.zip64 = zip64_ || m.size >= kMax32 || m.offset >= kMax32;
  emit(local_header(m));
  emit(m.header);
  for (std::string_view p : a.pieces) emit(p);
  members_.push_back(std::move(m));
}

void NpzWriter::begin_streamed(const std::string& name, NpyArray::Type type,
                               std::vector<std::int64_t> shape) {
  if (shape.empty()) throw ArgumentError("npz: a streamed array needs a first axis");
  Member m;
  m.name = name + ".npy";
  m.type = type;
  m.shape = std::move(shape);
  m.shape[0] = 0;
  m.header = npy_header(type, m.shape);
  m.offset = offset_;
  m.zip64 = zip64_ || m.offset >= kMax32;
  emit(local_header(m));
  emit(m.header);
  members_.push_back(std::move(m));
  streaming_ = true;
  stream_crc_ = 0;
  stream_bytes_ = 0;
}

void NpzWriter::stream(std::string_view bytes) {
  const Member& m = members_.back();
  if (!m.zip64 && m.header.size() + stream_bytes_ + bytes.size() >= kMax32)
    throw ArgumentError("npz: array '" + m.name +
                        "' reaches 4 GiB in an archive begun without ZIP64 records");
  stream_crc_ = crc_of(stream_crc_, bytes);
  stream_bytes_ += bytes.size();
  emit(bytes);
}

void NpzWriter::end_streamed(std::int64_t rows, const ByteRewrite& rewrite) {
  Member& m = members_.back();
  std::uint64_t row_bytes = element_size(m.type);
  for (size_t i = 1; i < m.shape.size(); ++i) row_bytes *= std::uint64_t(m.shape[i]);
  if (rows < 0 || std::uint64_t(rows) * row_bytes != stream_bytes_)
    throw ArgumentError("npz: array '" + m.name + "' holds " + std::to_string(stream_bytes_) +
                        " bytes, not " + std::to_string(rows) + " rows");
  m.shape[0] = rows;
  std::string header = npy_header(m.type, m.shape);
  // Both lengths are fixed: 128 bytes of .npy header for any one- or two-axis shape (its
  // dict has at most 95 characters), and the local header's ZIP64 field decided at the start.
  if (header.size() != m.header.size())
    throw ArgumentError("npz: the header of array '" + m.name + "' changed its length");
  m.header = std::move(header);
  m.size = m.header.size() + stream_bytes_;
  m.crc = crc_combine(crc_of(0, m.header), stream_crc_, stream_bytes_);
  const std::string local = local_header(m);
  rewrite(m.offset, local);
  rewrite(m.offset + local.size(), m.header);
  streaming_ = false;
}

void NpzWriter::finish() {
  const std::uint64_t cd_offset = offset_;
  Bytes b;
  for (const Member& m : members_) {
    b.clear();
    b.u32(kCentralHeader);
    b.u16(kMadeByUnix | (m.zip64 ? kVersion64 : kVersion));
    common_fields(b, m.zip64, m.crc, m.size, m.name);
    b.u16(m.zip64 ? 28 : 0);
    b.u16(0);  // comment
    b.u16(0);  // disk
    b.u16(0);  // internal attributes
    b.u32(kRegularFile644);
    b.u32(m.zip64 ? kMax32 : std::uint32_t(m.offset));
    b.text(m.name);
    if (m.zip64) {  // the fields written as 0xffffffff, in order
      b.u16(1);
      b.u16(24);
      b.u64(m.size);
      b.u64(m.size);
      b.u64(m.offset);
    }
    emit(b.str());
  }
  const std::uint64_t cd_size = offset_ - cd_offset, count = members_.size();
  const bool end64 = zip64_ || cd_offset >= kMax32 || cd_size >= kMax32 || count >= kMax16;
  b.clear();
  if (end64) {
    const std::uint64_t end64_offset = offset_;
    b.u32(kEnd64);
    b.u64(44);  // the size of the rest of this record
    b.u16(kMadeByUnix | kVersion64);
    b.u16(kVersion64);
    b.u32(0);
    b.u32(0);
    b.u64(count);
    b.u64(count);
    b.u64(cd_size);
    b.u64(cd_offset);
    b.u32(kEnd64Locator);
    b.u32(0);
    b.u64(end64_offset);
    b.u32(1);
  }
  b.u32(kEnd);
  b.u16(0);
  b.u16(0);
  b.u16(count >= kMax16 ? kMax16 : std::uint16_t(count));
  b.u16(count >= kMax16 ? kMax16 : std::uint16_t(count));
  b.u32(cd_size >= kMax32 ? kMax32 : std::uint32_t(cd_size));
  b.u32(cd_offset >= kMax32 ? kMax32 : std::uint32_t(cd_offset));
  b.u16(0);  // comment
  emit(b.str());
}

}  // namespace detail

void write_npz(const std::vector<NpyArray>& arrays, const TextPut& put, bool zip64) {
  std::set<std::string> names;
  for (const NpyArray& a : arrays) {
    if (!names.insert(a.name).second) throw ArgumentError("npz: two arrays named '" + a.name + "'");
    std::uint64_t elements = 1;
    for (std::int64_t d : a.shape) {
      if (d < 0) throw ArgumentError("npz: array '" + a.name + "' has a negative dimension");
      elements *= std::uint64_t(d);
    }
    std::uint64_t bytes = 0;
    for (std::string_view p : a.pieces) bytes += p.size();
    if (bytes != elements * element_size(a.type))
      throw ArgumentError("npz: array '" + a.name + "' holds " + std::to_string(bytes) +
                          " bytes, its shape needs " +
                          std::to_string(elements * element_size(a.type)));
  }
  detail::NpzWriter w(put, zip64);
  for (const NpyArray& a : arrays) w.add(a);
  w.finish();
}

}  // namespace sw::io
