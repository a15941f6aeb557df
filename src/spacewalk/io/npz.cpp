// NumPy .npy arrays in a .npz archive (an uncompressed ZIP), written in one pass.
#include <spacewalk/io/npz.hpp>

#include <spacewalk/core/error.hpp>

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

struct Member {
  std::string name, header;
  std::uint64_t size = 0, offset = 0;
  std::uint32_t crc = 0;
  bool zip64 = false;
};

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

void write_npz(const std::vector<NpyArray>& arrays, const TextPut& put, bool zip64) {
  std::vector<Member> members;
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
    Member m;
    m.name = a.name + ".npy";
    m.header = npy_header(a.type, a.shape);
    m.size = m.header.size() + bytes;
    m.crc = crc_of(0, m.header);
    for (std::string_view p : a.pieces) m.crc = crc_of(m.crc, p);
    members.push_back(std::move(m));
  }
  Bytes b;
  // The fields a member's local and central headers share, from "version needed" to the
  // name's length (the sizes 0xffffffff where the ZIP64 extra field holds them).
  const auto common = [&](const Member& m) {
    b.u16(m.zip64 ? kVersion64 : kVersion);
    b.u16(0);  // flags
    b.u16(0);  // stored
    b.u16(kTime);
    b.u16(kDate);
    b.u32(m.crc);
    b.u32(m.zip64 ? kMax32 : std::uint32_t(m.size));
    b.u32(m.zip64 ? kMax32 : std::uint32_t(m.size));
    b.u16(std::uint16_t(m.name.size()));
  };
  std::uint64_t offset = 0;
  auto emit = [&](std::string_view t) {
    put(t);
    offset += t.size();
  };
  for (size_t i = 0; i < members.size(); ++i) {
    Member& m = members[i];
    m.offset = offset;
    m.zip64 = zip64 || m.size >= kMax32 || m.offset >= kMax32;
    b.clear();
    b.u32(kLocalHeader);
    common(m);
    b.u16(m.zip64 ? 20 : 0);
    b.text(m.name);
    if (m.zip64) {  // ZIP64 extra field: both sizes
      b.u16(1);
      b.u16(16);
      b.u64(m.size);
      b.u64(m.size);
    }
    emit(b.str());
    emit(m.header);
    for (std::string_view p : arrays[i].pieces) emit(p);
  }
  const std::uint64_t cd_offset = offset;
  for (const Member& m : members) {
    b.clear();
    b.u32(kCentralHeader);
    b.u16(kMadeByUnix | (m.zip64 ? kVersion64 : kVersion));
    common(m);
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
  const std::uint64_t cd_size = offset - cd_offset, count = members.size();
  const bool end64 = zip64 || cd_offset >= kMax32 || cd_size >= kMax32 || count >= kMax16;
  b.clear();
  if (end64) {
    const std::uint64_t end64_offset = offset;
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

}  // namespace sw::io
