// `spacewalk family MESH --start ... (--fan COUNT [--spread DEG] | --parallel COUNT --spacing D)
// --length L [--threads T] [--stats]`: families of straightest geodesics (paper Figures 8-10)
// on surfaces and 3-manifolds, traced in parallel, held to one crossing budget for the whole
// family (walk::Walkable::family).
#include "command.hpp"
#include "walk_args.hpp"

#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/walk/result_json.hpp>

#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <span>

namespace {

// Bytes of an archive besides the points' data (headers, central directory), with room to spare.
constexpr double kNpzHeadroom = 4096;

struct FamilyArgs {
  std::optional<int> fan, parallel;
  double spread = 360;
  std::optional<double> spacing;
  int threads = 0;
  bool stats = false;
};

void print_stats(const sw::walk::FamilyResult& fr) {
  std::fprintf(stderr,
               "crossings %lld  ns/crossing %.1f  seconds %.6f  threads %d  worker_cpu %.6f\n",
               fr.crossings, fr.crossings ? fr.seconds * 1e9 / double(fr.crossings) : 0.0,
               fr.seconds, fr.threads, fr.cpu_seconds);
}

int run_family(sw::cli::TraceArgs& args, const FamilyArgs& fam) {
  using namespace sw;
  cli::resolve_output(args);
  if (fam.fan.has_value() == fam.parallel.has_value())
    throw ArgumentError("family: give exactly one of --fan COUNT or --parallel COUNT");
  const std::unique_ptr<walk::Walkable> w = cli::open_walkable(args);
  walk::FamilyRequest f;
  f.trace = cli::trace_request(args);
  f.kind = fam.fan ? walk::FamilyOptions::Kind::kFan : walk::FamilyOptions::Kind::kParallel;
  f.count = fam.fan ? *fam.fan : *fam.parallel;
  f.spread_deg = fam.spread;
  if (fam.spacing) f.spacing = *fam.spacing;
  f.threads = fam.threads;
  cli::InterruptibleWalk interrupt;
  f.trace.cancel = &interrupt.cancel;
  std::vector<std::string> warnings;
  const int n = w->dimension();
  // The paths alone (CSV, npz) as flat arrays traced in bulk (Walkable::family_paths*).
  const bool to_file = !args.output.empty() && args.output != "-";
  if ((args.format == "csv" || args.format == "npz") && to_file) {
    // Written as it is traced, a batch at a time, the paths never held whole. A family over
    // the budget fails before the file exists: the atomic write removes its temporary.
    walk::FamilyResult fr;
    const auto trace = [&](const std::function<void(const walk::WalkPaths&)>& write) {
      fr = w->family_paths_each(
          f,
          [&](int first, const walk::WalkPaths& batch) {
            // Announced before the first row, from the first batch's points per member.
            if (first == 0)
              cli::warn_large_output(
                  args, (long long)batch.arrays.num_points() * f.count / (long long)batch.size(),
                  n);
            write(batch);
          },
          256, &warnings);
    };
    if (args.format == "csv") {
      io::write_output(args.output, args.force, [&](const io::TextPut& put) {
        io::CsvPathStream csv(n, put);
        trace([&](const walk::WalkPaths& batch) {
          for (size_t k = 0; k < batch.size(); ++k) csv.add(batch.arrays, k);
        });
        csv.finish();
      });
    } else {
      // The archive's headers are completed in place at the end. A batch reaches the file only
      // within the crossing budget, so the points are at most (budget + 2 per member) × N
      // doubles: ZIP64 records where that could reach 4 GiB.
      const double most = (double(f.trace.max_crossings) + 2.0 * f.count) * n * 8.0;
      write_file_atomic_rewritable(
          args.output, args.force, [&](const ByteSink& put, const ByteRewrite& rewrite) {
            io::NpzPathStream npz(n, put, rewrite, most + kNpzHeadroom >= 0x1p32);
            trace([&](const walk::WalkPaths& batch) { npz.add(batch.arrays); });
            npz.finish();
          });
    }
    cli::print_warnings(warnings);
    if (fam.stats) print_stats(fr);
    return 0;
  }
  if (args.format == "npz") {  // to standard output: kept whole, then written in order
    walk::WalkPaths paths;
    const walk::FamilyResult fr = w->family_paths(f, paths, &warnings);
    cli::print_warnings(warnings);
    cli::warn_large_output(args, (long long)paths.arrays.num_points(), n);
    io::write_output(args.output, args.force,
                     [&](const io::TextPut& put) { io::write_paths_npz(paths.arrays, put); });
    if (fam.stats) print_stats(fr);
    return 0;
  }
  const walk::FamilyResult fr = w->family(f, &warnings);
  cli::print_warnings(warnings);
  long long points = 0;
  for (const auto& p : fr.paths) points += (long long)p.path.size();
  cli::warn_large_output(args, points, n);
  if (args.format == "json") {
    io::write_json_output(args.output, walk::family_to_json(fr), args.force);
  } else {
    std::vector<const walk::WalkResult*> rs;
    for (const auto& p : fr.paths) rs.push_back(&p);
    io::write_paths_output(args.output, args.format, cli::path_views(rs), args.force);
  }
  if (fam.stats) print_stats(fr);
  return 0;
}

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
    sw::cli::record_given_flags(sub, *args);
    return run_family(*args, *fam);
  };
}

}  // namespace

SW_COMMAND("family",
           "Trace a fan or a parallel family of geodesics on a surface or a 3-manifold (in "
           "parallel)",
           31, family_setup);
