// The picture policy and the picture options (picture.hpp).
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/suggest.hpp>
#include <spacewalk/render/cut_view.hpp>
#include <spacewalk/render/cutaway.hpp>
#include <spacewalk/render/oblique.hpp>
#include <spacewalk/render/picture.hpp>
#include <spacewalk/render/words.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace sw::render {

namespace {

constexpr double kHuge = 1e6;  // upper end of the distance-like ranges (object radii)
constexpr double kMaxIndex = 2147483647.0;

using K = OptionKind;

// {name, flag, off_flag, kind, lo, hi, help, off_help, look}
const std::vector<PictureOption> kOptions = {
    {"size", "--size", nullptr, K::kText, 0, 0,
     "image size WxH, each side up to 8192 (default 1024x768)", nullptr, false},
    {"surface", nullptr, "--no-surface", K::kFlag, 0, 0, "draw the simplices (default on)",
     "the paths only, no surface (panels b of Figures 8-10)", false},
    {"wireframe", "--wireframe", nullptr, K::kFlag, 0, 0, "draw the mesh edges", nullptr, false},
    {"smooth", "--smooth", nullptr, K::kFlag, 0, 0, "smooth shading (per-vertex tangent planes)",
     nullptr, false},
    {"depth_color", "--depth-color", "--no-depth-color", K::kFlag, 0, 0,
     "colour by 4D depth w: blue near -> red far, with a colour bar (default: on in R^4 and "
     "beyond)",
     "no 4D depth colour, also in R^4 and beyond", false},
    {"paths_depth_color", "--paths-depth-color", "--no-paths-depth-color", K::kFlag, 0, 0,
     "colour the paths by 4D depth too (default: with depth colour and no surface)",
     "the paths in their own colours, also without a surface", false},
    {"tubes", "--tubes", nullptr, K::kFlag, 0, 0, "paths as shaded tubes instead of lines", nullptr,
     false},
    {"cut", "--cut", nullptr, K::kNumber, 0, 10,
     "3-manifolds: cut away all but the tetrahedra within RADIUS object radii of the walker (or, "
     "without one, of a point where near and far sit side by side), drawn as their shaded "
     "boundary over a faint silhouette of the rest",
     nullptr, false},
    {"cut_shape", "--cut-shape", nullptr, K::kText, 0, 0,
     "the cut-away: ball (default), geodesic (ball inside the manifold) or slab (across the gaze)",
     nullptr, false},
    {"slice", "--slice", nullptr, K::kFlag, 0, 0,
     "3-manifolds: the slice through the walker (or the centre) across the gaze, as a surface "
     "over a faint silhouette of the rest",
     nullptr, false},
    {"marker", nullptr, "--no-marker", K::kFlag, 0, 0,
     "the interest-point marker (default: with a walker's frame)", "hide the interest-point marker",
     false},
    {"color_bar", nullptr, "--no-colorbar", K::kFlag, 0, 0, "the depth colour bar (default on)",
     "hide the depth colour bar", false},
    {"xray", nullptr, "--no-xray", K::kFlag, 0, 0,
     "show the walker, trail and paths through the sheets that hide them (default on)",
     "do not show the walker, trail and paths through the sheets that hide them", false},
    {"treadmill", "--treadmill", nullptr, K::kFlag, 0, 0,
     "treadmill orientation (facet plane = floor), else screen", nullptr, false},
    {"keep_side", "--keep-side", nullptr, K::kFlag, 0, 0,
     "R^3: keep the frame's gaze sign (default: look from outside)", nullptr, false},
    {"projection", "--projection", nullptr, K::kText, 0, 0,
     "4D->3D projection: perspective (default) or orthographic", nullptr, false},
    {"eye4", "--eye4", nullptr, K::kNumber, 0.05, kHuge,
     "4D eye distance, object radii (default 4)", nullptr, false},
    {"distance", "--distance", nullptr, K::kNumber, 0.01, kHuge,
     "3D camera distance, object radii (default: fitted so nothing is clipped)", nullptr, false},
    {"fov", "--fov", nullptr, K::kNumber, 1, 170, "vertical field of view, degrees (default 40)",
     nullptr, false},
    {"opacity", "--opacity", nullptr, K::kNumber, 0, 1, "surface opacity 0..1 (default 1)", nullptr,
     false},
    {"title", "--title", nullptr, K::kText, 0, 0, "caption at the top left", nullptr, false},
    {"face", "--face", nullptr, K::kInteger, -1, kMaxIndex,
     "simplex to highlight (default: the frame's face)", nullptr, false},
    {"rotate4", "--rotate4", nullptr, K::kText, 0, 0,
     "4D orientation: plane rotations of the view frame in order, e.g. xw:30,yw:-15 (axes x y z "
     "w or row numbers)",
     nullptr, true},
    {"alpha", "--alpha", nullptr, K::kNumber, -360, 360,
     "projective-plane: the projection angle alpha in degrees (0: Roman surface, 90: cross-cap; "
     "Figure 10 uses 45)",
     nullptr, true},
    {"turn", "--turn", nullptr, K::kText, 0, 0,
     "3D view: turns about the screen axes in order, e.g. x:-30,y:35 (default for a whole "
     "object: x:25,y:30)",
     nullptr, true},
    {"background", "--background", nullptr, K::kText, 0, 0,
     "background: white (default), black, gray or #rrggbb", nullptr, true},
    {"transparent", "--transparent", nullptr, K::kFlag, 0, 0, "transparent background (PNG alpha)",
     nullptr, true},
    {"colormap", "--colormap", nullptr, K::kText, 0, 0,
     "4D depth colours: coolwarm (default), viridis or bwr", nullptr, true},
    {"detail", "--detail", nullptr, K::kNumber, 0, 100,
     "far surface of a large mesh drawn coarser where no vertex leaves it by more than PX "
     "pixels (default 1; 0: every triangle)",
     nullptr, true},
};

const char* kind_words(OptionKind k) {
  switch (k) {
    case K::kFlag:
      return "True or False";
    case K::kInteger:
      return "a whole number";
    case K::kNumber:
      return "a number";
    case K::kText:
      return "text";
  }
  return "";
}

std::string number_text(double x) {
  return fmt::format("{:g}", x);
}

Vec tet_centre(const SimplicialComplex& m, Index t) {
  Vec c = Vec::Zero(m.ambient_dimension());
  for (Index v : m.simplex(t)) c += m.position(v) / 4.0;
  return c;
}

// Without a walker a cut-away or slice opens around the tetrahedron nearest to
// c + d (x - w) / sqrt 2: c the frame's centre, d its distance from the nearest tetrahedron, x
// the screen's horizontal and w the 4D depth, as directions of R^N. On a manifold around c
// (s3, the 600-cell) that is where it leans 45 degrees into the fourth dimension across the
// screen, so that the cut shows near and far side by side instead of a cap of one depth; on
// one through c (a field volume), and in R^3, it is c's nearest tetrahedron.
Index open_at(const SimplicialComplex& m, const ViewFrame& f, const ViewOptions& v) {
  const Index nt = m.num_simplices();
  std::vector<Vec> centres(static_cast<size_t>(nt));
  Index start = 0;
  double best = 1e300;
  for (Index t = 0; t < nt; ++t) {
    centres[size_t(t)] = tet_centre(m, t);
    if (const double d = (centres[size_t(t)] - f.origin).norm(); d < best) best = d, start = t;
  }
  const int n = m.ambient_dimension();
  if (n < 4 || nt == 0) return start;
  // The screen's x in projection coordinates is the first row of the camera's turn.
  const Mat4 view = make_camera(v, 1.0, 1.0).view;
  Vec4 a = Vec4::Zero();
  a.head<3>() = view.topLeftCorner<3, 3>().row(0).transpose();
  a[3] = -1.0;  // and toward the 4D eye
  const Vec target = f.origin + best / std::sqrt(2.0) * f.rotation.topRows(4).transpose() * a;
  best = 1e300;
  for (Index t = 0; t < nt; ++t)
    if (const double d = (centres[size_t(t)] - target).norm(); d < best) best = d, start = t;
  return start;
}

// A cut seen whole (no walker) is lopsided about P: the 4D perspective magnifies its near
// side. After fit_view, centre the cut's extent in the part of the image the colour bar and
// the title leave free and fill it again, a few rounds of shift and distance (image sizes
// scale about as 1 / distance).
void centre_cut(const SimplicialComplex& cut, const SceneState& s, ViewOptions& v, double radius,
                int width, int height) {
  const double aspect = double(width) / height, k = 1.0 - kFitMargin;
  // The free part's centre and half-size in normalised device coordinates: fit_view's shift.
  const double cx = v.shift_x, cy = v.shift_y, hx = 1 - std::abs(cx), hy = 1 - std::abs(cy);
  for (int round = 0; round < 4; ++round) {
    const Camera cam = make_camera(v, radius, aspect);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (Index i = 0; i < cut.num_vertices(); ++i) {
      const Vec4 q = project_to_volume(s.frame, cam, cut.position(i));
      const Vec4 c = cam.proj * cam.view * Vec4(q[0], q[1], q[2], 1.0);
      if (c[3] <= 1e-12) return;  // behind the camera: leave the fit as it is
      for (int a = 0; a < 2; ++a)
        lo[a] = std::min(lo[a], c[a] / c[3]), hi[a] = std::max(hi[a], c[a] / c[3]);
    }
    v.shift_x += cx - 0.5 * (lo[0] + hi[0]);
    v.shift_y += cy - 0.5 * (lo[1] + hi[1]);
    const double fill = std::max((hi[0] - lo[0]) / (2 * k * hx), (hi[1] - lo[1]) / (2 * k * hy));
    if (fill > 0) v.distance *= fill;
  }
}

}  // namespace

