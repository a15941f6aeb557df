// The walk flags of `trace`, `family` and `haptic` as library requests (see walk_args.hpp).
#include "walk_args.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include <unistd.h>  // isatty

namespace sw::cli {

std::string cli_spelling(std::string_view word) {
  return "--" + std::string(word);
}

void add_trace_flags(CLI::App& sub, const std::shared_ptr<TraceArgs>& a, bool curves) {
  sub.add_option("MESH", a->mesh, "mesh file or built-in shape spec (e.g. torus:R=1,r=0.4)")
      ->required();
  sub.add_option("--start", a->start,
                 curves ? "start: F:b0,b1,b2 (surface: triangle F, barycentrics, renormalised), "
                          "SEG:t (curve), T:b0,b1,b2,b3 (3-manifold)"
                        : "start: F:b0,b1,b2 (triangle F, barycentrics, renormalised) or "
                          "T:b0,b1,b2,b3 (3-manifold)");
  sub.add_option("--start-point", a->start_point, "start at the mesh point nearest to x1,...,xN")
      ->delimiter(',');
  sub.add_option("--direction", a->direction,
                 fmt::format("ambient direction v1,...,vN, projected onto the start simplex "
                             "(a warning beyond {:g}°, refused beyond {:g}° out of a triangle's "
                             "plane)",
                             walk::kWarnDirectionTiltDeg, walk::kMaxDirectionTiltDeg))
      ->delimiter(',');
  sub.add_option(
      "--angle", a->angle_deg,
      "direction in degrees, in the start triangle from its first towards its second vertex, "
      "turning towards the third");
  sub.add_option("--length", a->length, "arc length to walk")->required();
  sub.add_option("--max-crossings", a->max_crossings,
                 curves ? "the crossing budget: refuse a walk estimated to cross more facets"
                        : "the crossing budget of the whole family: refuse one estimated to "
                          "cross more facets")
      ->check(CLI::Range(1LL, walk::kLargestMaxCrossings))
      ->capture_default_str();
  sub.add_option("--mode", a->mode,
                 "facet | smooth | frames (view frame follows the facet, the interpolated "
                 "tangent plane, or the slerp-interpolated vertex frames of the paper's Section 4)")
      ->check(CLI::IsMember(words(walk::kModeNames)));
  sub.add_option("--strategy", a->strategy,
                 "N-D frame alternative of the paper's Section 3: 1, 2 or 3")
      ->check(CLI::Range(1, 3));
  sub.add_option("--boundary", a->boundary, "stop | reflect at boundary edges (surfaces)")
      ->check(CLI::IsMember(words(walk::kBoundaryNames)));
  sub.add_flag("--frames", a->frames, "also output the view frame after every crossing (JSON)");
  sub.add_option(
         "--format", a->format,
         "json | csv | obj | vect | vtk | npz (default: from the extension of -o, else json)")
      ->check(CLI::IsMember({"json", "csv", "obj", "vect", "vtk", "npz"}));
  sub.add_option("-o,--output", a->output, "output file (default: standard output)");
  add_force_flag(sub, a->force);
  sub.add_flag("--homogeneous", a->homogeneous, "read 4OFF coordinates as homogeneous");
  add_weld_option(sub, a->weld);
  if (!curves) return;
  sub.add_option("--curve-mode", a->curve_mode, "curves: 2d-tangent | 3d-2d | 3d-3d | screen-2d")
      ->check(CLI::IsMember(words(walk::kCurveModeNames)));
  sub.add_option("--nd-choice", a->nd_choice, "curves: N-D alternative 1, 2 or 3")
      ->check(CLI::Range(1, 3));
  sub.add_flag("--frenet", a->frenet, "curves: orient by the Frenet frame");
}

void record_given_flags(const CLI::App& sub, TraceArgs& args) {
  args.given.clear();
  for (const CLI::Option* o : sub.get_options())
    if (o->count() > 0 && !o->get_lnames().empty()) args.given.insert("--" + o->get_lnames()[0]);
}

void resolve_output(TraceArgs& args) {
  static const char* kKnown[] = {"json", "csv", "obj", "vect", "vtk", "npz"};
  std::string ext;
  if (!args.output.empty() && args.output != "-") {
    ext = std::filesystem::path(args.output).extension().string();
    if (!ext.empty()) ext = ext.substr(1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
  }
  const bool known = std::find(std::begin(kKnown), std::end(kKnown), ext) != std::end(kKnown);
  if (args.format.empty()) {
    if (known)
      args.format = ext;
    else if (ext.empty())
      args.format = "json";
    else
      throw ArgumentError(fmt::format(
          "-o {}: cannot tell the format from the extension '.{}' (use .json .csv .obj .vect "
          ".vtk .npz, or --format)",
          args.output, ext));
  } else if (known && ext != args.format) {
    throw ArgumentError(
        fmt::format("--format {} does not match the extension of -o {}", args.format, args.output));
  }
  if (args.format == "npz" && (args.output.empty() || args.output == "-") && isatty(STDOUT_FILENO))
    throw ArgumentError(
        "--format npz is binary (a NumPy archive): give -o FILE.npz, or redirect standard output");
  if (!args.output.empty() && args.output != "-" && !args.force &&
      std::filesystem::exists(args.output))
    throw FileExistsError(args.output);
}

std::unique_ptr<walk::Walkable> open_walkable(const TraceArgs& args) {
  OpenOptions oo;
  oo.read.homogeneous_4off = args.homogeneous;
  oo.build = build_options(args.weld);
  return std::make_unique<walk::Walkable>(open_mesh(args.mesh, oo), args.mesh, cli_spelling);
}

namespace {

double start_number(std::string_view s, const char* what) {
  const char* b = s.data();
  const char* e = b + s.size();
  while (b < e && *b == ' ') ++b;
  double v = 0;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e || !std::isfinite(v))
    throw ArgumentError(fmt::format("--start: {} '{}' is not a finite number", what, s));
  return v;
}

}  // namespace

walk::StartRequest parse_start(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw ArgumentError(fmt::format(
        "--start: expected S:x0,x1,... (a simplex number, then its barycentrics; a curve's "
        "SEG:t), got '{}'",
        spec));
  walk::StartRequest r;
  const double s = start_number(std::string_view(spec).substr(0, colon), "simplex");
  if (s != std::floor(s) || s < 0 || s > 2e9)
    throw ArgumentError(
        fmt::format("--start: simplex {} is not a simplex number", spec.substr(0, colon)));
  r.simplex = static_cast<Index>(s);
  const std::string_view rest = std::string_view(spec).substr(colon + 1);
  for (size_t pos = 0;;) {
    const size_t comma = rest.find(',', pos);
    r.barycentric.push_back(start_number(
        rest.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos),
        "number"));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return r;
}

walk::TraceRequest trace_request(const TraceArgs& args) {
  auto given = [&](const char* flag) { return args.given.count(flag) > 0; };
  if (args.frames && args.format != "json")
    throw ArgumentError(
        "--frames does not apply here: the view frames are written only in JSON; csv, obj, vect, "
        "vtk and npz hold the path alone");
  walk::TraceRequest t;
  if (!args.start.empty()) t.start = parse_start(args.start);
  t.start.point = args.start_point;
  t.direction.direction = args.direction;
  t.direction.angle_deg = args.angle_deg;
  t.length = args.length;
  walk::WalkSettings& s = t.settings;
  if (given("--mode")) s.mode = parse_word(walk::kModeNames, args.mode, "--mode");
  if (given("--strategy")) s.strategy = static_cast<walk::NdStrategy>(args.strategy);
  if (given("--boundary"))
    s.boundary = parse_word(walk::kBoundaryNames, args.boundary, "--boundary");
  if (given("--curve-mode"))
    s.curve_mode = parse_word(walk::kCurveModeNames, args.curve_mode, "--curve-mode");
  if (given("--nd-choice")) s.nd_choice = args.nd_choice;
  if (given("--frenet")) s.frenet = args.frenet;
  // Only JSON holds the view frame; without it a recorded path keeps the engine's fast loop.
  t.frame = args.format == "json";
  t.frames = args.frames;
  t.max_crossings = args.max_crossings;
  return t;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "spacewalk: warning: %s\n", w.c_str());
}

