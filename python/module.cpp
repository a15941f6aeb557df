// The Python module `spacewalk`: meshes, straightest geodesics, the interactive walker and
// headless rendering, with NumPy arrays in and out (docs/python.md).
#include "module.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/version.hpp>
#include <spacewalk/walk/budget.hpp>
#include <spacewalk/walk/cancel.hpp>

namespace sw::py_bind {

namespace {

// Typed library errors as Python exceptions; ParseError keeps its file and line.
void register_errors(py::module_& m) {
  static py::exception<ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  parse_error.doc() =
      "A file that cannot be read as a mesh: str(e) is 'file:line: problem'; e.file, e.line "
      "(0 = unknown) and e.message hold the parts. A subclass of ValueError.";
  static py::exception<walk::BudgetError> budget_error(m, "BudgetError", PyExc_ValueError);
  budget_error.doc() =
      "A walk refused before walking because its estimated crossings are over the crossing "
      "budget (max_crossings=): str(e) is the line the command line prints; e.estimate and "
      "e.max_crossings hold the numbers. A subclass of ValueError.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const walk::BudgetError& e) {
      py::object err = py::reinterpret_borrow<py::object>(budget_error)(e.what());
      err.attr("estimate") = e.estimate();
      err.attr("max_crossings") = e.budget();
      PyErr_SetObject(budget_error.ptr(), err.ptr());
    } catch (const walk::Cancelled&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const ParseError& e) {
      py::object err = py::reinterpret_borrow<py::object>(parse_error)(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("message") = e.message();
      PyErr_SetObject(parse_error.ptr(), err.ptr());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const ArgumentError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const MeshError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace

}  // namespace sw::py_bind

PYBIND11_MODULE(spacewalk, m) {
  m.doc() =
      "Walk curves, surfaces and 3-manifolds in R^N (after Hanson & Ma, \"Space Walking\").\n\n"
      "load() a file or built-in shape (or build a Mesh from NumPy arrays), then trace()\n"
      "straightest geodesics, family() fans and parallel families, drive a Walker step by\n"
      "step (curves, surfaces and 3-manifolds alike), and render() headless images (EGL) as\n"
      "(h, w, 4) uint8 arrays. Every walk is held to a crossing budget (max_crossings=,\n"
      "BudgetError) and stops on Ctrl-C.";
  m.attr("__version__") = sw::kVersion;
  sw::py_bind::register_errors(m);
  sw::py_bind::bind_mesh(m);
  sw::py_bind::bind_walk(m);
  sw::py_bind::bind_render(m);
}
