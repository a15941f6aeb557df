// `spacewalk family MESH --start ... (--fan COUNT [--spread DEG] | --parallel COUNT --spacing D)
// --length L [--threads T] [--stats]`: families of straightest geodesics (paper Figures 8-10),
// traced in parallel.
#include "command.hpp"
#include "trace_surface.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/vertex_frames.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>

namespace {

struct FamilyArgs {
  std::optional<int> fan, parallel;
  double spread = 360;
  std::optional<double> spacing;
  int threads = 0;
  bool stats = false;
};

std::function<int()> family_setup(CLI::App& sub) {
  auto args = std::make_shared<sw::cli::TraceArgs>();
  auto fam = std::make_shared<FamilyArgs>();
  sw::cli::add_trace_flags(sub, args, false);
  sub.add_option("--fan", fam->fan, "COUNT geodesics fanning out from the start");
  sub.add_option("--spread", fam->spread, "fan: total angle in degrees (360 = evenly all round)");
  sub.add_option("--parallel", fam->parallel, "COUNT parallel geodesics, side by side");
  sub.add_option("--spacing", fam->spacing, "parallel: geodesic distance between neighbours");
  sub.add_option("--threads", fam->threads, "worker threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  sub.add_flag(
      "--stats", fam->stats,
      "print crossings, ns/crossing, seconds, threads and the workers' summed CPU time to stderr");
  return [args, fam, &sub]() -> int {
    using namespace sw;
    cli::record_given_flags(sub, *args);
    cli::resolve_output_format(*args);
    if (fam->fan.has_value() == fam->parallel.has_value())
      throw ArgumentError("family: give exactly one of --fan COUNT or --parallel COUNT");
    walk::FamilyOptions fo;
    if (fam->fan) {
      if (*fam->fan < 1 || *fam->fan > 1000000)
        throw ArgumentError("--fan COUNT must be in 1..1000000");
      if (!std::isfinite(fam->spread)) throw ArgumentError("--spread must be finite");
      fo.kind = walk::FamilyOptions::Kind::kFan;
      fo.count = *fam->fan;
      fo.spread_deg = fam->spread;
    } else {
      if (*fam->parallel < 1 || *fam->parallel > 1000000)
        throw ArgumentError("--parallel COUNT must be in 1..1000000");
      if (!fam->spacing || !(*fam->spacing > 0) || !std::isfinite(*fam->spacing))
        throw ArgumentError("--parallel needs --spacing D > 0");
      fo.kind = walk::FamilyOptions::Kind::kParallel;
      fo.count = *fam->parallel;
      fo.spacing = *fam->spacing;
    }
    fo.threads = fam->threads;
    if (!args->output.empty() && args->output != "-" && !args->force &&
        std::filesystem::exists(args->output))
      throw FileExistsError(args->output);
    const SimplicialComplex mesh = cli::open_trace_mesh(*args);
    if (mesh.simplex_dimension() != 2)
      throw ArgumentError(fmt::format(
          "family: {} is not a surface (simplex dimension {}); families walk triangle meshes",
          args->mesh, mesh.simplex_dimension()));
    cli::check_trace_flags(*args, 2);
    const walk::WalkMesh wm(mesh);
    walk::SurfacePoint at;
    Vec2 dir;
    cli::resolve_surface_start(*args, wm, at, dir);
    fo.trace = cli::surface_trace_options(*args);
    const auto print_stats = [&](const walk::FamilyResult& fr) {
      if (fam->stats)
        std::fprintf(
            stderr, "crossings %lld  ns/crossing %.1f  seconds %.6f  threads %d  worker_cpu %.6f\n",
            fr.crossings, fr.crossings ? fr.seconds * 1e9 / double(fr.crossings) : 0.0, fr.seconds,
            fr.threads, fr.cpu_seconds);
    };
    // Paths alone (no view frame): traced in bulk (walk::trace_family_paths*, the same paths
    // bit for bit as trace_family).
    const auto check_crossings = [&](const walk::WalkPaths& p) {
      for (size_t k = 0; k < p.size(); ++k)
        if (p.crossings[k] >= args->max_crossings)
          throw cli::max_crossings_error(*args, p.crossings[k], p.lengths[k]);
    };
    if (args->format == "csv" && !args->output.empty() && args->output != "-") {
      // Written as it is traced, a batch at a time, the paths never held whole (their fresh
      // pages were most of a large family's cost). A path over --max-crossings fails the
      // command before the file exists: the atomic write removes its temporary.
      walk::FamilyResult fr;
      io::write_output(args->output, args->force, [&](const io::TextPut& put) {
        io::CsvPathStream csv(wm.dimension(), put);
        fr = walk::trace_family_paths_each(
            wm, at, dir, fo, [&](int first, const walk::WalkPaths& batch) {
              check_crossings(batch);
              // Announced before the first row, from the first batch's points per member.
              if (first == 0)
                cli::warn_large_output(
                    *args,
                    (long long)batch.arrays.num_points() * fo.count / (long long)batch.size(),
                    wm.dimension());
              for (size_t k = 0; k < batch.size(); ++k) csv.add(batch.arrays, k);
            });
        csv.finish();
      });
      print_stats(fr);
      return 0;
    }
    if (args->format == "npz") {
      walk::WalkPaths paths;
      const walk::FamilyResult fr = walk::trace_family_paths(wm, at, dir, fo, paths);
      check_crossings(paths);
      cli::warn_large_output(*args, (long long)paths.arrays.num_points(), wm.dimension());
      io::write_output(args->output, args->force,
                       [&](const io::TextPut& put) { io::write_paths_npz(paths.arrays, put); });
      print_stats(fr);
      return 0;
    }
    std::unique_ptr<walk::TangentField> tf;
    std::unique_ptr<walk::VertexFrames> vf;
    if (fo.trace.mode != walk::FrameMode::kFacet) tf = std::make_unique<walk::TangentField>(wm);
    if (fo.trace.mode == walk::FrameMode::kFrames)
      vf = std::make_unique<walk::VertexFrames>(wm, *tf);
    const walk::FamilyResult fr = walk::trace_family(wm, at, dir, fo, tf.get(), vf.get());
    long long points = 0;
    for (const auto& p : fr.paths) {
      if (p.crossings >= args->max_crossings)
        throw cli::max_crossings_error(*args, p.crossings, p.length);
      points += (long long)p.path.size();
    }
    cli::warn_large_output(*args, points, wm.dimension());
    if (args->format == "json") {
      io::write_json_output(args->output, walk::family_to_json(fr), args->force);
    } else {
      std::vector<const walk::WalkResult*> rs;
      for (const auto& p : fr.paths) rs.push_back(&p);
      io::write_paths_output(args->output, args->format, cli::path_views(rs), args->force);
    }
    print_stats(fr);
    return 0;
  };
}

}  // namespace

SW_COMMAND("family", "Trace a fan or a parallel family of geodesics on a surface (in parallel)", 31,
           family_setup);
