#pragma once
// Shared by the translation units of the Python module: the Mesh object and array helpers.
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

namespace sw::py_bind {

namespace py = pybind11;

/// A complex and what walking it needs: the library's Walkable (its walking data built on
/// first use), naming options the Python way in its messages.
struct Mesh {
  explicit Mesh(SimplicialComplex c, const std::string& source = {});
  std::shared_ptr<const walk::Walkable> walkable;
  const SimplicialComplex& complex;  ///< walkable->mesh()
};

using MeshPtr = std::shared_ptr<Mesh>;

/// A read-only NumPy view of `rows`×`cols` values at `data`, kept alive by `owner`.
template <typename T>
py::array readonly_view(const T* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  py::array_t<T> a({rows, cols}, {py::ssize_t(sizeof(T)) * cols, py::ssize_t(sizeof(T))},
                   const_cast<T*>(data), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// `o` as a T, or ValueError "name: expected what" (instead of pybind11's cast error).
template <typename T>
T arg_as(const py::handle& o, const char* name, const char* what) {
  try {
    return o.cast<T>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": expected " + what + ", got " +
                          std::string(py::repr(o)));
  }
}

/// A fresh (copied) 1-D float64 array of a vector.
py::array_t<double> vec_array(const Eigen::Ref<const Vec>& v);
/// A fresh (copied) 2-D float64 array of a matrix.
py::array_t<double> mat_array(const Mat& m);
/// A float64 vector from any 1-D sequence of numbers. \throw ValueError (name in the message)
Vec to_vec(const py::handle& o, const char* name);

/// Raise OSError subclass `type` (errno, message, path), as Python's own file errors do.
[[noreturn]] void raise_os_error(PyObject* type, int err, const char* message,
                                 const std::string& path);

/// A Python view frame: rotation (N×N rows x, y, z, w…) and origin.
py::object frame_object(const ViewFrame& f);

/// The Python spelling of an option word: "start-point" is point=, others with '_' for '-'.
std::string python_spelling(std::string_view word);

void bind_mesh(py::module_& m);
void bind_walk(py::module_& m);
void bind_render(py::module_& m);

}  // namespace sw::py_bind
