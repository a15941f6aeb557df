// `spacewalk haptic MESH --probe SCRIPT -o LOG`: the haptic servo loop (§5) on a surface or a
// 3-manifold with the simulated probe, wall-clock paced; logs every tick and the loop's timing.
#include "command.hpp"
#include "walk_args.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/model.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/io/output.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sw::cli {
namespace {

struct HapticArgs {
  TraceArgs trace;  // mesh, start, direction / angle, --homogeneous, --weld
  std::string mode = "static", constraint = "barrier", probe, format;
  double rate = 1000, seconds = -1;
  bool no_realtime = false;
  haptics::ForceOptions force;
};

nlohmann::json vec3(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json stats_json(const haptics::LoopStats& s) {
  return {{"ticks", s.ticks},
          {"elapsed_s", s.elapsed_s},
          {"achieved_hz", s.achieved_hz},
          {"period_mean_us", s.period_mean_us},
          {"period_jitter_us", s.period_jitter_us},
          {"period_max_us", s.period_max_us},
          {"work_p50_us", s.work_p50_us},
          {"work_p99_us", s.work_p99_us},
          {"work_max_us", s.work_max_us},
          {"late_ticks", s.late_ticks},
          {"realtime", s.realtime}};
}

int run_haptic(const HapticArgs& a) {
  const std::string& out = a.trace.output;
  if (out.empty()) throw ArgumentError("haptic: give a log file with -o LOG (.json or .csv)");
  std::string format = a.format;
  if (format.empty()) format = std::filesystem::path(out).extension() == ".csv" ? "csv" : "json";
  if (format != "json" && format != "csv")
    throw ArgumentError(fmt::format("haptic: --format '{}': expected json or csv", format));
  if (out != "-" && !a.trace.force && std::filesystem::exists(out)) throw FileExistsError(out);

  haptics::ForceOptions fo = a.force;
  fo.mode = haptics::parse_mode(a.mode);
  fo.constraint = haptics::parse_constraint(a.constraint);
  haptics::validate(fo);
  haptics::ProbeScript script = haptics::read_probe_script(a.probe);
  haptics::LoopOptions lo;
  lo.rate_hz = a.rate;
  lo.seconds = a.seconds >= 0 ? a.seconds : script.duration();
  if (lo.seconds <= 0)
    throw ArgumentError("haptic: the run is 0 s long (give --seconds or a later last waypoint)");
  lo.record = true;
  lo.realtime = !a.no_realtime;
  haptics::validate(lo);

  const std::unique_ptr<walk::Walkable> w = open_walkable(a.trace);
  const int k = w->simplex_dimension();
  walk::StartRequest start;
  if (!a.trace.start.empty()) start = parse_start(a.trace.start);
  start.point = a.trace.start_point;
  walk::DirectionRequest heading;
  heading.direction = a.trace.direction;
  heading.angle_deg = a.trace.angle_deg;
  const walk::Origin at = haptics::haptic_origin(*w, start, heading);
  print_warnings(at.warnings);
  const std::unique_ptr<haptics::Model> model = haptics::make_force_model(*w, at, fo);
  const int n = w->dimension();

  haptics::SimulatedProbe probe(std::move(script));
  haptics::ServoLoop loop(*model, probe, lo);
  loop.start();
  loop.wait();
  if (!loop.error().empty()) throw ArgumentError("haptic: " + loop.error());
  const haptics::LoopStats st = loop.stats();
  const auto& rec = loop.records();
  const auto& pts = loop.record_points();
  // The walker's simplex: a face and 3 barycentrics on a surface, a tetrahedron and 4 on a
  // 3-manifold.
  const char* simplex_key = k == 2 ? "face" : "tet";
  auto bary_json = [](const walk::SimplexPoint& p) {
    return std::vector<double>(p.bary.data(), p.bary.data() + p.bary.size());
  };

  if (format == "json") {
    nlohmann::json j;
    j["mesh"] = a.trace.mesh;
    j["dimension"] = n;
    j["simplex_dimension"] = k;
    j["mode"] = to_string(fo.mode);
    j["constraint"] = to_string(fo.constraint);
    j["device"] = probe.name();
    j["options"] = {{"rate_hz", lo.rate_hz},     {"seconds", lo.seconds},
                    {"stiffness", fo.stiffness}, {"damping", fo.damping},
                    {"max_force", fo.max_force}, {"radius", fo.radius},
                    {"gain", fo.gain},           {"dead_zone", fo.dead_zone}};
    j["stats"] = stats_json(st);
    nlohmann::json ticks = nlohmann::json::array();
    for (size_t i = 0; i < rec.size(); ++i) {
      const auto& r = rec[i];
      ticks.push_back(
          {{"t", r.t},
           {"probe", vec3(r.probe)},
           {"proxy", vec3(r.proxy)},
           {"force", vec3(r.force)},
           {"touching", r.touching},
           {simplex_key, r.where.simplex},
           {"bary", bary_json(r.where)},
           {"point", std::vector<double>(pts.begin() + long(i) * n, pts.begin() + long(i + 1) * n)},
           {fmt::format("proxy_{}", simplex_key), r.proxy_at.simplex}});
    }
    j["ticks"] = std::move(ticks);
    io::write_json_output(out, j, a.trace.force);
  } else {
    io::write_output(out, a.trace.force, [&](const io::TextPut& put) {
      std::string s = fmt::format(
          "t,probe_x,probe_y,probe_z,proxy_x,proxy_y,proxy_z,force_x,force_y,force_z,"
          "touching,{},b0,b1,b2{}",
          simplex_key, k == 3 ? ",b3" : "");
      for (int i = 0; i < n; ++i) s += fmt::format(",p{}", i + 1);
      s += fmt::format(",proxy_{}\n", simplex_key);
      for (size_t i = 0; i < rec.size(); ++i) {
        const auto& r = rec[i];
        s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", r.t, r.probe.x(), r.probe.y(),
                         r.probe.z(), r.proxy.x(), r.proxy.y(), r.proxy.z(), r.force.x(),
                         r.force.y(), r.force.z(), int(r.touching), r.where.simplex);
        for (int b = 0; b < r.where.bary.size(); ++b) s += fmt::format(",{}", r.where.bary[b]);
        for (int c = 0; c < n; ++c) s += fmt::format(",{}", pts[i * size_t(n) + size_t(c)]);
        s += fmt::format(",{}\n", r.proxy_at.simplex);
        if (s.size() > (1u << 20)) put(s), s.clear();
      }
      put(s);
    });
  }
  std::cerr << fmt::format(
      "haptic: {} ticks in {:.3f} s ({:.1f} Hz), period jitter {:.1f} us, tick work p50 {:.1f} "
      "us, p99 {:.1f} us, max {:.1f} us{}\n",
      st.ticks, st.elapsed_s, st.achieved_hz, st.period_jitter_us, st.work_p50_us, st.work_p99_us,
      st.work_max_us, st.realtime ? " (real-time scheduling)" : "");
  return 0;
}

}  // namespace
}  // namespace sw::cli

