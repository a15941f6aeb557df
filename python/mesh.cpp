// spacewalk.load / Mesh / shapes / Frame.
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/io/info_json.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/shapes/shapes_json.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>

namespace sw::py_bind {

std::string python_spelling(std::string_view word) {
  if (word == "start-point") return "point";
  std::string s(word);
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

Mesh::Mesh(SimplicialComplex c, const std::string& source)
    : walkable(std::make_shared<const walk::Walkable>(std::move(c), source, python_spelling)),
      complex(walkable->mesh()) {}

py::array_t<double> vec_array(const Eigen::Ref<const Vec>& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> mat_array(const Mat& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

Vec to_vec(const py::handle& o, const char* name) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1)
    throw py::value_error(fmt::format("{}: expected a 1-D sequence of numbers", name));
  Vec v(a.size());
  std::copy(a.data(), a.data() + a.size(), v.data());
  if (!v.allFinite()) throw py::value_error(fmt::format("{}: values must be finite", name));
  return v;
}

void raise_os_error(PyObject* type, int err, const char* message, const std::string& path) {
  PyErr_SetObject(type, py::make_tuple(err, message, path).ptr());
  throw py::error_already_set();
}

py::object frame_object(const ViewFrame& f) {
  return py::cast(f);
}

namespace {

// weld: None / False = off, True = the default tolerance, a number > 0 = that distance.
BuildOptions weld_options(const py::object& weld) {
  BuildOptions b;
  if (weld.is_none()) return b;
  if (py::isinstance<py::bool_>(weld)) {
    b.weld = weld.cast<bool>();
    return b;
  }
  const double t = arg_as<double>(weld, "weld", "None, a bool or a number");
  if (!(t > 0) || !std::isfinite(t))
    throw py::value_error("weld: a tolerance must be a finite number > 0 (or True / None)");
  b.weld = true;
  b.weld_tolerance = t;
  return b;
}

MeshPtr load(const py::object& spec_or_path, const py::object& weld, bool homogeneous) {
  const std::string spec = py::str(py::module_::import("os").attr("fspath")(spec_or_path));
  OpenOptions oo;
  oo.read.homogeneous_4off = homogeneous;
  oo.build = weld_options(weld);
  // A name with a folder in it is a path (a field: spec names its file after the colon):
  // say so the way Python does for a missing file.
  std::error_code ec;
  if (spec.rfind("field:", 0) != 0 && spec.find('/') != std::string::npos &&
      !std::filesystem::exists(spec, ec))
    raise_os_error(PyExc_FileNotFoundError, ENOENT, "No such file", spec);
  if (std::filesystem::is_directory(spec, ec) && !shapes::is_shape_spec(spec))
    raise_os_error(PyExc_IsADirectoryError, EISDIR, "Is a directory, not a mesh file", spec);
  SimplicialComplex c;
  {
    py::gil_scoped_release nogil;
    c = open_mesh(spec, oo);
  }
  return std::make_shared<Mesh>(std::move(c), spec);
}

MeshPtr from_arrays(const py::object& vertices_obj, const py::object& simplices_obj,
                    const std::string& name, const py::object& weld) {
  const py::object asarray = py::module_::import("numpy").attr("asarray");
  const py::array vertices = asarray(vertices_obj);
  const py::array simplices = asarray(simplices_obj);
  if (vertices.ndim() != 2 || vertices.shape(1) < 1)
    throw py::value_error("vertices: expected a float array of shape (V, N), N >= 1");
  if (simplices.ndim() != 2 || simplices.shape(1) < 2 || simplices.shape(1) > 4)
    throw py::value_error(
        "simplices: expected an integer array of shape (F, K+1) with K = 1, 2 or 3");
  const char kind = simplices.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::value_error(fmt::format("simplices: expected integers, got dtype {}",
                                      std::string(py::str(simplices.dtype()))));
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vertices);
  const auto s =
      py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(simplices);
  if (!v || !s) throw py::value_error("vertices / simplices: not convertible to arrays");
  MeshData d;
  d.N = int(v.shape(1));
  d.K = int(s.shape(1)) - 1;
  d.name = name;
  const py::ssize_t nv = v.shape(0);
  d.positions.assign(v.data(), v.data() + v.size());
  for (size_t i = 0; i < d.positions.size(); ++i)
    if (!std::isfinite(d.positions[i]))
      throw py::value_error(
          fmt::format("vertices[{}, {}]: not a finite number", i / size_t(d.N), i % size_t(d.N)));
  d.simplices.resize(size_t(s.size()));
  for (py::ssize_t i = 0; i < s.size(); ++i) {
    const long long x = s.data()[i];
    if (x < 0 || x >= nv)
      throw py::value_error(fmt::format("simplices[{}, {}] = {}: not a vertex index in 0..{}",
                                        i / (d.K + 1), i % (d.K + 1), x, nv - 1));
    d.simplices[size_t(i)] = Index(x);
  }
  return std::make_shared<Mesh>(SimplicialComplex::build(std::move(d), weld_options(weld)), name);
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

void save(const Mesh& m, const py::object& path_obj, bool force, const std::string& format) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_obj));
  std::error_code ec;
  if (!force && std::filesystem::exists(path, ec))
    raise_os_error(PyExc_FileExistsError, EEXIST, "File exists (use force=True to overwrite)",
                   path);
  io::WriteOptions w;
  w.force = force;
  w.format = format.empty() ? io::Format::kAuto : io::parse_format(format);
  io::write_mesh(m.complex.to_data(), path, w);
}

