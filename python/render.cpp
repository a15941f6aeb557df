// spacewalk.render: headless images through EGL (the renderer of `spacewalk render`).
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <string>

#ifdef SPACEWALK_HAVE_GUI
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/render/scene_io.hpp>
#endif

namespace sw::py_bind {

namespace {

#ifdef SPACEWALK_HAVE_GUI

// Paths to draw: a Trace, a Family, an (n, N) array, or a list of any of these.
void collect_paths(const py::handle& o, int n, std::vector<render::Polyline>& out) {
  auto add = [&](const double* data, size_t points, int dim) {
    if (dim != n)
      throw py::value_error(
          fmt::format("paths: a path in R^{} but the mesh lives in R^{}", dim, n));
    render::Polyline p;
    p.dimension = dim;
    p.points.assign(data, data + points * size_t(dim));
    p.color = render::family_color(out.size());
    out.push_back(std::move(p));
  };
  if (py::isinstance<walk::TraceResult>(o)) {
    const auto& r = o.cast<const walk::TraceResult&>();
    add(r.path.points.data(), r.path.size(), r.dimension);
  } else if (py::isinstance<walk::FamilyResult>(o)) {
    for (const auto& r : o.cast<const walk::FamilyResult&>().paths)
      add(r.path.points.data(), r.path.size(), r.dimension);
  } else if (py::isinstance<py::array>(o)) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
    if (!a || a.ndim() != 2) throw py::value_error("paths: an array path must be (n, N)");
    add(a.data(), size_t(a.shape(0)), int(a.shape(1)));
  } else if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    for (const auto& x : o) collect_paths(x, n, out);
  } else {
    throw py::value_error("paths: expected a Trace, a Family, an (n, N) array, or a list of these");
  }
}

template <typename T>
T take(py::dict& opts, const char* key, T fallback) {
  if (!opts.contains(key)) return fallback;
  T v = arg_as<T>(opts[key], key, "a value of the documented type");
  PyDict_DelItemString(opts.ptr(), key);
  return v;
}

py::array render_image(const MeshPtr& mesh, const py::object& frame, const py::object& paths,
                       const py::object& size, Index face, const py::kwargs& kwargs) {
  const auto wh = arg_as<std::pair<int, int>>(size, "size", "(width, height)");
  const int w = wh.first, h = wh.second;
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    throw py::value_error(fmt::format("size: ({}, {}) outside 1..16384", w, h));
  const SimplicialComplex& c = mesh->complex;
  const int n = c.ambient_dimension();

  py::dict opts = kwargs;  // every option is taken from it; what is left is unknown
  render::DrawOptions d;
  render::ViewOptions v;
  d.surface = take(opts, "surface", true);
  d.wireframe = take(opts, "wireframe", false);
  d.shading = take(opts, "smooth", false) ? render::Shading::kSmooth : render::Shading::kFlat;
  d.depth_color = take(opts, "depth_color", false);
  d.paths_depth_color = take(opts, "paths_depth_color", d.depth_color && !d.surface);
  d.tubes = take(opts, "tubes", false);
  d.marker = take(opts, "marker", !frame.is_none());
  d.color_bar = take(opts, "color_bar", true);
  d.opacity = take(opts, "opacity", 1.0f);
  d.title = take(opts, "title", std::string());
  const bool keep_side = take(opts, "keep_side", false);
  const std::string projection = take(opts, "projection", std::string("perspective"));
  if (projection != "perspective" && projection != "orthographic")
    throw py::value_error("projection: 'perspective' or 'orthographic'");
  v.projection = projection == "orthographic" ? render::Projection4D::kOrthographic
                                              : render::Projection4D::kPerspective;
  v.eye4d = take(opts, "eye4", v.eye4d);
  const bool fit = !opts.contains("distance");  // as `spacewalk render` without --distance
  v.distance = take(opts, "distance", v.distance);
  v.fov_deg = take(opts, "fov", v.fov_deg);
  v.orientation = take(opts, "treadmill", false) ? render::Orientation::kTreadmill
                                                 : render::Orientation::kScreen;
  if (!(d.opacity >= 0 && d.opacity <= 1)) throw py::value_error("opacity: in 0..1");
  if (!(v.fov_deg >= 1 && v.fov_deg <= 170)) throw py::value_error("fov: in 1..170 degrees");
  if (!(v.eye4d >= 0.05) || !(v.distance >= 0.01))
    throw py::value_error("eye4 >= 0.05 and distance >= 0.01 (object radii)");
  if (!opts.empty()) {
    std::string names;
    for (const auto& kv : opts)
      names += (names.empty() ? "" : ", ") + py::str(kv.first).cast<std::string>();
    throw py::value_error(fmt::format(
        "render: unknown option(s) {} (known: surface, wireframe, smooth, depth_color, "
        "paths_depth_color, tubes, marker, color_bar, opacity, title, keep_side, projection, "
        "eye4, distance, fov, treadmill)",
        names));
  }
  std::vector<render::Polyline> lines;
  if (!paths.is_none()) collect_paths(paths, n, lines);

  render::SceneState s;
  if (!frame.is_none()) {
    s.frame = arg_as<ViewFrame>(frame, "frame", "a spacewalk.Frame");
    if (s.frame.dimension() != n)
      throw py::value_error(fmt::format("frame is {}x{} but the mesh lives in R^{}",
                                        s.frame.dimension(), s.frame.dimension(), n));
  }
  render::Image img;
  {
    py::gil_scoped_release nogil;
    auto ctx = render::make_headless_context();
    render::Renderer r;
    r.set_mesh(c);
    if (frame.is_none()) {
      s.frame = ViewFrame::identity(n);
      s.frame.origin = r.center();
      d.near_radius = 0;  // no walker: a 3-manifold is shown whole
    } else if (!keep_side && n == 3 &&
               s.frame.rotation.row(2).dot(r.center() - s.frame.origin) < 0) {
      // As `spacewalk render`: in R^3 look at the object from outside.
      s.frame.rotation.row(1) *= -1;
      s.frame.rotation.row(2) *= -1;
    }
    s.face = face;
    if (!lines.empty()) r.set_paths(lines);
    if (fit) r.fit_view(s, v, d, w, h);  // the whole object, clear of the colour bar and title
    img = r.render_image(s, v, d, w, h);
  }
  py::array_t<std::uint8_t> a({py::ssize_t(img.height), py::ssize_t(img.width), py::ssize_t(4)});
  std::copy(img.rgba.begin(), img.rgba.end(), a.mutable_data());
  return a;
}

