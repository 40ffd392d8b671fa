// foresight.Map and foresight.load: a compiled map (docs/artifact-format.md)
// as NumPy arrays and Python lists.
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "map_info_json.hpp"

namespace foresight::python {
namespace {

const CompiledMap& of(const MapHandle& m) { return *m->map; }

NodeId checked_node(const MapHandle& m, py::ssize_t k) {
  if (k < 0 || static_cast<std::size_t>(k) >= of(m).node_count())
    throw py::index_error("node " + std::to_string(k) + " is not on the map (" + std::to_string(of(m).node_count()) +
                          " nodes)");
  return NodeId(static_cast<std::int32_t>(k));
}

py::list id_list(const std::vector<NodeId>& ids) {
  py::list out;
  for (NodeId id : ids) out.append(id.value);
  return out;
}

// A JSON value as the Python object json.loads gives for it.
py::object from_json(const nlohmann::ordered_json& j) {
  return py::module_::import("json").attr("loads")(py::str(j.dump()));
}

}  // namespace

MapHandle load_map(const std::string& path) {
  std::shared_ptr<const CompiledMap> map;
  {
    py::gil_scoped_release release;
    map = std::make_shared<const CompiledMap>(load_artifact(path));
  }
  return std::make_shared<Map>(Map{std::move(map), path});
}

void bind_map(py::module_& m) {
  py::class_<Map, MapHandle>(m, "Map",
                             "A compiled map (a .fsm artifact): the topo-metric graph on the walkable free space, "
                             "its visibility and field-of-view sets, distances and destinations. Positions are "
                             "metres in the map frame. Made by foresight.load() or foresight.compile(); shared by "
                             "every session made from it.")
      .def_property_readonly(
          "path", [](const MapHandle& h) { return h->path; }, "The artifact this map was loaded from.")
      .def_property_readonly(
          "node_count", [](const MapHandle& h) { return of(h).node_count(); }, "The number of graph nodes N.")
      .def_property_readonly(
          "nodes",
          [](const MapHandle& h) {
            std::vector<Point2> p;
            for (const GraphNode& n : of(h).nodes) p.push_back(n.position);
            return points_array(p);
          },
          "The node positions: an N x 2 float64 array (x, y in metres), a copy.")
      .def_property_readonly(
          "edges",
          [](const MapHandle& h) {
            const auto& edges = of(h).edges;
            py::array_t<std::int64_t> out({static_cast<py::ssize_t>(edges.size()), static_cast<py::ssize_t>(2)});
            auto a = out.mutable_unchecked<2>();
            for (std::size_t e = 0; e < edges.size(); ++e) {
              a(static_cast<py::ssize_t>(e), 0) = edges[e].u.value;
              a(static_cast<py::ssize_t>(e), 1) = edges[e].v.value;
            }
            return out;
          },
          "The graph edges: an E x 2 int64 array of node indices (u, v), in the export's order.")
      .def(
          "visible_nodes",
          [](const MapHandle& h, py::ssize_t k) { return id_list(of(h).visible_nodes[checked_node(h, k).index()]); },
          py::arg("k"),
          "The visibility set O_k of node k: the nodes seen from k all round within the sensor's range, sorted "
          "(the export's `visibility` entry of k). IndexError for a node not on the map.")
      .def(
          "fov_nodes",
          [](const MapHandle& h, py::ssize_t k) {
            const CompiledMap& map = of(h);
            const NodeId node = checked_node(h, k);
            py::list out;
            for (std::size_t i = 0; i < map.fov_nodes.size() && i / 2 < map.edges.size(); ++i) {
              const GraphEdge& e = map.edges[i / 2];
              if ((i % 2 == 0 ? e.u : e.v) == node) out.append(id_list(map.fov_nodes[i]));
            }
            return out;
          },
          py::arg("k"),
          "The field-of-view sets of node k: for every edge leaving k (in the export's order), the nodes the "
          "camera sees looking along it (the export's `fov` entries whose `from` is k).")
      .def(
          "robot_distances_from",
          [](const MapHandle& h, py::ssize_t k) {
            const CompiledMap& map = of(h);
            const NodeId source = checked_node(h, k);
            std::vector<double> d(map.node_count());
            {
              py::gil_scoped_release release;
              const DistanceRow row = map.robot_distances_from(source);
              for (std::size_t j = 0; j < d.size(); ++j) d[j] = row[j];
            }
            return vector_array(d.data(), d.size());
          },
          py::arg("k"),
          "The robot's shortest driving distance in metres from node k to every node (N floats, 0 at k, inf "
          "where the robot cannot drive).")
      .def(
          "node_at", [](const MapHandle& h, double x_m, double y_m) { return node_or_none(of(h).node_at(x_m, y_m)); },
          py::arg("x"), py::arg("y"),
          "The node of the grid cell holding the map point (x, y), or None off the mapped free space.")
      .def_property_readonly(
          "destinations",
          [](const MapHandle& h) {
            py::list out;
            for (const Destination& d : of(h).destinations) out.append(py::make_tuple(d.name, d.node.value));
            return out;
          },
          "The scenario's destinations: a list of (name, node).")
      .def_property_readonly(
          "robot",
          [](const MapHandle& h) {
            const RobotParameters& r = of(h).parameters.robot;
            py::dict d;
            d["radius_m"] = r.radius_m;
            d["speed_mps"] = r.speed_mps;
            d["fov_deg"] = r.fov_deg;
            d["range_m"] = r.range_m;
            d["rotate_s"] = r.rotate_s;
            return d;
          },
          "The robot the map was compiled for: radius_m, speed_mps, fov_deg, range_m, rotate_s.")
      .def_property_readonly(
          "step_seconds", [](const MapHandle& h) { return step_seconds(of(h).parameters); },
          "One step of the sessions: node spacing / robot speed (1.5 s by default).")
      .def_property_readonly(
          "graph_quality", [](const MapHandle& h) { return from_json(cli::graph_quality_json(of(h))); },
          "The graph-quality report: the `graph_quality` dictionary of `foresight info --json`.")
      .def(
          "info", [](const MapHandle& h) { return from_json(cli::map_info_json(of(h))); },
          "The dictionary `foresight info --json` prints, without its `load` timing.")
      .def("__repr__", [](const MapHandle& h) {
        return "<foresight.Map " + h->path + ": " + std::to_string(of(h).node_count()) + " nodes, " +
               std::to_string(of(h).edges.size()) + " edges, " + std::to_string(of(h).destinations.size()) +
               " destinations>";
      });
  m.def("load", &load_map, py::arg("path"),
        "Loads a compiled map (.fsm). foresight.InputError naming the file for a missing, truncated or corrupt "
        "artifact, or one of another format version.");
}

}  // namespace foresight::python
