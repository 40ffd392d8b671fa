#pragma once
// Pieces shared by the binding files of the `_foresight` extension module
// (python/foresight/__init__.py is the package in front of it).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::python {

namespace py = pybind11;

// A compiled map as Python holds it: shared by every session made from it,
// so a session keeps its map alive however the Python objects are dropped.
struct Map {
  std::shared_ptr<const CompiledMap> map;
  std::string path;  // the artifact it was loaded from
};
using MapHandle = std::shared_ptr<Map>;  // pybind11 holders hold non-const objects

// A bad file or field, raised to Python as foresight.InputError.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Copies into NumPy arrays that Python owns (no view into C++ memory that
// the next step could change or free).
py::array_t<double> points_array(const std::vector<Point2>& points);
py::array_t<double> vector_array(const double* data, std::size_t n);
py::object node_or_none(NodeId id);
py::object point_or_none(const std::optional<Point2>& p);
Point2 point_from(const py::handle& xy, const char* what);

void bind_errors(py::module_& m);
void bind_map(py::module_& m);
void bind_observation_and_decision(py::module_& m);
void bind_sessions(py::module_& m);
void bind_team(py::module_& m);
void bind_cli(py::module_& m);

}  // namespace foresight::python