SW_COMMAND(
    "haptic", "Feel a surface or a 3-manifold: the §5 haptic loop with a simulated probe, logged",
    55, [](CLI::App& sub) {
      auto a = std::make_shared<sw::cli::HapticArgs>();
      sub.add_option("MESH", a->trace.mesh, "mesh file or built-in shape spec")->required();
      sub.add_option("--mode", a->mode, "static (object fixed) or dynamic (the probe drives)")
          ->capture_default_str();
      sub.add_option("--constraint", a->constraint,
                     "barrier (one-sided) or cage (two-sided: probe held to the surface)")
          ->capture_default_str();
      sub.add_option("--probe", a->probe, "probe script: lines 't x y z' (s, view coordinates)")
          ->required();
      sub.add_option("--rate", a->rate, "servo rate in Hz")->capture_default_str();
      sub.add_option("--seconds", a->seconds, "run length (default: the script's last time)");
      sub.add_flag("--no-realtime", a->no_realtime,
                   "normal scheduling for the loop thread (default: SCHED_FIFO when permitted)");
      sub.add_option("--stiffness", a->force.stiffness, "force per unit penetration")
          ->capture_default_str();
      sub.add_option("--damping", a->force.damping, "force per unit normal speed")
          ->capture_default_str();
      sub.add_option("--max-force", a->force.max_force, "force clamp (device maximum)")
          ->capture_default_str();
      sub.add_option("--radius", a->force.radius, "static: lateral neighbourhood radius")
          ->capture_default_str();
      sub.add_option("--gain", a->force.gain, "dynamic: walk speed per unit lateral offset (1/s)")
          ->capture_default_str();
      sub.add_option("--dead-zone", a->force.dead_zone, "dynamic: offset that does not walk")
          ->capture_default_str();
      sub.add_option("--start", a->trace.start,
                     "P: F:b0,b1,b2 (surface, default 0:1,1,1), T:b0,b1,b2,b3 (3-manifold)");
      sub.add_option("--start-point", a->trace.start_point, "P: mesh point nearest x1,...,xN")
          ->delimiter(',');
      sub.add_option("--direction", a->trace.direction, "heading v1,...,vN (ambient)")
          ->delimiter(',');
      sub.add_option("--angle", a->trace.angle_deg, "heading in degrees in the start triangle");
      sub.add_option("-o,--output", a->trace.output, "log file (.json, or .csv)")->required();
      sub.add_option("--format", a->format, "json or csv (default: by the log's extension)");
      sw::cli::add_force_flag(sub, a->trace.force, "log");
      sub.add_flag("--homogeneous", a->trace.homogeneous, "4OFF: homogeneous coordinates");
      sw::cli::add_weld_option(sub, a->trace.weld);
      return [a]() -> int { return sw::cli::run_haptic(*a); };
    });
