#pragma once
/// \file npz_writer.hpp
/// The archive of io/npz.hpp written member by member (internal to io/): whole members, or a
/// member whose first axis grows as its bytes are produced, its two headers (the ZIP local
/// header: CRC-32 and sizes; the .npy header: the shape) rewritten in place once it ends. Both
/// headers keep their length, so the bytes are those of write_npz() of the finished arrays.
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/io/npz.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sw::io::detail {

class NpzWriter {
 public:
  /// `put` receives the archive's bytes in order; `zip64`: ZIP64 records for every member.
  NpzWriter(TextPut put, bool zip64);
  /// A whole member (its pieces hold product(shape) elements: write_npz checks).
  void add(const NpyArray& a);
  /// A member whose shape is `shape` with its first axis counted by end_streamed(); its bytes
  /// follow through stream(). Without zip64 it must stay below 4 GiB (its local header has no
  /// room for the ZIP64 sizes, and its length cannot change).
  void begin_streamed(const std::string& name, NpyArray::Type type,
                      std::vector<std::int64_t> shape);
  /// More bytes of the streamed member.
  /// \throw ArgumentError when the member would reach 4 GiB without zip64 (nothing put)
  void stream(std::string_view bytes);
  /// End the streamed member: `rows` along its first axis (its bytes must be rows times the
  /// rest of the shape), its headers rewritten through `rewrite` (offsets from the archive's
  /// first byte).
  /// \throw ArgumentError when the bytes do not fit the shape
  void end_streamed(std::int64_t rows, const ByteRewrite& rewrite);
  /// The central directory and the end records.
  void finish();

 private:
  struct Member {
    std::string name, header;
    NpyArray::Type type = NpyArray::Type::kFloat64;
    std::vector<std::int64_t> shape;
    std::uint64_t size = 0, offset = 0;
    std::uint32_t crc = 0;
    bool zip64 = false;
  };
  std::string local_header(const Member& m) const;
  void emit(std::string_view t);

  TextPut put_;
  bool zip64_ = false;
  std::uint64_t offset_ = 0;
  std::vector<Member> members_;
  bool streaming_ = false;
  std::uint32_t stream_crc_ = 0;  // of the streamed member's data (its header comes later)
  std::uint64_t stream_bytes_ = 0;
};

}  // namespace sw::io::detail
