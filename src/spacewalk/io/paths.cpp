#include <spacewalk/core/error.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/io/detail/npz_writer.hpp>
#include <spacewalk/io/npz.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/io/vtk.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sw::io {

namespace {

/// Output is handed on in pieces of this size (a large text is never held whole).
constexpr size_t kPiece = size_t(1) << 20;

/// The text formats are written through a sink: numbers are formatted straight into a
/// buffer ("{}": shortest round-trip text) that is handed on whenever it holds kPiece, so a
/// large output (a 2560-geodesic family on the 1M torus: 85 MB of CSV, 3.4 M numbers) never
/// exists as one string and no string is made per number.
class Sink {
 public:
  explicit Sink(const TextPut& put) : put_(put) {}
  template <class... A>
  void format(fmt::format_string<A...> f, A&&... a) {
    fmt::format_to(fmt::appender(buf_), f, std::forward<A>(a)...);
  }
  void text(std::string_view t) { buf_.append(t.data(), t.data() + t.size()); }
  void number(double x) { fmt::format_to(fmt::appender(buf_), "{}", x); }
  /// End of a row: pass the buffer on once it is full.
  void row() {
    buf_.push_back('\n');
    if (buf_.size() >= kPiece) flush();
  }
  void flush() {
    if (buf_.size()) put_(std::string_view(buf_.data(), buf_.size()));
    buf_.clear();
  }

 private:
  const TextPut& put_;
  fmt::memory_buffer buf_;
};

size_t total_points(const std::vector<PathView>& rs) {
  size_t total = 0;
  for (const PathView& r : rs) total += r.points->size();
  return total;
}

void csv_header(int n, Sink& out) {
  out.text("path,index,face");
  for (int k = 1; k <= n; ++k) out.format(",x{}", k);
  out.row();
}

/// The rows of path number p: `count` points of R^n at x, faces[i] for i < nfaces, then
/// end_simplex.
void csv_rows(size_t p, int n, const double* x, size_t count, const Index* faces, size_t nfaces,
              Index end_simplex, Sink& out) {
  for (size_t i = 0; i < count; ++i, x += n) {
    const Index face = i < nfaces ? faces[i] : end_simplex;
    out.format("{},{},{}", p, i, face);
    for (int k = 0; k < n; ++k) {
      out.text(",");
      out.number(x[k]);
    }
    out.row();
  }
}

void csv_rows(size_t p, const PathView& r, Sink& out) {
  csv_rows(p, r.points->dimension(), r.points->data(), r.points->size(), r.simplices->data(),
           r.simplices->size(), r.end_simplex, out);
}

void csv_text(const std::vector<PathView>& rs, Sink& out) {
  csv_header(rs.empty() ? 3 : rs.front().dimension, out);
  for (size_t p = 0; p < rs.size(); ++p) csv_rows(p, rs[p], out);
}

/// Every point of the paths as one row of `width` coordinates (zeros past the dimension),
/// after `prefix` ("v" for OBJ).
void point_rows(const std::vector<PathView>& rs, int width, std::string_view prefix, Sink& out) {
  for (const PathView& r : rs)
    for (size_t i = 0; i < r.points->size(); ++i) {
      const double* x = r.points->data() + i * size_t(r.dimension);
      out.text(prefix);
      for (int k = 0; k < width; ++k) {
        if (k || !prefix.empty()) out.text(" ");
        if (k < r.dimension)
          out.number(x[k]);
        else
          out.text("0");
      }
      out.row();
    }
}

void obj_text(const std::vector<PathView>& rs, Sink& out) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  if (n > 4)
    throw ArgumentError("obj output holds at most 4 coordinates; this mesh lives in R^" +
                        std::to_string(n));
  out.text("# spacewalk geodesic paths");
  out.row();
  point_rows(rs, std::max(n, 3), "v", out);
  long long base = 1;
  for (const PathView& r : rs) {
    if (r.points->size() >= 2) {
      out.text("l");
      for (size_t i = 0; i < r.points->size(); ++i) out.format(" {}", base + (long long)i);
      out.row();
    }
    base += (long long)r.points->size();
  }
}

