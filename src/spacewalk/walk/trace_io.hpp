#pragma once
/// \file trace_io.hpp
/// Serialisation of surface traces (the `spacewalk trace` / `family` outputs, documented in
/// docs/walk.md): JSON (stable keys), CSV (one row per path point), OBJ (polylines) and
/// Geomview VECT / 4VECT.
#include <spacewalk/walk/trace.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sw::walk {

/// The JSON object of one trace: dimension, start/end {face, barycentric, point, direction},
/// length, requested_length, crossings, vertex_hits, reflections, non_manifold_crossings,
/// stopped, path, path_faces, holonomy_angle (null unless the walk ends in its start face),
/// frame (N rows; null without a frame) and, when recorded, frames (one N×N per crossing).
nlohmann::json trace_to_json(const TraceResult& r);

/// The JSON object of a family (`spacewalk family --format json`): {"paths": [trace_to_json of
/// each member], "stats": {"crossings", "seconds", "threads", "worker_cpu_seconds"}}.
nlohmann::json family_to_json(const FamilyResult& fr);

/// JSON array of a vector's coordinates; of a matrix's rows.
nlohmann::json vec_json(const Eigen::Ref<const Vec>& v);
nlohmann::json mat_json(const Mat& m);

/// One path of any walker (surface, curve, 3-manifold) for the text formats: its points, the
/// simplex of the segment starting at each point, and the simplex it ends in.
struct PathView {
  int dimension = 3;
  const PointArray* path = nullptr;
  const std::vector<Index>* faces = nullptr;
  Index end_face = -1;
};

/// Where text output goes, a piece at a time (write_paths, write_output).
using TextPut = std::function<void(std::string_view)>;

/// Write the paths as `format`, handing the text to `put` in pieces of about 1 MiB: the whole
/// text is never held at once. The formats:
/// - csv: header `path,index,face,x1,...,xN`, one row per path point (face = the face of the
///   segment that starts there; the last point repeats the end face);
/// - obj: Wavefront `v` lines (x y z — zeros added below N = 3 — or x y z w for N = 4) and one
///   `l` polyline per path (N ≤ 4);
/// - vect: Geomview VECT (N = 3) / 4VECT (N = 4), one polyline per path.
/// \throw ArgumentError for another format, or a dimension the format cannot hold (before
///        any text is put)
void write_paths(const std::string& format, const std::vector<PathView>& paths, const TextPut& put);

/// The csv of write_paths(), one path at a time (a family written as it is traced, never
/// held whole): the header, then add() for paths 0, 1, …; the same bytes as write_paths("csv")
/// of all of them.
class CsvPathStream {
 public:
  /// Puts the header (`dimension` coordinates per point).
  CsvPathStream(int dimension, TextPut put);
  ~CsvPathStream();
  /// The rows of the next path (numbered from 0 in the order added).
  void add(const PathView& path);
  /// Put what is left; call once, after the last add().
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// write_paths() into one string.
/// \throw ArgumentError as write_paths()
std::string paths_to_text(const std::string& format, const std::vector<PathView>& paths);

/// The path views of surface traces.
std::vector<PathView> trace_views(const std::vector<const TraceResult*>& rs);

/// The keys every trace's JSON ends with: path, path_faces, frame (null without one) and,
/// when recorded, frames.
void put_path_and_frames(nlohmann::json& j, const PointArray& path, const std::vector<Index>& faces,
                         const Mat* frame, const std::vector<Mat>& frames);

/// Write what `produce` puts to `path` ("" or "-" = stdout) through sw::write_file_atomic:
/// refuses to overwrite an existing file unless `force`; if `produce` or a write throws, the
/// temporary file is removed and `path` is left as it was.
/// \throw FileExistsError when the file exists (without force); IoError when writing fails;
///        whatever `produce` throws
void write_output(const std::string& path, bool force,
                  const std::function<void(const TextPut&)>& produce);

/// write_output() of `j` as `j.dump(2)` and a newline, serialised in pieces (not first
/// into one string: a family's JSON can be 150 MB).
void write_json_output(const std::string& path, const nlohmann::json& j, bool force);

/// write_output() of write_paths() (the CLI's csv / obj / vect outputs).
void write_paths_output(const std::string& path, const std::string& format,
                        const std::vector<PathView>& paths, bool force);

}  // namespace sw::walk
