#include "map_export.hpp"

#include <array>
#include <charconv>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foresight/runtime/core/edge_path.hpp"

namespace foresight {

namespace {

bool has_name(const GraphNode& n) { return n.kind == NodeKind::kDestination || !n.name.empty(); }

// Shortest text that reads back to the same double ("inf" for +infinity).
std::string number(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

nlohmann::ordered_json id_list(const std::vector<NodeId>& ids) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const NodeId id : ids) list.push_back(id.value);
  return list;
}

}  // namespace

std::string export_json(const CompiledMap& map) {
  nlohmann::ordered_json j;
  j["format_version"] = map.format_version;
  j["resolution_m"] = map.grid.resolution_m;
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    nlohmann::ordered_json node;
    node["id"] = i;
    node["x"] = n.position.x_m;
    node["y"] = n.position.y_m;
    node["kind"] = to_string(n.kind);
    if (has_name(n)) node["name"] = n.name;
    node["clearance_m"] = n.clearance_m;
    nodes.push_back(std::move(node));
  }
  j["nodes"] = std::move(nodes);
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    nlohmann::ordered_json path = nlohmann::ordered_json::array();
    for (const Point2& p : edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), e.u))
      path.push_back({p.x_m, p.y_m});
    edges.push_back({{"id", i},
                     {"u", e.u.value},
                     {"v", e.v.value},
                     {"length_m", e.length_m},
                     {"clearance_m", e.clearance_m},
                     {"robot", e.robot_passable},
                     {"human", e.human_passable},
                     {"path", std::move(path)}});
  }
  j["edges"] = std::move(edges);
  nlohmann::ordered_json visibility = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < map.visible_nodes.size(); ++k)
    visibility[std::to_string(k)] = id_list(map.visible_nodes[k]);
  j["visibility"] = std::move(visibility);
  nlohmann::ordered_json fov = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < map.fov_nodes.size() && i / 2 < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i / 2];
    const bool from_u = i % 2 == 0;
    fov.push_back({{"edge", i / 2},
                   {"from", (from_u ? e.u : e.v).value},
                   {"to", (from_u ? e.v : e.u).value},
                   {"nodes", id_list(map.fov_nodes[i])}});
  }
  j["fov"] = std::move(fov);
  nlohmann::ordered_json destinations = nlohmann::ordered_json::array();
  for (const Destination& d : map.destinations) destinations.push_back({{"name", d.name}, {"node", d.node.value}});
  j["destinations"] = std::move(destinations);
  return j.dump(2) + "\n";
}

std::string export_graphml(const CompiledMap& map) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\"\n"
       "         xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
       "         xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
       "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
  // Key ids must be unique across domains; attr.name is what networkx reports.
  struct Key {
    const char* id;
    const char* domain;
    const char* name;
    const char* type;
  };
  constexpr Key keys[] = {
      {"g_format_version", "graph", "format_version", "int"},
      {"g_resolution_m", "graph", "resolution_m", "double"},
      {"x", "node", "x", "double"},
      {"y", "node", "y", "double"},
      {"kind", "node", "kind", "string"},
      {"name", "node", "name", "string"},
      {"n_clearance_m", "node", "clearance_m", "double"},
      {"visible", "node", "visible", "string"},
      {"length_m", "edge", "length_m", "double"},
      {"e_clearance_m", "edge", "clearance_m", "double"},
      {"robot", "edge", "robot", "boolean"},
      {"human", "edge", "human", "boolean"},
      {"path", "edge", "path", "string"},
  };
  for (const Key& k : keys) {
    x << "  <key id=\"" << k.id << "\" for=\"" << k.domain << "\" attr.name=\"" << k.name << "\" attr.type=\"" << k.type
      << "\"/>\n";
  }
  x << "  <graph id=\"G\" edgedefault=\"undirected\">\n";
  x << "    <data key=\"g_format_version\">" << map.format_version << "</data>\n";
  x << "    <data key=\"g_resolution_m\">" << number(map.grid.resolution_m) << "</data>\n";
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const GraphNode& n = map.nodes[i];
    x << "    <node id=\"" << i << "\">"
      << "<data key=\"x\">" << number(n.position.x_m) << "</data>"
      << "<data key=\"y\">" << number(n.position.y_m) << "</data>"
      << "<data key=\"kind\">" << to_string(n.kind) << "</data>";
    if (has_name(n)) x << "<data key=\"name\">" << xml_escape(n.name) << "</data>";
    x << "<data key=\"n_clearance_m\">" << number(n.clearance_m) << "</data>";
    if (i < map.visible_nodes.size()) {
      x << "<data key=\"visible\">";
      const char* sep = "";
      for (const NodeId id : map.visible_nodes[i]) {
        x << sep << id.value;
        sep = " ";
      }
      x << "</data>";
    }
    x << "</node>\n";
  }
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    x << "    <edge id=\"e" << i << "\" source=\"" << e.u.value << "\" target=\"" << e.v.value << "\">"
      << "<data key=\"length_m\">" << number(e.length_m) << "</data>"
      << "<data key=\"e_clearance_m\">" << number(e.clearance_m) << "</data>"
      << "<data key=\"robot\">" << (e.robot_passable ? "true" : "false") << "</data>"
      << "<data key=\"human\">" << (e.human_passable ? "true" : "false") << "</data>"
      << "<data key=\"path\">[";
    const char* sep = "";
    for (const Point2& p : edge_polyline(map, EdgeId(static_cast<std::int32_t>(i)), e.u)) {
      x << sep << "[" << number(p.x_m) << ", " << number(p.y_m) << "]";
      sep = ", ";
    }
    x << "]</data></edge>\n";
  }
  x << "  </graph>\n</graphml>\n";
  return x.str();
}

}  // namespace foresight
