#pragma once
/// \file paths.hpp
/// Paths on a simplicial complex as files (the `spacewalk trace` / `family` outputs other than
/// JSON, docs/walk.md): CSV (one row per path point), Wavefront OBJ (polylines), Geomview
/// VECT / 4VECT, VTK legacy polylines (for ParaView) and NumPy arrays (`.npz`). A path here
/// is points and simplices, whatever walked it.
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/path_arrays.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/io/output.hpp>

#include <memory>
#include <string>
#include <vector>

namespace sw::io {

/// One path for the text formats: its points in R^N, the simplex of the segment starting at
/// each point (one fewer than the points), and the simplex it ends in. Borrows its arrays.
struct PathView {
  int dimension = 3;                              ///< N of the points
  const PointArray* points = nullptr;             ///< the path's points, in walking order
  const std::vector<Index>* simplices = nullptr;  ///< simplex of the segment from point i to i+1
  Index end_simplex = -1;                         ///< the simplex holding the last point
};

/// Write the paths as `format`, handing the text to `put` in pieces of about 1 MiB: the whole
/// text is never held at once. The formats:
/// - csv: header `path,index,face,x1,...,xN`, one row per path point (face = the simplex of
///   the segment that starts there; the last point repeats the end simplex);
/// - obj: Wavefront `v` lines (x y z — zeros added below N = 3 — or x y z w for N = 4) and one
///   `l` polyline per path (N ≤ 4);
/// - vect: Geomview VECT (N = 3) / 4VECT (N = 4), one polyline per path;
/// - vtk: VTK legacy ASCII POLYDATA, one LINES cell per segment (consecutive segments share
///   their point), cell data `path`, `crossing` (the segment's number along its path: facets
///   crossed before it) and `face` (its simplex); POINTS hold the first 3 coordinates, and for
///   N != 3 the point data array kVtkCoordinatesArray all N (vtk.hpp).
/// - npz: write_paths_npz() of the paths (binary).
/// \param format  "csv", "obj", "vect", "vtk" or "npz"
/// \param paths   the paths, all of the same dimension
/// \param put     receives the text
/// \throw ArgumentError for another format, or a dimension the format cannot hold (before
///        any text is put)
void write_paths(const std::string& format, const std::vector<PathView>& paths, const TextPut& put);

/// The paths as a NumPy archive (io/npz.hpp) of three arrays, the layout of PathArrays:
/// `points` float64 (M, N), all paths' points one after another; `index` int64 (P + 1,), path
/// k is points[index[k]:index[k+1]]; `faces` int32 (M,), the simplex of the segment that
/// starts at each point (the last point of a path: the simplex it ends in; the CSV `face`
/// column). Written straight from the arrays, without a copy.
/// \param paths  the paths to write
/// \param put    receives the archive's bytes, in order
/// \param zip64  ZIP64 records for every member (write_npz)
/// \throw ArgumentError when the arrays do not fit together; whatever `put` throws
void write_paths_npz(const PathArrays& paths, const TextPut& put, bool zip64 = false);

/// The csv of write_paths(), one path at a time (a family written as it is traced, never
/// held whole): the header, then add() for paths 0, 1, …; the same bytes as write_paths("csv")
/// of all of them.
class CsvPathStream {
 public:
  /// Puts the header (`dimension` coordinates per point).
  /// \param dimension  N of every path's points
  /// \param put        receives the text
  CsvPathStream(int dimension, TextPut put);
  /// Puts nothing: finish() puts the rest.
  ~CsvPathStream();
  /// The rows of the next path (numbered from 0 in the order added).
  /// \param path  the path, of the stream's dimension
  void add(const PathView& path);
  /// The rows of path k of `paths` as the next path (its faces as path_arrays.hpp describes:
  /// the same rows as a PathView of the same points, segment faces and end simplex).
  /// \pre k < paths.num_paths(), paths.dimension is the stream's
  /// \param paths  the arrays that hold the path
  /// \param k      which of their paths
  void add(const PathArrays& paths, size_t k);
  /// Put what is left; call once, after the last add().
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// write_paths_npz() of paths that come a batch at a time (a family written as it is traced):
/// the points are put as they come, never held whole; the index and the faces (8 bytes a
/// path and 4 a point, against 8N a point) are kept and put after them, and the headers
/// whose shape, sizes and CRC-32 are known only at the end are completed through `rewrite`
/// (so the archive goes to a file, not a pipe). The same bytes as write_paths_npz() of all
/// the paths with the same `zip64`.
class NpzPathStream {
 public:
  /// Puts the points' headers (completed by finish()).
  /// \param dimension  N of every path's points
  /// \param put        receives the archive's bytes, in order
  /// \param rewrite    writes bytes again at an offset of what `put` has received
  /// \param zip64      ZIP64 records for every member (write_npz); without them the points
  ///                   must stay below 4 GiB
  NpzPathStream(int dimension, TextPut put, ByteRewrite rewrite, bool zip64 = false);
  /// Puts nothing: finish() puts the rest.
  ~NpzPathStream();
  /// Every path of `paths`, after those added before.
  /// \param paths  the paths, of the stream's dimension
  /// \throw ArgumentError when the arrays do not fit together or hold another dimension, or
  ///        the points reach 4 GiB without zip64 (nothing of them put); whatever `put` throws
  void add(const PathArrays& paths);
  /// Put the index, the faces and the central directory and complete the points' headers;
  /// call once, after the last add().
  /// \throw whatever `put` or `rewrite` throws
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// write_paths() into one string.
/// \throw ArgumentError as write_paths()
/// \param format  "csv", "obj", "vect" or "vtk"
/// \param paths   the paths, all of the same dimension
/// \return the whole text
std::string paths_to_text(const std::string& format, const std::vector<PathView>& paths);

/// write_output() of write_paths(): the file (or standard output) is written only when the
/// format can hold the paths.
/// \throw as write_paths() and write_output()
/// \param path    destination file, or "" / "-" for standard output
/// \param format  "csv", "obj", "vect" or "vtk"
/// \param paths   the paths, all of the same dimension
/// \param force   replace an existing file
void write_paths_output(const std::string& path, const std::string& format,
                        const std::vector<PathView>& paths, bool force);

}  // namespace sw::io