const std::vector<PictureOption>& picture_options() {
  return kOptions;
}

const PictureOption* find_picture_option(std::string_view name) {
  for (const auto& o : kOptions)
    if (name == o.name) return &o;
  return nullptr;
}

Rgba parse_background(const std::string& s) {
  if (s == "white") return {1, 1, 1, 1};
  if (s == "black") return {0, 0, 0, 1};
  if (s == "gray" || s == "grey") return {0.5f, 0.5f, 0.5f, 1};
  unsigned v = 0;
  if (s.size() == 7 && s[0] == '#' &&
      s.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos &&
      std::sscanf(s.c_str() + 1, "%x", &v) == 1)
    return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1};
  throw ArgumentError(fmt::format("background '{}': expected white, black, gray or #rrggbb", s));
}

void set_picture_option(PictureOptions& o, std::string_view name, const OptionValue& value,
                        const std::string& shown) {
  const PictureOption* opt = find_picture_option(name);
  if (!opt) {
    std::vector<std::string> known;
    for (const auto& k : kOptions) known.push_back(k.name);
    const std::string near = closest_name(std::string(name), known);
    if (!near.empty())
      throw ArgumentError(fmt::format("{}: unknown option; did you mean {}?", shown, near));
    throw ArgumentError(
        fmt::format("{}: unknown option (known: {})", shown, fmt::join(known, ", ")));
  }
  auto wrong = [&] {
    return ArgumentError(fmt::format("{}: expected {}", shown, kind_words(opt->kind)));
  };
  bool flag = false;
  double x = 0;
  std::string text;
  switch (opt->kind) {
    case K::kFlag:
      if (!std::holds_alternative<bool>(value)) throw wrong();
      flag = std::get<bool>(value);
      break;
    case K::kInteger:
    case K::kNumber:
      if (!std::holds_alternative<double>(value)) throw wrong();
      x = std::get<double>(value);
      if (!std::isfinite(x) || x < opt->lo || x > opt->hi)
        throw ArgumentError(fmt::format("{}: {} is outside {}..{}", shown, number_text(x),
                                        number_text(opt->lo), number_text(opt->hi)));
      if (opt->kind == K::kInteger && x != std::floor(x))
        throw ArgumentError(fmt::format("{}: {} is not a whole number", shown, number_text(x)));
      break;
    case K::kText:
      if (!std::holds_alternative<std::string>(value)) throw wrong();
      text = std::get<std::string>(value);
      break;
  }
  // The words of the library's parsers, prefixed with how the user wrote the option.
  auto parsed = [&](auto f) {
    try {
      return f();
    } catch (const ArgumentError& e) {
      throw ArgumentError(fmt::format("{}: {}", shown, e.what()));
    }
  };
  const std::string_view n = name;
  if (n == "size") {
    parsed([&] { parse_size(text, o.width, o.height); });
  } else if (n == "surface") {
    o.surface = flag;
  } else if (n == "wireframe") {
    o.wireframe = flag;
  } else if (n == "smooth") {
    o.smooth = flag;
  } else if (n == "depth_color") {
    o.depth_color = flag;
  } else if (n == "paths_depth_color") {
    o.paths_depth_color = flag;
  } else if (n == "tubes") {
    o.tubes = flag;
  } else if (n == "cut") {
    o.cut = x;
  } else if (n == "cut_shape") {
    if (!parse_cut_shape(text, o.cut_shape))
      throw ArgumentError(
          fmt::format("{}: expected ball, geodesic or slab, got '{}'", shown, text));
  } else if (n == "slice") {
    o.slice = flag;
  } else if (n == "marker") {
    o.marker = flag;
  } else if (n == "color_bar") {
    o.color_bar = flag;
  } else if (n == "xray") {
    o.xray = flag;
  } else if (n == "treadmill") {
    o.treadmill = flag;
  } else if (n == "keep_side") {
    o.keep_side = flag;
  } else if (n == "projection") {
    o.projection = parse_word(kProjectionNames, text, shown);
  } else if (n == "eye4") {
    o.eye4 = x;
  } else if (n == "distance") {
    o.distance = x;
  } else if (n == "fov") {
    o.fov = x;
  } else if (n == "opacity") {
    o.opacity = x;
  } else if (n == "title") {
    o.title = text;
  } else if (n == "face") {
    o.face = Index(x);
  } else if (n == "rotate4") {
    // The syntax now; whether the axes exist in the mesh's R^N when it is drawn.
    parsed([&] {
      Mat r = Mat::Identity(10, 10);
      apply_rotate4(r, text);
    });
    o.rotate4 = text;
  } else if (n == "alpha") {
    o.alpha = x;
  } else if (n == "turn") {
    parsed([&] { parse_turn(text); });
    o.turn = text;
  } else if (n == "background") {
    o.background = parsed([&] { return parse_background(text); });
  } else if (n == "transparent") {
    o.transparent = flag;
  } else if (n == "colormap") {
    o.colormap = parsed([&] { return parse_colormap(text); });
  } else if (n == "detail") {
    o.detail = x;
  }
}

