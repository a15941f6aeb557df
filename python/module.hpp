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
  /// \param c       the complex; moved into the Walkable
  /// \param source  the file or spec it came from (default: c.name())
  explicit Mesh(SimplicialComplex c, const std::string& source = {});
  std::shared_ptr<const walk::Walkable>
      walkable;                      ///< shared with the walkers made from it, which keep it alive
  const SimplicialComplex& complex;  ///< walkable->mesh()
};

/// How Python holds a Mesh (walkers and arrays keep it alive).
using MeshPtr = std::shared_ptr<Mesh>;

/// A read-only NumPy view of `rows`×`cols` values at `data`, kept alive by `owner`.
/// \param data   the first value, row-major
/// \param rows   number of rows
/// \param cols   number of columns
/// \param owner  the Python object that keeps `data` alive
/// \return the array (not writeable)
template <typename T>
py::array readonly_view(const T* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  py::array_t<T> a({rows, cols}, {py::ssize_t(sizeof(T)) * cols, py::ssize_t(sizeof(T))},
                   const_cast<T*>(data), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// `o` as a T, or ValueError "name: expected what" (instead of pybind11's cast error).
/// \param o     the argument
/// \param name  the argument's name in the message
/// \param what  what it should be, in the message
/// \return the converted value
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
/// \param v  the vector
/// \return its copy, shape (n,)
py::array_t<double> vec_array(const Eigen::Ref<const Vec>& v);
/// A fresh (copied) 2-D float64 array of a matrix.
/// \param m  the matrix
/// \return its copy, shape (rows, cols)
py::array_t<double> mat_array(const Mat& m);
/// A float64 vector from any 1-D sequence of numbers. \throw ValueError (name in the message)
/// \param o     the sequence
/// \param name  the argument's name in the message
/// \return its numbers
Vec to_vec(const py::handle& o, const char* name);

/// Raise OSError subclass `type` (errno, message, path), as Python's own file errors do.
/// \param type     the exception type (PyExc_FileNotFoundError, …)
/// \param err      the errno value
/// \param message  the strerror text
/// \param path     the file
[[noreturn]] void raise_os_error(PyObject* type, int err, const char* message,
                                 const std::string& path);

/// A Python view frame: rotation (N×N rows x, y, z, w…) and origin.
/// \param f  the view frame
/// \return the Python ViewFrame object (a copy)
py::object frame_object(const ViewFrame& f);

/// The Python spelling of an option word: "start-point" is point=, others with '_' for '-'.
/// \param word  an option's word (walk/walkable.hpp's Spelling)
/// \return its keyword argument's name
std::string python_spelling(std::string_view word);

/// Add Frame, Mesh, load() and shapes() to the module.
/// \param m  the module
void bind_mesh(py::module_& m);
/// Add Trace, Family, Walker and WalkerState, and the walking methods of Mesh, to the module.
/// \param m  the module
void bind_walk(py::module_& m);
/// Add render() and write_png() (headless rendering) to the module.
/// \param m  the module
void bind_render(py::module_& m);

}  // namespace sw::py_bind
