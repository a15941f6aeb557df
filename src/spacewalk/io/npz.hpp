#pragma once
/// \file npz.hpp
/// NumPy's binary formats, written: `.npy` arrays (format version 1.0: magic, header dict,
/// C-order little- or big-endian data as the host stores it) inside a `.npz` archive (an
/// uncompressed ZIP, ZIP64 where a size or offset needs it, as `numpy.savez` writes), so
/// `numpy.load(path)` reads it back without any other package.
#include <spacewalk/io/output.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sw::io {

/// One array of an archive: its name (the key `numpy.load` gives it; the member is
/// NAME.npy), its element type, its shape and its bytes, in C order, in one or more pieces.
struct NpyArray {
  /// Element types: numpy's float64, int64 and int32, in the host's byte order.
  enum class Type { kFloat64, kInt64, kInt32 };
  std::string name;                      ///< the key in the archive (member NAME.npy)
  Type type = Type::kFloat64;            ///< the element type
  std::vector<std::int64_t> shape;       ///< the extent of each axis, in C order
  std::vector<std::string_view> pieces;  ///< the data, product(shape) elements in all
};

/// The `.npy` header of an array (magic, version 1.0, header length, the dict
/// `{'descr': …, 'fortran_order': False, 'shape': (…), }` padded with spaces and a newline
/// to a multiple of 64 bytes, as numpy writes it).
/// \param type   the element type
/// \param shape  the extent of each axis
/// \return the header bytes, to be followed by the data
/// \throw ArgumentError for a negative dimension
std::string npy_header(NpyArray::Type type, const std::vector<std::int64_t>& shape);

/// Write the arrays as a `.npz` archive: ZIP members NAME.npy, stored (no compression),
/// CRC-32 checked, dated 1980-01-01 (the same arrays give the same bytes).
/// \param arrays  the members, in this order
/// \param put     receives the archive's bytes, in order
/// \param zip64  ZIP64 records for every member (otherwise only where a size or an offset
///               reaches 4 GiB, or the archive has 65535 members or more)
/// \throw ArgumentError when the pieces of an array do not hold product(shape) elements, or
///        two arrays have the same name (before anything is put); whatever `put` throws
void write_npz(const std::vector<NpyArray>& arrays, const TextPut& put, bool zip64 = false);

}  // namespace sw::io