Mat projective_frame(double alpha) {
  Mat r = Mat::Zero(4, 4);
  r(0, 0) = 1;
  r(1, 2) = 1;
  r(2, 1) = std::cos(alpha), r(2, 3) = std::sin(alpha);
  r(3, 1) = -std::sin(alpha), r(3, 3) = std::cos(alpha);
  return r;
}

void apply_look_frame(const PictureOptions& o, ViewFrame& f, const std::string& mesh_spec,
                      bool own_frame) {
  if (o.alpha) {
    std::error_code ec;
    const bool shape =
        mesh_spec.rfind("projective-plane", 0) == 0 && !std::filesystem::exists(mesh_spec, ec);
    if (!shape || f.dimension() != 4)
      throw ArgumentError(fmt::format(
          "alpha applies to the built-in projective-plane only, not to '{}'", mesh_spec));
    if (own_frame) throw ArgumentError("alpha and a frame both set the 4D view: give one");
    f.rotation = projective_frame(*o.alpha * M_PI / 180.0);
  }
  if (!o.rotate4.empty()) {
    if (f.dimension() < 4)
      throw ArgumentError(fmt::format(
          "rotate4: the mesh lives in R^{}; 4D rotations need R^4 or more", f.dimension()));
    apply_rotate4(f.rotation, o.rotate4);
  }
}