py::object shapes_list() {
  return json_loads(shapes::shapes_to_json().dump());
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<ViewFrame>(m, "Frame", R"doc(
A view frame: an orthonormal N×N rotation whose rows are the screen axes x, y, the gaze z
and the further axes w, …, and the origin (the interest point P) in R^N. Drawing the mesh
through it shows R (v − P).)doc")
      .def(py::init([](const py::object& rotation, const py::object& origin) {
             const auto r =
                 py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(rotation);
             if (!r || r.ndim() != 2 || r.shape(0) != r.shape(1) || r.shape(0) < 1)
               throw py::value_error("rotation: expected a square (N, N) array");
             const Vec o = to_vec(origin, "origin");
             if (o.size() != r.shape(0))
               throw py::value_error(fmt::format("origin has {} coordinates, rotation is {}x{}",
                                                 o.size(), r.shape(0), r.shape(0)));
             ViewFrame f;
             f.rotation = Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(
                 r.data(), r.shape(0), r.shape(1));
             if (!f.rotation.allFinite() ||
                 (f.rotation * f.rotation.transpose() - Mat::Identity(o.size(), o.size()))
                         .cwiseAbs()
                         .maxCoeff() > 1e-6)
               throw py::value_error("rotation: not orthonormal (R Rᵀ ≠ I)");
             f.origin = o;
             return f;
           }),
           py::arg("rotation"), py::arg("origin"))
      .def_static(
          "identity", [](int n) { return ViewFrame::identity(n); }, py::arg("n"),
          "The identity frame of R^n, origin 0.")
      .def_property_readonly(
          "rotation", [](const ViewFrame& f) { return mat_array(f.rotation); },
          "(N, N) float64 copy: rows x, y, z (gaze), w, …")
      .def_property_readonly(
          "origin", [](const ViewFrame& f) { return vec_array(f.origin); }, "(N,) float64 copy")
      .def_property_readonly("dimension", &ViewFrame::dimension)
      .def("__repr__",
           [](const ViewFrame& f) { return fmt::format("<spacewalk.Frame R^{}>", f.dimension()); });

  py::class_<Mesh, MeshPtr>(m, "Mesh", R"doc(
A simplicial complex: K-simplices (K = 1 curve, 2 surface, 3 3-manifold) with vertices in R^N.

Mesh(vertices, simplices, name="", weld=None) builds one from arrays: vertices float (V, N),
simplices integer (F, K+1). load() reads a file or a built-in shape.)doc")
      .def(py::init(&from_arrays), py::arg("vertices"), py::arg("simplices"), py::arg("name") = "",
           py::arg("weld") = py::none())
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const auto& c = self.cast<const Mesh&>().complex;
            return readonly_view(c.positions().data(), c.num_vertices(), c.ambient_dimension(),
                                 self);
          },
          "(V, N) float64, a read-only view of the mesh's own storage (no copy).")
      .def_property_readonly(
          "simplices",
          [](py::object self) {
            const auto& c = self.cast<const Mesh&>().complex;
            return readonly_view(c.simplices().data(), c.num_simplices(), c.verts_per_simplex(),
                                 self);
          },
          "(F, K+1) int32, a read-only view of the mesh's own storage (no copy). Polygons of "
          "files are fan-triangulated; start points refer to these simplex numbers.")
      .def_property_readonly(
          "dimension", [](const Mesh& m) { return m.complex.ambient_dimension(); },
          "N, the ambient dimension")
      .def_property_readonly(
          "simplex_dimension", [](const Mesh& m) { return m.complex.simplex_dimension(); },
          "K: 1 curve, 2 surface, 3 3-manifold")
      .def_property_readonly("num_vertices", [](const Mesh& m) { return m.complex.num_vertices(); })
      .def_property_readonly("num_simplices",
                             [](const Mesh& m) { return m.complex.num_simplices(); })
      .def_property_readonly("name", [](const Mesh& m) { return m.complex.name(); })
      .def(
          "info",
          [](const Mesh& m) {
            std::string text;
            {
              py::gil_scoped_release nogil;
              text = io::info_to_json(m.complex).dump();
            }
            return json_loads(text);
          },
          "Topology and metric summary: the dict `spacewalk info --json` prints (genus, "
          "euler_characteristic, orientable, boundary, Gauss–Bonnet, bbox, …; keys in the "
          "README).")
      .def("save", &save, py::arg("path"), py::arg("force") = false, py::arg("format") = "",
           R"doc(
Write the mesh. The format comes from the extension (.off .obj .ply .vect .mesh .swc .stl .vtk)
unless `format` names one (off, noff, obj, ply, ply-ascii, ply-binary, vect, medit, swc, stl,
stl-ascii, stl-binary, vtk, vtk-binary).
Raises FileExistsError when the file exists and not force; OSError when writing fails or
the format cannot hold the mesh.)doc")
      .def("__repr__", [](const Mesh& m) {
        return fmt::format("<spacewalk.Mesh '{}': {} {}-simplices, {} vertices in R^{}>",
                           m.complex.name(), m.complex.num_simplices(),
                           m.complex.simplex_dimension(), m.complex.num_vertices(),
                           m.complex.ambient_dimension());
      });

  m.def("load", &load, py::arg("spec_or_path"), py::arg("weld") = py::none(),
        py::arg("homogeneous") = false, R"doc(
Open a mesh file or a built-in shape: a path when such a file exists, else a shape spec
`NAME` or `NAME:key=value,...` (see shapes()), e.g. load("torus:R=2,r=0.5,res=64x32").

weld: None/False (default) keeps the vertices; True merges coincident ones (1e-9 × bbox
diagonal); a number > 0 merges vertices closer than that. homogeneous: 4OFF files divide by
the 4th coordinate.
Raises ParseError (file:line: problem) for a malformed file, FileNotFoundError for a missing
path, ValueError for an unknown shape or bad parameter.)doc");
  m.def("shapes", &shapes_list,
        "The built-in shapes as a list of dicts (the output of `spacewalk shapes --json`): "
        "name, description, dimension, simplex_dimension, closed, euler_characteristic, "
        "orientable, params [{name, default, doc}].");
}

}  // namespace sw::py_bind