void vect_text(const std::vector<PathView>& rs, Sink& out) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  if (n != 3 && n != 4)
    throw ArgumentError("vect output needs R^3 (VECT) or R^4 (4VECT); this mesh lives in R^" +
                        std::to_string(n));
  out.text(n == 4 ? "4VECT" : "VECT");
  out.row();
  out.format("{} {} {}", rs.size(), total_points(rs), rs.size());
  out.row();
  for (const PathView& r : rs) out.format("{} ", r.points->size());
  out.row();
  for (size_t i = 0; i < rs.size(); ++i) out.text("1 ");
  out.row();
  point_rows(rs, n, "", out);
  for (size_t i = 0; i < rs.size(); ++i) {
    out.text("1 0.8 0.2 1");
    out.row();
  }
}

/// VTK legacy POLYDATA: one LINES cell per segment (the part of a path inside one simplex),
/// consecutive segments sharing their point, so each path draws as one polyline in ParaView.
void vtk_text(const std::vector<PathView>& rs, Sink& out) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  const size_t points = total_points(rs);
  size_t segments = 0;
  for (const PathView& r : rs) segments += r.points->size() > 1 ? r.points->size() - 1 : 0;
  out.text("# vtk DataFile Version 4.2");
  out.row();
  out.format("spacewalk geodesic paths: {} in R^{}", rs.size(), n);
  out.row();
  out.text("ASCII");
  out.row();
  out.text("DATASET POLYDATA");
  out.row();
  out.format("POINTS {} double", points);
  out.row();
  point_rows(rs, 3, "", out);
  out.format("LINES {} {}", segments, 3 * segments);
  out.row();
  size_t base = 0;
  for (const PathView& r : rs) {
    for (size_t i = 0; i + 1 < r.points->size(); ++i) {
      out.format("2 {} {}", base + i, base + i + 1);
      out.row();
    }
    base += r.points->size();
  }
  if (segments) {
    out.format("CELL_DATA {}", segments);
    out.row();
    out.text("FIELD FieldData 3");
    out.row();
    // path: number of the path; crossing: segments before this one on its path (the facets
    // crossed so far); face: the simplex the segment lies in.
    for (int column = 0; column < 3; ++column) {
      static const char* kNames[] = {"path", "crossing", "face"};
      out.format("{} 1 {} int", kNames[column], segments);
      out.row();
      for (size_t p = 0; p < rs.size(); ++p)
        for (size_t i = 0; i + 1 < rs[p].points->size(); ++i) {
          const Index face =
              i < rs[p].simplices->size() ? (*rs[p].simplices)[i] : rs[p].end_simplex;
          out.format("{}", column == 0   ? (long long)p
                           : column == 1 ? (long long)i
                                         : (long long)face);
          out.row();
        }
    }
  }
  if (n != 3 && points) {
    out.format("POINT_DATA {}", points);
    out.row();
    out.text("FIELD FieldData 1");
    out.row();
    out.format("{} {} {} double", kVtkCoordinatesArray, n, points);
    out.row();
    point_rows(rs, n, "", out);
  }
}

}  // namespace

struct CsvPathStream::Impl {
  explicit Impl(TextPut p) : put(std::move(p)), sink(put) {}
  TextPut put;
  Sink sink;
  size_t next = 0;
};

CsvPathStream::CsvPathStream(int dimension, TextPut put)
    : impl_(std::make_unique<Impl>(std::move(put))) {
  csv_header(dimension, impl_->sink);
}

CsvPathStream::~CsvPathStream() = default;

void CsvPathStream::add(const PathView& path) {
  csv_rows(impl_->next++, path, impl_->sink);
}

void CsvPathStream::add(const PathArrays& paths, size_t k) {
  const size_t count = paths.path_size(k);
  csv_rows(impl_->next++, paths.dimension, paths.path_points(k), count, paths.path_faces(k), count,
           -1, impl_->sink);
}

void CsvPathStream::finish() {
  impl_->sink.flush();
}