void apply_look_draw(const PictureOptions& o, DrawOptions& d) {
  d.background = o.transparent ? Rgba{0, 0, 0, 0} : o.background;
  d.colormap = o.colormap;
  d.xray = o.xray;
  d.detail_px = float(o.detail);
}

void check_picture_paths(const std::vector<Polyline>& paths, int n, const std::string& source) {
  for (const Polyline& p : paths)
    if (p.dimension != n)
      throw ArgumentError(
          fmt::format("{}: paths are in R^{} but the mesh lives in R^{}", source, p.dimension, n));
}

Picture make_picture(Renderer& r, const PictureOptions& o, const std::string& mesh_spec,
                     const ViewFrame* frame, Index frame_face) {
  if (!r.mesh()) throw ArgumentError("picture: no mesh to draw");
  const int n = r.mesh()->ambient_dimension();
  const Index simplices = r.mesh()->num_simplices();
  Picture p;
  p.width = o.width, p.height = o.height;
  SceneState& s = p.scene;
  DrawOptions& d = p.draw;
  ViewOptions& v = p.view;
  const bool whole = frame == nullptr;
  if (frame) {
    if (frame->dimension() != n)
      throw ArgumentError(fmt::format("frame is {}x{} but the mesh lives in R^{}",
                                      frame->dimension(), frame->dimension(), n));
    s.frame = *frame;
    s.face = frame_face;
    // A walker's frame may have its gaze pointing out of the object (the sign of a facet
    // normal is arbitrary); in R^3 look from outside, as the viewer does, unless asked not to.
    if (!o.keep_side && n == 3 && s.frame.rotation.row(2).dot(r.center() - s.frame.origin) < 0) {
      s.frame.rotation.row(1) *= -1;
      s.frame.rotation.row(2) *= -1;
    }
  } else {
    s.frame = ViewFrame::identity(n);
    s.frame.origin = r.center();
    d.near_radius = 0;  // no walker: a 3-manifold is shown whole
  }
  apply_look_frame(o, s.frame, mesh_spec, !whole);
  if (o.face >= 0) s.face = o.face;
  if (s.face >= simplices)
    throw ArgumentError(fmt::format("face {}: the mesh has {} simplices (0..{})", s.face, simplices,
                                    simplices - 1));

  v.projection = o.projection;
  v.eye4d = o.eye4;
  v.distance = o.distance.value_or(v.distance);
  v.fov_deg = o.fov;
  v.orientation = o.treadmill ? Orientation::kTreadmill : Orientation::kScreen;
  if (!o.turn.empty())
    v.turn = parse_turn(o.turn);
  else if (whole && r.mesh())  // default_turn(), unless that sees the object nearly edge-on
    v.turn = oblique_turn(*r.mesh(), s.frame, v, r.radius());

  d.shading = o.smooth ? Shading::kSmooth : Shading::kFlat;
  d.wireframe = o.wireframe;
  d.surface = o.surface;
  d.depth_color = o.depth_color.value_or(default_depth_color(n));
  d.paths_depth_color = o.paths_depth_color.value_or(d.depth_color && !o.surface);
  d.tubes = o.tubes;
  // No walker: the centre of the object is not an interest point.
  d.marker = o.marker.value_or(!whole);
  d.color_bar = o.color_bar;
  d.opacity = float(o.opacity);
  d.title = o.title;
  apply_look_draw(o, d);
  if (!o.distance) r.fit_view(s, v, d, p.width, p.height);
  return p;
}

