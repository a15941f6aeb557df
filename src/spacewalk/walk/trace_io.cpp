#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace_io.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <unistd.h>
#include <utility>
#include <vector>

namespace sw::walk {

nlohmann::json vec_json(const Eigen::Ref<const Vec>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json mat_json(const Mat& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) rows.push_back(vec_json(m.row(i).transpose()));
  return rows;
}

namespace {

nlohmann::json where_json(const SurfacePoint& p, const Vec& point, const Vec& dir) {
  return {{"face", p.face},
          {"barycentric", {p.bary[0], p.bary[1], p.bary[2]}},
          {"point", vec_json(point)},
          {"direction", vec_json(dir)}};
}

}  // namespace

void put_path_and_frames(nlohmann::json& j, const PointArray& path, const std::vector<Index>& faces,
                         const Mat* frame, const std::vector<Mat>& frames) {
  nlohmann::json p = nlohmann::json::array();
  for (const auto& x : path) p.push_back(vec_json(x));
  j["path"] = std::move(p);
  j["path_faces"] = faces;
  j["frame"] = frame ? mat_json(*frame) : nlohmann::json(nullptr);
  if (!frames.empty()) {
    nlohmann::json fs = nlohmann::json::array();
    for (const Mat& f : frames) fs.push_back(mat_json(f));
    j["frames"] = std::move(fs);
  }
}

nlohmann::json family_to_json(const FamilyResult& fr) {
  nlohmann::json j;
  j["paths"] = nlohmann::json::array();
  for (const auto& p : fr.paths) j["paths"].push_back(trace_to_json(p));
  j["stats"] = {{"crossings", fr.crossings},
                {"seconds", fr.seconds},
                {"threads", fr.threads},
                {"worker_cpu_seconds", fr.cpu_seconds}};
  return j;
}

nlohmann::json trace_to_json(const TraceResult& r) {
  nlohmann::json j;
  j["dimension"] = r.dimension;
  j["start"] = where_json(r.start, r.start_point, r.start_direction);
  j["end"] = where_json(r.end, r.end_point, r.end_direction);
  j["length"] = r.length;
  j["requested_length"] = r.requested_length;
  j["crossings"] = r.crossings;
  j["vertex_hits"] = r.vertex_hits;
  j["reflections"] = r.reflections;
  j["non_manifold_crossings"] = r.non_manifold_crossings;
  j["stopped"] = to_string(r.stopped);
  j["holonomy_angle"] =
      r.holonomy_angle ? nlohmann::json(*r.holonomy_angle) : nlohmann::json(nullptr);
  put_path_and_frames(j, r.path, r.path_faces, r.has_frame ? &r.frame.rotation : nullptr, r.frames);
  return j;
}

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

/// A stream buffer that hands its text on in pieces of kPiece (nlohmann's operator<<
/// serialises into an std::ostream, so a large document is never one string).
class PutBuf : public std::streambuf {
 public:
  explicit PutBuf(const TextPut& put) : put_(put), buf_(kPiece) {
    setp(buf_.data(), buf_.data() + buf_.size());
  }
  void drain() {
    if (pptr() > pbase()) put_(std::string_view(pbase(), size_t(pptr() - pbase())));
    setp(buf_.data(), buf_.data() + buf_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override {
    drain();
    return 0;
  }

 private:
  const TextPut& put_;
  std::vector<char> buf_;
};

size_t total_points(const std::vector<PathView>& rs) {
  size_t total = 0;
  for (const PathView& r : rs) total += r.path->size();
  return total;
}

void csv_header(int n, Sink& out) {
  out.text("path,index,face");
  for (int k = 1; k <= n; ++k) out.format(",x{}", k);
  out.row();
}

/// The rows of path number p.
void csv_rows(size_t p, const PathView& r, Sink& out) {
  const PointArray& path = *r.path;
  const std::vector<Index>& faces = *r.faces;
  for (size_t i = 0; i < path.size(); ++i) {
    const Index face = i < faces.size() ? faces[i] : r.end_face;
    out.format("{},{},{}", p, i, face);
    const double* x = path.data() + i * size_t(path.dimension());
    for (int k = 0; k < path.dimension(); ++k) {
      out.text(",");
      out.number(x[k]);
    }
    out.row();
  }
}

void csv_text(const std::vector<PathView>& rs, Sink& out) {
  csv_header(rs.empty() ? 3 : rs.front().dimension, out);
  for (size_t p = 0; p < rs.size(); ++p) csv_rows(p, rs[p], out);
}

void obj_text(const std::vector<PathView>& rs, Sink& out) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  if (n > 4)
    throw ArgumentError("obj output holds at most 4 coordinates; this mesh lives in R^" +
                        std::to_string(n));
  out.text("# spacewalk geodesic paths");
  out.row();
  for (const PathView& r : rs)
    for (size_t i = 0; i < r.path->size(); ++i) {
      const double* x = r.path->data() + i * size_t(n);
      out.text("v");
      for (int k = 0; k < std::max(n, 3); ++k) {
        out.text(" ");
        if (k < n)
          out.number(x[k]);
        else
          out.text("0");
      }
      out.row();
    }
  long long base = 1;
  for (const PathView& r : rs) {
    if (r.path->size() >= 2) {
      out.text("l");
      for (size_t i = 0; i < r.path->size(); ++i) out.format(" {}", base + (long long)i);
      out.row();
    }
    base += (long long)r.path->size();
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
  for (const PathView& r : rs) out.format("{} ", r.path->size());
  out.row();
  for (size_t i = 0; i < rs.size(); ++i) out.text("1 ");
  out.row();
  for (const PathView& r : rs)
    for (size_t i = 0; i < r.path->size(); ++i) {
      const double* x = r.path->data() + i * size_t(n);
      for (int k = 0; k < n; ++k) {
        if (k) out.text(" ");
        out.number(x[k]);
      }
      out.row();
    }
  for (size_t i = 0; i < rs.size(); ++i) {
    out.text("1 0.8 0.2 1");
    out.row();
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

void CsvPathStream::finish() {
  impl_->sink.flush();
}

void write_paths(const std::string& format, const std::vector<PathView>& paths,
                 const TextPut& put) {
  Sink sink(put);
  if (format == "csv")
    csv_text(paths, sink);
  else if (format == "obj")
    obj_text(paths, sink);
  else if (format == "vect")
    vect_text(paths, sink);
  else
    throw ArgumentError("unknown path format '" + format + "' (json, csv, obj, vect)");
  sink.flush();
}

std::string paths_to_text(const std::string& format, const std::vector<PathView>& paths) {
  std::string out;
  write_paths(format, paths, [&](std::string_view t) { out.append(t); });
  return out;
}

std::vector<PathView> trace_views(const std::vector<const TraceResult*>& rs) {
  std::vector<PathView> v;
  v.reserve(rs.size());
  for (const TraceResult* r : rs)
    v.push_back({r->dimension, &r->path, &r->path_faces, r->end.face});
  return v;
}

void write_output(const std::string& path, bool force,
                  const std::function<void(const TextPut&)>& produce) {
  if (path.empty() || path == "-") {
    produce([](std::string_view t) { std::cout.write(t.data(), std::streamsize(t.size())); });
    std::cout.flush();
    if (!std::cout) throw IoError("writing to standard output failed");
    return;
  }
  write_file_atomic(path, force, produce);
}

void write_json_output(const std::string& path, const nlohmann::json& j, bool force) {
  write_output(path, force, [&](const TextPut& put) {
    PutBuf buf(put);
    std::ostream os(&buf);
    os.exceptions(std::ios::badbit);  // a failed put (IoError) reaches write_output
    os << std::setw(2) << j << '\n';  // the bytes of j.dump(2) + "\n"
    buf.drain();
  });
}

void write_paths_output(const std::string& path, const std::string& format,
                        const std::vector<PathView>& paths, bool force) {
  write_output(path, force, [&](const TextPut& put) { write_paths(format, paths, put); });
}

}  // namespace sw::walk
