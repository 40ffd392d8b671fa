// foresight.Observation and foresight.Decision: the one report and the one
// answer of every session (docs/api.md).
#include <cmath>

#include "bindings.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/observation.hpp"

namespace foresight::python {
namespace {

RobotPose pose_from(const py::handle& pose) {
  if (!py::isinstance<py::sequence>(pose) || py::len(pose) != 3)
    throw py::value_error("pose must be (x, y, yaw): metres and radians in the map frame");
  const py::sequence s = py::reinterpret_borrow<py::sequence>(pose);
  return {s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>()};
}

std::optional<Point2> person_from(const py::handle& person) {
  if (person.is_none()) return std::nullopt;
  return point_from(person, "person");
}

std::optional<std::vector<NodeId>> nodes_from(const py::handle& nodes) {
  if (nodes.is_none()) return std::nullopt;
  std::vector<NodeId> out;
  for (const py::handle& k : py::iter(nodes)) {
    const long long v = k.cast<long long>();
    // Out-of-range ids become an invalid id, which the session refuses (SessionError).
    out.emplace_back(v >= 0 && v <= std::numeric_limits<std::int32_t>::max() ? static_cast<std::int32_t>(v) : -1);
  }
  return out;
}

py::object nodes_or_none(const std::optional<std::vector<NodeId>>& nodes) {
  if (!nodes) return py::none();
  py::list out;
  for (NodeId k : *nodes) out.append(k.value);
  return out;
}

}  // namespace

void bind_observation_and_decision(py::module_& m) {
  py::class_<Observation>(m, "Observation",
                          "What the robot reports to a session once per step (docs/api.md): its pose, the time "
                          "since the session started, whether the last step was spent turning 360° in place, "
                          "the person's position when the detector saw them, and optionally the graph nodes "
                          "its perception really looked at.")
      .def(py::init([](const py::object& pose, double elapsed_s, const py::object& person, bool rotated_last_step,
                       const py::object& observed_nodes) {
             Observation o;
             o.pose = pose_from(pose);
             o.elapsed_s = elapsed_s;
             o.person = person_from(person);
             o.rotated_last_step = rotated_last_step;
             o.observed_nodes = nodes_from(observed_nodes);
             return o;
           }),
           py::arg("pose") = py::make_tuple(0.0, 0.0, 0.0), py::arg("elapsed_s") = 0.0, py::arg("person") = py::none(),
           py::arg("rotated_last_step") = false, py::arg("observed_nodes") = py::none(),
           "Observation(pose=(x, y, yaw), elapsed_s=0.0, person=None or (x, y), rotated_last_step=False, "
           "observed_nodes=None or a list of node indices)")
      .def_property(
          "pose", [](const Observation& o) { return py::make_tuple(o.pose.x_m, o.pose.y_m, o.pose.heading_rad); },
          [](Observation& o, const py::object& p) { o.pose = pose_from(p); },
          "(x, y, yaw): the robot's pose in the map frame, metres and radians (yaw 0 looks along +x).")
      .def_readwrite("elapsed_s", &Observation::elapsed_s,
                     "Seconds since the session started (0 at the first step); must not go backwards.")
      .def_property(
          "person", [](const Observation& o) { return point_or_none(o.person); },
          [](Observation& o, const py::object& p) { o.person = person_from(p); },
          "(x, y) where the detector saw the person this step; None: looked, and did not see them.")
      .def_readwrite("rotated_last_step", &Observation::rotated_last_step,
                     "The last step was spent turning 360° in place (the robot carried out an 'observe').")
      .def_property(
          "observed_nodes", [](const Observation& o) { return nodes_or_none(o.observed_nodes); },
          [](Observation& o, const py::object& n) { o.observed_nodes = nodes_from(n); },
          "The graph nodes the perception really looked at this step, or None for the compiled view of the "
          "robot's node.")
      .def("__repr__", [](const Observation& o) {
        return "Observation(pose=(" + std::to_string(o.pose.x_m) + ", " + std::to_string(o.pose.y_m) + ", " +
               std::to_string(o.pose.heading_rad) + "), elapsed_s=" + std::to_string(o.elapsed_s) +
               (o.person ? ", person=(" + std::to_string(o.person->x_m) + ", " + std::to_string(o.person->y_m) + ")"
                         : std::string()) +
               (o.rotated_last_step ? ", rotated_last_step=True" : "") + ")";
      });

  py::class_<Decision>(m, "Decision",
                       "What a session tells the robot to do next (docs/api.md). Its arrays are copies: they "
                       "stay valid whatever the session does next.")
      .def_property_readonly(
          "kind", [](const Decision& d) { return std::string(to_string(d.kind)); },
          "'move' (drive `path`), 'observe' (turn 360° in place this step, then report rotated_last_step) "
          "or 'wait' (stand still this step).")
      .def_property_readonly(
          "mode", [](const Decision& d) { return std::string(to_string(d.mode)); },
          "Which behaviour decided: 'searching', 'following' or 'refinding'.")
      .def_readonly("finished", &Decision::finished,
                    "The session is over: a search found the person, or the session gave up (`reason`).")
      .def_property_readonly(
          "reason",
          [](const Decision& d) {
            return d.reason == GiveUpReason::kNone ? py::object(py::none()) : py::object(py::str(to_string(d.reason)));
          },
          "Why the session gave up ('time_limit', 'person_lost'), or None.")
      .def_property_readonly(
          "path", [](const Decision& d) { return points_array(d.path); },
          "A K x 2 array: the way from the robot's position (row 0) along the graph's free-space paths to "
          "waypoints[stop]; empty unless kind is 'move'.")
      .def_property_readonly(
          "waypoints", [](const Decision& d) { return points_array(d.waypoints); },
          "A K x 2 array: the positions of the route nodes still ahead, next first.")
      .def_property_readonly(
          "route",
          [](const Decision& d) {
            py::list out;
            for (NodeId k : d.route) out.append(k.value);
            return out;
          },
          "The route nodes still ahead (robot-passable edges), next first.")
      .def_property_readonly(
          "stop", [](const Decision& d) { return d.stop; }, "route[stop] is where the robot must stop next.")
      .def_property_readonly(
          "target_node", [](const Decision& d) { return node_or_none(d.target_node); },
          "Where the decision leads: the search location, or the neighbour a follow step drives to (the "
          "robot's node while it stands); None when there is none.")
      .def_property_readonly(
          "target_position",
          [](const Decision& d) {
            return d.target_node.valid() ? point_or_none(d.target_position) : py::object(py::none());
          },
          "(x, y) of target_node, or None.")
      .def_property_readonly(
          "robot_node", [](const Decision& d) { return node_or_none(d.robot_node); },
          "The node the session places the robot at.")
      .def_readonly("person_visible", &Decision::person_visible, "This step had a detection.")
      .def_property_readonly(
          "person_position", [](const Decision& d) { return point_or_none(d.person_position); },
          "The detection, when there was one.")
      .def_readonly("step", &Decision::step, "Steps since the session started.")
      .def_readonly("new_plan", &Decision::new_plan, "Searching: this step chose a new search location.")
      .def_readonly("switched_to_greedy", &Decision::switched_to_greedy,
                    "Searching: the method has handed over to greedy.")
      .def_property_readonly(
          "predicted_node", [](const Decision& d) { return node_or_none(d.prediction.node); },
          "Following: the node the person is predicted at, i steps ahead (None otherwise).")
      .def("__repr__", [](const Decision& d) {
        std::string s = std::string("Decision(kind='") + to_string(d.kind) + "', mode='" + to_string(d.mode) + "'";
        if (d.target_node.valid()) s += ", target_node=" + std::to_string(d.target_node.value);
        if (d.finished) s += ", finished=True";
        if (d.reason != GiveUpReason::kNone) s += std::string(", reason='") + to_string(d.reason) + "'";
        return s + ")";
      });
}

}  // namespace foresight::python
