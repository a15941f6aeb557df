#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace_io.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace sw::walk {

nlohmann::json vec_json(const Eigen::Ref<const Vec>& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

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

std::string num(double x) { return fmt::format("{}", x); }  // shortest round-trip text

}  // namespace

void put_path_and_frames(nlohmann::json& j, const PointArray& path,
                         const std::vector<Index>& faces, const Mat* frame,
                         const std::vector<Mat>& frames) {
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
  j["holonomy_angle"] = r.holonomy_angle ? nlohmann::json(*r.holonomy_angle) : nlohmann::json(nullptr);
  put_path_and_frames(j, r.path, r.path_faces, r.has_frame ? &r.frame.rotation : nullptr, r.frames);
  return j;
}

namespace {

std::string csv_text(const std::vector<PathView>& rs) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  std::string out = "path,index,face";
  for (int k = 1; k <= n; ++k) out += fmt::format(",x{}", k);
  out += '\n';
  for (size_t p = 0; p < rs.size(); ++p) {
    const PointArray& path = *rs[p].path;
    const std::vector<Index>& faces = *rs[p].faces;
    for (size_t i = 0; i < path.size(); ++i) {
      const Index face = i < faces.size() ? faces[i] : rs[p].end_face;
      out += fmt::format("{},{},{}", p, i, face);
      for (int k = 0; k < path[i].size(); ++k) out += "," + num(path[i](k));
      out += '\n';
    }
  }
  return out;
}

std::string obj_text(const std::vector<PathView>& rs) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  if (n > 4) throw ArgumentError("obj output holds at most 4 coordinates; this mesh lives in R^" + std::to_string(n));
  std::string out = "# spacewalk geodesic paths\n";
  for (const PathView& r : rs)
    for (const auto& p : *r.path) {
      out += "v";
      for (int k = 0; k < std::max(n, 3); ++k) out += " " + (k < n ? num(p(k)) : std::string("0"));
      out += '\n';
    }
  long long base = 1;
  for (const PathView& r : rs) {
    if (r.path->size() >= 2) {
      out += "l";
      for (size_t i = 0; i < r.path->size(); ++i) out += fmt::format(" {}", base + (long long)i);
      out += '\n';
    }
    base += (long long)r.path->size();
  }
  return out;
}

std::string vect_text(const std::vector<PathView>& rs) {
  const int n = rs.empty() ? 3 : rs.front().dimension;
  if (n != 3 && n != 4) throw ArgumentError("vect output needs R^3 (VECT) or R^4 (4VECT); this mesh lives in R^" + std::to_string(n));
  size_t total = 0;
  for (const PathView& r : rs) total += r.path->size();
  std::string out = n == 4 ? "4VECT\n" : "VECT\n";
  out += fmt::format("{} {} {}\n", rs.size(), total, rs.size());
  for (const PathView& r : rs) out += fmt::format("{} ", r.path->size());
  out += "\n";
  for (size_t i = 0; i < rs.size(); ++i) out += "1 ";
  out += "\n";
  for (const PathView& r : rs)
    for (const auto& p : *r.path) {
      for (int k = 0; k < n; ++k) out += (k ? " " : "") + num(p(k));
      out += '\n';
    }
  for (size_t i = 0; i < rs.size(); ++i) out += "1 0.8 0.2 1\n";
  return out;
}

std::vector<PathView> views(const std::vector<const TraceResult*>& rs) {
  std::vector<PathView> v;
  for (const TraceResult* r : rs) v.push_back({r->dimension, &r->path, &r->path_faces, r->end.face});
  return v;
}

}  // namespace

std::string paths_to_text(const std::string& format, const std::vector<PathView>& paths) {
  if (format == "csv") return csv_text(paths);
  if (format == "obj") return obj_text(paths);
  if (format == "vect") return vect_text(paths);
  throw ArgumentError("unknown --format " + format + " (json, csv, obj, vect)");
}

std::string traces_to_csv(const std::vector<const TraceResult*>& rs) { return csv_text(views(rs)); }
std::string traces_to_obj(const std::vector<const TraceResult*>& rs) { return obj_text(views(rs)); }
std::string traces_to_vect(const std::vector<const TraceResult*>& rs) { return vect_text(views(rs)); }

void write_text_output(const std::string& path, const std::string& text, bool force) {
  if (path.empty() || path == "-") {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw IoError("writing to standard output failed");
    return;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec) && !force) throw IoError(path + ": file exists (use --force to overwrite)");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw IoError(tmp + ": cannot open for writing");
    f.write(text.data(), std::streamsize(text.size()));
    f.flush();
    if (!f) {
      f.close();
      fs::remove(tmp, ec);
      throw IoError(tmp + ": write failed");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(path + ": cannot rename temporary file into place");
  }
}

}  // namespace sw::walk