void warn_large_output(const TraceArgs& args, long long points, int n) {
  // Bytes per coordinate as written: JSON ~ 24 (indented, full precision), text ~ 20, npz 8
  // (and 4 per point for its face).
  const double per = args.format == "json" ? 24.0 : args.format == "npz" ? 8.0 + 4.0 / n : 20.0;
  const double bytes =
      double(points) * n * per * (args.frames && args.format == "json" ? 1.0 + n : 1.0);
  if (bytes > kLargeOutputBytes)
    std::fprintf(
        stderr, "spacewalk: warning: writing about %.0f MB (%lld path points) to %s\n", bytes / 1e6,
        points,
        args.output.empty() || args.output == "-" ? "standard output" : args.output.c_str());
}

std::vector<io::PathView> path_views(const std::vector<const walk::WalkResult*>& rs) {
  std::vector<io::PathView> v;
  v.reserve(rs.size());
  for (const walk::WalkResult* r : rs)
    v.push_back({r->dimension, &r->path.points, &r->path.simplices, r->end.simplex});
  return v;
}

namespace {

walk::Cancel* g_interrupt = nullptr;
struct sigaction g_previous {};
bool g_installed = false;

extern "C" void on_interrupt(int) {
  if (g_interrupt) g_interrupt->request();
}

}  // namespace

InterruptibleWalk::InterruptibleWalk() {
  sigaction(SIGINT, nullptr, &g_previous);
  if (g_previous.sa_handler == SIG_IGN) return;  // a background job keeps ignoring it
  g_interrupt = &cancel;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C is the default: the process ends
  sigaction(SIGINT, &sa, nullptr);
  g_installed = true;
}

InterruptibleWalk::~InterruptibleWalk() {
  if (g_installed) sigaction(SIGINT, &g_previous, nullptr);
  g_installed = false;
  g_interrupt = nullptr;
}

}  // namespace sw::cli
