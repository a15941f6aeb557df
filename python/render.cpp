// spacewalk.render: headless images through EGL (the renderer of `spacewalk render`).
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/walk/trace.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <optional>
#include <string>

#ifdef SPACEWALK_HAVE_GUI
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/picture.hpp>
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

py::array image_array(const render::Image& img);

// A keyword's value as the kind of value its picture option takes (numpy scalars included).
render::OptionValue option_value(const render::PictureOption& opt, const py::handle& v) {
  const bool is_bool = py::isinstance<py::bool_>(v) ||
                       py::str(py::type::of(v).attr("__name__")).cast<std::string>() == "bool_";
  switch (opt.kind) {
    case render::OptionKind::kFlag:
      if (!is_bool) break;
      return PyObject_IsTrue(v.ptr()) == 1;
    case render::OptionKind::kInteger:
    case render::OptionKind::kNumber:
      if (is_bool || !PyNumber_Check(v.ptr()) || py::isinstance<py::str>(v)) break;
      return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
    case render::OptionKind::kText:
      if (!py::isinstance<py::str>(v)) break;
      return v.cast<std::string>();
  }
  const char* want = opt.kind == render::OptionKind::kFlag   ? "True or False"
                     : opt.kind == render::OptionKind::kText ? "a string"
                                                             : "a number";
  throw py::value_error(
      fmt::format("{}: expected {}, got {}", opt.name, want, std::string(py::repr(v))));
}

py::array render_image(const MeshPtr& mesh, const py::object& frame, const py::object& paths,
                       const py::object& size, Index face, const py::kwargs& kwargs) {
  const SimplicialComplex& c = mesh->complex;
  const int n = c.ambient_dimension();
  // Every option goes through the library's table and checks, as `spacewalk render` does.
  render::PictureOptions o;
  const auto wh = arg_as<std::pair<long long, long long>>(size, "size", "(width, height)");
  render::set_picture_option(o, "size", fmt::format("{}x{}", wh.first, wh.second), "size");
  if (face != -1) render::set_picture_option(o, "face", double(face), "face");
  for (const auto& kv : kwargs) {
    const std::string name = py::str(kv.first);
    const render::PictureOption* opt = render::find_picture_option(name);
    if (!opt) render::set_picture_option(o, name, false, name);  // refused, naming the known
    render::set_picture_option(o, name, option_value(*opt, kv.second), name);
  }
  std::vector<render::Polyline> lines;
  if (!paths.is_none()) collect_paths(paths, n, lines);
  std::optional<ViewFrame> f;
  if (!frame.is_none()) f = arg_as<ViewFrame>(frame, "frame", "a spacewalk.Frame");
  render::Image img;
  {
    py::gil_scoped_release nogil;
    auto ctx = render::make_headless_context();
    img = render::render_picture(c, c.name(), o, f ? &*f : nullptr, -1, lines).image;
  }
  return image_array(img);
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

py::array image_array(const render::Image& img) {
  py::array_t<std::uint8_t> a({py::ssize_t(img.height), py::ssize_t(img.width), py::ssize_t(4)});
  std::copy(img.rgba.begin(), img.rgba.end(), a.mutable_data());
  return a;
}

py::array read_png(const py::object& path_obj) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_obj));
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    raise_os_error(PyExc_FileNotFoundError, ENOENT, "No such file", path);
  render::Image img;
  {
    py::gil_scoped_release nogil;
    img = render::read_png(path);
  }
  return image_array(img);
}

#endif

// render()'s docstring: the options of the library's table, each with its help.
std::string render_doc() {
  std::string doc = R"doc(
Render a mesh headless (EGL, no X needed) as an (h, w, 4) uint8 RGBA array, row 0 at the top:
the same picture as `spacewalk render` with the same options (render/picture.hpp).

frame: a Frame (Trace.frame, Walker.frame; default: the whole object seen from its centre);
paths: a Trace, a Family, an (n, N) array or a list of these; size: (width, height); face:
simplex to highlight. A wrong option or value raises ValueError; RuntimeError when no EGL
context can be made.

Options (keyword: what it does; the flags of `spacewalk render`):
)doc";
#ifdef SPACEWALK_HAVE_GUI
  for (const render::PictureOption& o : render::picture_options()) {
    if (std::string_view(o.name) == "size" || std::string_view(o.name) == "face") continue;
    std::string flags;
    for (const char* f : {o.flag, o.off_flag})
      if (f) flags += fmt::format("{}{}", flags.empty() ? "" : ", ", f);
    doc += fmt::format("  {}: {} ({})\n", o.name, o.help, flags);
  }
#else
  doc += "  (this spacewalk was built without the renderer)\n";
#endif
  return doc;
}

}  // namespace

void bind_render(py::module_& m) {
  static const std::string doc = render_doc();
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
#ifdef SPACEWALK_HAVE_GUI
      py::arg("size") = py::make_tuple(render::kPictureWidth, render::kPictureHeight),
#else
      py::arg("size") = py::make_tuple(1024, 768),
#endif
      py::arg("face") = -1, doc.c_str());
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
  m.def(
      "read_png",
      [](const py::object& path) -> py::array {
#ifdef SPACEWALK_HAVE_GUI
        return read_png(path);
#else
        throw py::value_error("read_png: this spacewalk was built without the renderer");
#endif
      },
      py::arg("path"),
      "Read a PNG (an image `spacewalk render` wrote) as an (h, w, 4) uint8 RGBA array, row 0 at "
      "the top. Raises FileNotFoundError, or OSError when it is not an image.");
}

}  // namespace sw::py_bind
