#include "follow_episode_overlay.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {

BeliefOverlay follow_episode_overlay(const CompiledMap& map, const std::string& path) {
  using json = nlohmann::ordered_json;
  const auto j = read_json_file(path);
  if (!j.is_object() || optional_string(j, "format", "", path, "format") != "foresight-follow-episode")
    throw InputError(path, "format", "not a follow episode (write one with follow-bench --episode-json)");
  if (!j.contains("steps") || !j.at("steps").is_array() || j.at("steps").empty())
    throw InputError(path, "steps", "missing or empty");
  const long long shown = optional_integer(j, "particles_step", 0, path, "particles_step");
  const auto node_of = [&](const json& v, const std::string& field) {
    if (!v.is_number_integer() || v.get<long long>() < 0 ||
        v.get<long long>() >= static_cast<long long>(map.node_count()))
      throw InputError(path, field, "node id out of range for this map");
    return NodeId(v.get<std::int32_t>());
  };
  BeliefOverlay o;
  o.node_values.assign(map.node_count(), 0.0);
  const json& particles = j.value("particles", json::array());
  for (const json& p : particles) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(path, "particles", "must be [x, y] pairs");
    const NodeId k = map.node_at(p[0].get<double>(), p[1].get<double>());
    if (k.valid()) o.node_values[k.index()] += 1.0 / static_cast<double>(particles.size());
  }
  o.value_label = "share of particles";
  const json& steps = j.at("steps");
  const json* at = &steps.front();
  // Losses and reacquisitions along the walk, at the person's positions.
  bool was_visible = false, seen_before = false;
  Point2 last_seen;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    if (!s.is_object()) throw InputError(path, "steps[" + std::to_string(i) + "]", "must be an object");
    const std::string where = "steps[" + std::to_string(i) + "]";
    const NodeId robot = node_of(s.value("robot_node", json()), where + ".robot_node");
    if (o.route.empty() || o.route.back() != robot) o.route.push_back(robot);
    if (optional_string(s, "action", "", path, where + ".action") == "observe" &&
        (o.rotate_at.empty() || o.rotate_at.back() != robot))
      o.rotate_at.push_back(robot);
    if (optional_integer(s, "step", -1, path, where + ".step") == shown) at = &s;
    const json& person = s.contains("person") ? s.at("person") : json();
    if (person.is_array() && person.size() == 2 && person[0].is_number() && person[1].is_number()) {
      const Point2 here{person[0].get<double>(), person[1].get<double>()};
      o.trail.person_path.push_back(here);
      const json& visible = s.contains("visible") ? s.at("visible") : json();
      if (!visible.is_null() && !visible.is_boolean())
        throw InputError(path, where + ".visible", "must be true or false");
      const bool seen = visible.is_boolean() && visible.get<bool>();
      if (was_visible && !seen) o.trail.lost_at.push_back(last_seen);
      if (!was_visible && seen && seen_before) o.trail.seen_again_at.push_back(here);
      if (seen) last_seen = here;
      seen_before = seen_before || seen;
      was_visible = seen;
    }
  }
  if (!at->contains("robot") || !at->contains("person"))
    throw InputError(path, "steps.robot", "every step needs robot [x, y, heading] and person [x, y]");
  const json& r = at->at("robot");
  const json& p = at->at("person");
  if (!r.is_array() || r.size() != 3 || !p.is_array() || p.size() != 2 || !r[0].is_number() || !r[1].is_number() ||
      !r[2].is_number() || !p[0].is_number() || !p[1].is_number())
    throw InputError(path, "steps.robot", "must be [x, y, heading] and person [x, y]");
  o.robot = {r[0].get<double>(), r[1].get<double>()};
  o.robot_heading_rad = r[2].get<double>();
  o.robot_rotating = optional_bool(*at, "rotating", false, path, "steps.rotating");
  o.person = {p[0].get<double>(), p[1].get<double>()};
  const json predicted = (*at).value("predicted_node", json());
  if (predicted.is_number_integer() && predicted.get<long long>() >= 0) o.goal = node_of(predicted, "predicted_node");
  o.goal_label = "predicted node (3 steps ahead)";
  o.route_label = "robot's path";
  o.rotate_label = "360\u00b0 observation";
  o.subtitle = optional_string(j, "method", "?", path, "method") + " following, " +
               optional_string(j, "trajectory", "?", path, "trajectory") + " (" +
               optional_string(j, "from", "?", path, "from") + " -> " + optional_string(j, "to", "?", path, "to") +
               "), particles and poses at step " + std::to_string(shown) + ", " +
               (optional_bool(j, "met", false, path, "met") ? "met" : "not met");
  return o;
}

}  // namespace foresight::cli