void write_png(const py::object& path_obj, const py::array& image, bool force) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_obj));
  const auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(image);
  if (!a || a.ndim() != 3 || a.shape(2) != 4 || a.dtype().kind() != 'u')
    throw py::value_error("image: expected an (h, w, 4) uint8 array (what render() returns)");
  std::error_code ec;
  if (!force && std::filesystem::exists(path, ec))
    raise_os_error(PyExc_FileExistsError, EEXIST, "File exists (use force=True to overwrite)",
                   path);
  render::Image img(int(a.shape(1)), int(a.shape(0)));
  std::copy(a.data(), a.data() + a.size(), img.rgba.begin());
  py::gil_scoped_release nogil;
  render::write_png(path, img, force);
}

#endif

}  // namespace

void bind_render(py::module_& m) {
  m.def(
      "render",
      [](const MeshPtr& mesh, const py::object& frame, const py::object& paths,
         const py::object& size, Index face, const py::kwargs& kwargs) -> py::array {
#ifdef SPACEWALK_HAVE_GUI
        return render_image(mesh, frame, paths, size, face, kwargs);
#else
        throw py::value_error(
            "render: this spacewalk was built without the renderer (SPACEWALK_BUILD_GUI=OFF)");
#endif
      },
      py::arg("mesh"), py::arg("frame") = py::none(), py::arg("paths") = py::none(),
      py::arg("size") = py::make_tuple(1024, 768), py::arg("face") = -1, R"doc(
Render a mesh headless (EGL, no X needed) as an (h, w, 4) uint8 RGBA array, row 0 at the top.

frame: a Frame (Trace.frame, Walker.frame; default: the identity frame centred on the
object, no marker); paths: a Trace, a Family, an (n, N) array or a list of these; size:
(width, height); face: simplex to highlight. Options (as `spacewalk render`): surface=True,
wireframe, smooth, depth_color (4D depth w: blue near → red far, with a colour bar),
paths_depth_color, tubes, marker, color_bar=True, opacity=1, title, keep_side, projection
('perspective' | 'orthographic'), eye4=4, distance=2.8, fov=40, treadmill. An unknown option
raises ValueError; RuntimeError when no EGL context can be made.)doc");
  m.def(
      "write_png",
      [](const py::object& path, const py::array& image, bool force) {
#ifdef SPACEWALK_HAVE_GUI
        write_png(path, image, force);
#else
        throw py::value_error("write_png: this spacewalk was built without the renderer");
#endif
      },
      py::arg("path"), py::arg("image"), py::arg("force") = false,
      "Write an (h, w, 4) uint8 image (render()'s result) as PNG, through a temporary file in "
      "the same folder. Raises FileExistsError when the file exists and not force.");
}

}  // namespace sw::py_bind
