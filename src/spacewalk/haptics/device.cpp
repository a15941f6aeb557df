#include <spacewalk/haptics/device.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/read_file.hpp>
#include <spacewalk/haptics/force.hpp>

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>

namespace sw::haptics {

Vec3 ProbeScript::at(double t) const {
  if (points.empty()) return Vec3::Zero();
  if (t <= points.front().t) return points.front().x;
  if (t >= points.back().t) return points.back().x;
  size_t lo = 0, hi = points.size() - 1;  // binary search: scripts may be long
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (points[mid].t <= t ? lo : hi) = mid;
  }
  const Waypoint &a = points[lo], &b = points[hi];
  const double s = (t - a.t) / (b.t - a.t);
  return a.x + s * (b.x - a.x);
}

namespace {

bool parse_number(std::string_view tok, double& out) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  const char* end = tok.data() + tok.size();
  auto r = std::from_chars(tok.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

ProbeScript parse_probe_script(const std::string& text, const std::string& name) {
  ProbeScript s;
  long line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::string_view tok[5];
    int n = 0;
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const size_t b = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > b) {
        if (n == 5) break;
        tok[n++] = line.substr(b, i - b);
      }
    }
    if (n == 0) continue;
    if (n != 4)
      throw ParseError(name, line_no,
                       fmt::format("expected 4 numbers 't x y z', got {}",
                                   n > 4 ? std::string("more") : std::to_string(n)));
    double v[4];
    for (int k = 0; k < 4; ++k) {
      if (!parse_number(tok[k], v[k]))
        throw ParseError(name, line_no, fmt::format("'{}' is not a number", tok[k]));
      if (!std::isfinite(v[k]))
        throw ParseError(name, line_no, fmt::format("'{}' is not finite", tok[k]));
    }
    if (v[0] < 0) throw ParseError(name, line_no, "time must be >= 0");
    if (!s.points.empty() && v[0] <= s.points.back().t)
      throw ParseError(name, line_no,
                       fmt::format("time {:g} is not after the previous waypoint's {:g}", v[0],
                                   s.points.back().t));
    for (int k = 1; k < 4; ++k)
      if (std::abs(v[k]) > kMaxProbeCoordinate)
        throw ParseError(
            name, line_no,
            fmt::format("coordinate {:g} is beyond {:g} view units", v[k], kMaxProbeCoordinate));
    s.points.push_back({v[0], Vec3(v[1], v[2], v[3])});
  }
  if (s.points.empty()) throw ParseError(name, 0, "probe script has no waypoints");
  return s;
}

ProbeScript read_probe_script(const std::string& path) {
  return parse_probe_script(read_file(path), path);
}

SimulatedProbe::SimulatedProbe(ProbeScript script, SimulatedProbeOptions opt)
    : script_(std::move(script)), opt_(opt) {
  if (script_.points.empty()) throw ArgumentError("simulated probe: empty script");
  if (!(opt_.mass > 0) || !(opt_.spring > 0) || !std::isfinite(opt_.mass) ||
      !std::isfinite(opt_.spring) || !std::isfinite(opt_.damping))
    throw ArgumentError("simulated probe: mass and spring must be positive");
  if (opt_.damping < 0) opt_.damping = 2 * std::sqrt(opt_.spring * opt_.mass);
  x_ = script_.at(0);
}

Vec3 SimulatedProbe::position(double t, double dt) {
  const Vec3 a = (opt_.spring * (script_.at(t) - x_) - opt_.damping * v_ + force_) / opt_.mass;
  v_ += a * dt;
  x_ += v_ * dt;
  return x_;
}

}  // namespace sw::haptics
