#pragma once
/// \file path_arrays.hpp
/// Many paths of R^N in three flat arrays, path after path: what a family of walks records in
/// bulk, what the binary path output (`.npz`) holds and what the Python module hands out as
/// NumPy arrays without a copy.
///
/// Path k is points [offsets[k], offsets[k+1]). faces[i] is the simplex of the segment that
/// starts at point i; the last point of a path carries the simplex the path ends in (the
/// `face` column of the CSV output).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/memory.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sw {

/// Many paths of R^N, one after another, in flat arrays (the layout the file comment gives).
struct PathArrays {
  /// Points and faces grow without a pass of zeros: they are written right after.
  template <class T>
  using Array = std::vector<T, UninitAllocator<T>>;

  int dimension = 0;                     ///< N
  Array<double> points;                  ///< N per point, point after point
  std::vector<std::int64_t> offsets{0};  ///< first point of each path, then the total
  Array<Index> faces;                    ///< one per point

  /// \return the number of paths
  size_t num_paths() const { return offsets.size() - 1; }
  /// \return the number of points of all paths together
  size_t num_points() const { return faces.size(); }
  /// Points of path k. \pre k < num_paths()
  /// \param k  the path
  /// \return the number of points of path k
  size_t path_size(size_t k) const { return size_t(offsets[k + 1] - offsets[k]); }
  /// The coordinates of path k: path_size(k) points of `dimension` coordinates each.
  /// \pre k < num_paths()
  /// \param k  the path
  /// \return its first point's first coordinate, in `points`
  const double* path_points(size_t k) const {
    return points.data() + size_t(offsets[k]) * size_t(dimension);
  }
  /// The faces of path k's points, path_size(k) of them.
  /// \pre k < num_paths()
  /// \param k  the path
  /// \return its first point's face, in `faces`
  const Index* path_faces(size_t k) const { return faces.data() + offsets[k]; }
  /// Append one path of `count` points (`dimension` coordinates each, dimension set) whose
  /// segments lie in simplices[0..num_simplices) and which ends in simplex `end` (the faces
  /// of its points past the simplices).
  /// \param pts            count × dimension coordinates, point after point
  /// \param count          the number of points of the path
  /// \param simplices      the simplices of the path's segments, in order
  /// \param num_simplices  how many of them there are (at most count)
  /// \param end            the simplex the path ends in
  void append(const double* pts, size_t count, const Index* simplices, size_t num_simplices,
              Index end) {
    points.insert(points.end(), pts, pts + count * size_t(dimension));
    for (size_t i = 0; i < count; ++i) faces.push_back(i < num_simplices ? simplices[i] : end);
    offsets.push_back(std::int64_t(faces.size()));
  }
  /// No paths; the storage is kept for the next use.
  void clear() {
    points.clear();
    offsets.assign(1, 0);
    faces.clear();
  }
};

}  // namespace sw
