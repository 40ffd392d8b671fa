// The `_foresight` extension: maps, the sessions (search, follow, assist, team) and the CLI's
// commands, for the `foresight` package (python/foresight/__init__.py).
#include "bindings.hpp"

#include <cmath>
#include <stdexcept>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/core/map_validation.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/core/session_error.hpp"

namespace foresight::python {

py::array_t<double> points_array(const std::vector<Point2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(2)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    a(static_cast<py::ssize_t>(i), 0) = points[i].x_m;
    a(static_cast<py::ssize_t>(i), 1) = points[i].y_m;
  }
  return out;
}

py::array_t<double> vector_array(const double* data, std::size_t n) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  auto a = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) a(static_cast<py::ssize_t>(i)) = data[i];
  return out;
}

py::object node_or_none(NodeId id) { return id.valid() ? py::object(py::int_(id.value)) : py::object(py::none()); }

py::object point_or_none(const std::optional<Point2>& p) {
  return p ? py::object(py::make_tuple(p->x_m, p->y_m)) : py::object(py::none());
}

Point2 point_from(const py::handle& xy, const char* what) {
  const py::sequence s = py::reinterpret_borrow<py::sequence>(xy);
  if (!py::isinstance<py::sequence>(xy) || py::len(s) != 2)
    throw py::value_error(std::string(what) + " must be (x, y) in metres");
  return {s[0].cast<double>(), s[1].cast<double>()};
}

void bind_errors(py::module_& m) {
  static py::exception<BadInput> input_error(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "A missing or malformed file, or a bad field in one: the message names the file, the field and the "
      "problem (the CLI's exit code 2).";
  static py::exception<SessionError> session_error(m, "SessionError", PyExc_ValueError);
  session_error.doc() =
      "A session refused an observation (a NaN or infinite pose, time running backwards, a person outside the "
      "map) or options; the message names the field and the value.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SessionError& e) {
      PyErr_SetString(session_error.ptr(), e.what());
    } catch (const ArtifactError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const QTableFileError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const MapInvariantError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const py::cast_error& e) {
      // A value of the wrong type (a string where a number goes): Python's TypeError, not RuntimeError.
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });
}

}  // namespace foresight::python

PYBIND11_MODULE(_foresight, m) {
  using namespace foresight::python;
  m.doc() =
      "foresight's compiled core: maps, the search, follow and assist sessions, and the CLI's commands. "
      "Import the `foresight` package, not this module.";
  m.attr("__version__") = FORESIGHT_VERSION;
  bind_errors(m);
  bind_map(m);
  bind_observation_and_decision(m);
  bind_sessions(m);
  bind_team(m);
  bind_cli(m);
}