namespace {

std::string_view bytes_of(const void* p, size_t n) {
  return {static_cast<const char*>(p), n};
}

/// The paths as PathArrays (copied: one trace, or a family kept whole).
PathArrays to_arrays(const std::vector<PathView>& rs) {
  PathArrays a;
  a.dimension = rs.empty() ? 3 : rs.front().dimension;
  for (const PathView& r : rs)
    a.append(r.points->data(), r.points->size(), r.simplices->data(), r.simplices->size(),
             r.end_simplex);
  return a;
}

/// \throw ArgumentError unless the arrays fit together (path_arrays.hpp)
void check_arrays(const PathArrays& paths) {
  const std::int64_t points = std::int64_t(paths.num_points());
  if (paths.points.size() != size_t(points) * size_t(paths.dimension) || paths.offsets.empty() ||
      paths.offsets.front() != 0 || paths.offsets.back() != points)
    throw ArgumentError("npz: the path arrays are inconsistent");
}

NpyArray index_array(const std::vector<std::int64_t>& offsets) {
  return {"index",
          NpyArray::Type::kInt64,
          {std::int64_t(offsets.size())},
          {bytes_of(offsets.data(), offsets.size() * sizeof(std::int64_t))}};
}

NpyArray faces_array(const Index* faces, size_t count) {
  return {"faces",
          sizeof(Index) == 4 ? NpyArray::Type::kInt32 : NpyArray::Type::kInt64,
          {std::int64_t(count)},
          {bytes_of(faces, count * sizeof(Index))}};
}

}  // namespace

void write_paths_npz(const PathArrays& paths, const TextPut& put, bool zip64) {
  check_arrays(paths);
  write_npz({{"points",
              NpyArray::Type::kFloat64,
              {std::int64_t(paths.num_points()), paths.dimension},
              {bytes_of(paths.points.data(), paths.points.size() * sizeof(double))}},
             index_array(paths.offsets),
             faces_array(paths.faces.data(), paths.faces.size())},
            put, zip64);
}

struct NpzPathStream::Impl {
  Impl(int n, TextPut put, ByteRewrite r, bool zip64)
      : dimension(n), writer(std::move(put), zip64), rewrite(std::move(r)) {}
  int dimension;
  detail::NpzWriter writer;
  ByteRewrite rewrite;
  std::int64_t points = 0;
  std::vector<std::int64_t> offsets{0};
  PathArrays::Array<Index> faces;
  bool finished = false;
};

NpzPathStream::NpzPathStream(int dimension, TextPut put, ByteRewrite rewrite, bool zip64)
    : impl_(std::make_unique<Impl>(dimension, std::move(put), std::move(rewrite), zip64)) {
  impl_->writer.begin_streamed("points", NpyArray::Type::kFloat64, {0, dimension});
}

NpzPathStream::~NpzPathStream() = default;

void NpzPathStream::add(const PathArrays& paths) {
  Impl& s = *impl_;
  check_arrays(paths);
  if (paths.num_paths() > 0 && paths.dimension != s.dimension)
    throw ArgumentError("npz: paths of dimension " + std::to_string(paths.dimension) +
                        " added to a stream of dimension " + std::to_string(s.dimension));
  s.writer.stream(bytes_of(paths.points.data(), paths.points.size() * sizeof(double)));
  for (size_t k = 1; k < paths.offsets.size(); ++k)
    s.offsets.push_back(s.points + paths.offsets[k]);
  s.points += std::int64_t(paths.num_points());
  grow_huge(s.faces, s.faces.size() + paths.faces.size());
  s.faces.insert(s.faces.end(), paths.faces.begin(), paths.faces.end());
}

void NpzPathStream::finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  s.finished = true;
  s.writer.end_streamed(s.points, s.rewrite);
  s.writer.add(index_array(s.offsets));
  s.writer.add(faces_array(s.faces.data(), s.faces.size()));
  s.writer.finish();
}

void write_paths(const std::string& format, const std::vector<PathView>& paths,
                 const TextPut& put) {
  if (format == "npz") {
    write_paths_npz(to_arrays(paths), put);
    return;
  }
  Sink sink(put);
  if (format == "csv")
    csv_text(paths, sink);
  else if (format == "obj")
    obj_text(paths, sink);
  else if (format == "vect")
    vect_text(paths, sink);
  else if (format == "vtk")
    vtk_text(paths, sink);
  else
    throw ArgumentError("unknown path format '" + format + "' (json, csv, obj, vect, vtk, npz)");
  sink.flush();
}

std::string paths_to_text(const std::string& format, const std::vector<PathView>& paths) {
  std::string out;
  write_paths(format, paths, [&](std::string_view t) { out.append(t); });
  return out;
}

void write_paths_output(const std::string& path, const std::string& format,
                        const std::vector<PathView>& paths, bool force) {
  write_output(path, force, [&](const TextPut& put) { write_paths(format, paths, put); });
}

}  // namespace sw::io