PictureResult render_picture(const SimplicialComplex& mesh, const std::string& mesh_spec,
                             const PictureOptions& o, const ViewFrame* frame, Index frame_face,
                             const std::vector<Polyline>& paths, bool with_svg) {
  check_picture_paths(paths, mesh.ambient_dimension(), mesh_spec);
  Renderer r;
  r.set_mesh(mesh);
  if (!paths.empty()) r.set_paths(paths);
  Picture p = make_picture(r, o, mesh_spec, frame, frame_face);
  PictureResult out;
  if (o.cut || o.slice) {
    if (mesh.simplex_dimension() != 3)
      throw ArgumentError(fmt::format("{}: {}: only a 3-manifold (tetrahedra) can be {}", mesh_spec,
                                      o.slice ? "--slice" : "--cut",
                                      o.slice ? "sliced" : "cut open"));
    // Around the walker, or without one around the tetrahedron open_at() chooses.
    ViewFrame at = p.scene.frame;
    Index start = frame ? frame_face : -1;
    if (start < 0) {
      start = open_at(mesh, at, p.view);
      at.origin = tet_centre(mesh, start);
    }
    const CutSurface cut =
        o.slice ? slice(mesh, at) : cut_away(mesh, at, o.cut_shape, *o.cut * r.radius(), start);
    if (cut.surface.num_simplices() == 0)
      throw ArgumentError(fmt::format("{}: the slice misses the manifold", mesh_spec));
    Renderer c;
    c.set_mesh(cut.surface, {r.center(), r.radius()});
    if (!paths.empty()) c.set_paths(paths);
    p.scene.face = -1;  // the cut's triangles are not the manifold's simplices
    p.draw.near_radius = 0;
    // Without a walker the picture is of the cut: centred on it, fitted to it.
    if (!frame) p.scene.frame.origin = at.origin;
    if (!o.distance && !frame) {
      c.fit_view(p.scene, p.view, p.draw, p.width, p.height);
      centre_cut(cut.surface, p.scene, p.view, r.radius(), p.width, p.height);
    }
    out.image = render_cut_view(r, c, p.scene, p.view, p.draw, p.width, p.height);
    if (with_svg) out.svg = c.paths_svg(p.scene, p.view, p.draw, p.width, p.height);
    return out;
  }
  out.image = r.render_image(p.scene, p.view, p.draw, p.width, p.height);
  if (with_svg) out.svg = r.paths_svg(p.scene, p.view, p.draw, p.width, p.height);
  return out;
}

}  // namespace sw::render
