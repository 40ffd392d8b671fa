#include "route_json.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/core/waypoints.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

json route_json(const CompiledMap& map, const RouteQuery& query, const RouteQueryResult& result) {
  json j;
  j["from"] = query.start_yaw_rad ? json{query.start.x_m, query.start.y_m, *query.start_yaw_rad}
                                  : json{query.start.x_m, query.start.y_m, nullptr};
  if (query.goal_node) {
    const Point2 p = map.nodes[query.goal_node->index()].position;
    j["to"] = {{"node", query.goal_node->value}, {"point", {p.x_m, p.y_m}}};
  } else {
    j["to"] = {{"node", nullptr}, {"point", {query.goal.x_m, query.goal.y_m}}};
  }
  j["seed"] = query.seed;
  const RobotParameters& robot = map.parameters.robot;
  if (robot.footprint.empty()) {
    j["footprint"] = {{"kind", "circle"}, {"radius_m", robot.radius_m}};
  } else {
    j["footprint"] = {{"kind", "polygon"}, {"points", robot.footprint}, {"inflation_m", robot.footprint_inflation_m}};
  }
  json w = json::array();
  for (const Waypoint& p : result.waypoints) w.push_back({p.x_m, p.y_m, p.yaw_rad});
  j["waypoints"] = w;
  j["length_m"] = result.length_m;
  j["straight_length_m"] = result.straight_length_m;
  json guide = json::array();
  for (NodeId n : result.guide_nodes) guide.push_back(n.value);
  j["guide_nodes"] = guide;
  j["guide_length_m"] = result.guide_length_m;
  j["iterations"] = result.iterations;
  return j;
}

RouteOverlay read_route_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open route file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(path, "", "not a JSON object (write it with `foresight route --json`)");
  if (!j.contains("waypoints") || !j["waypoints"].is_array())
    throw InputError(path, "waypoints", "missing or not a list");
  RouteOverlay route;
  const json& w = j["waypoints"];
  for (std::size_t i = 0; i < w.size(); ++i) {
    const json& p = w[i];
    const std::string field = "waypoints[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 3) throw InputError(path, field, "must be [x, y, yaw]");
    for (const json& v : p) {
      if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(path, field, "must hold finite numbers");
    }
    route.waypoints.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  }
  if (route.waypoints.size() < 2) throw InputError(path, "waypoints", "needs at least 2 waypoints");
  route.length_m = waypoints_length_m(route.waypoints);
  return route;
}

}  // namespace foresight::cli
