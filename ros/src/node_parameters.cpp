#include "node_parameters.hpp"

#include <cmath>
#include <limits>

namespace foresight::ros_node {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw ParameterError("~" + name + ": " + problem);
}

// Reads ~name into `out` when it is set; a value of another type is an error, not the default.
template <class T>
bool read(const ros::NodeHandle& nh, const std::string& name, T& out, const char* type) {
  if (!nh.hasParam(name)) return false;
  if (!nh.getParam(name, out)) fail(name, std::string("must be ") + type);
  return true;
}

double positive(const ros::NodeHandle& nh, const std::string& name, double fallback) {
  double value = fallback;
  if (read(nh, name, value, "a number") && !(value > 0.0)) fail(name, std::to_string(value) + " must be > 0");
  return value;
}

}  // namespace

NodeParameters read_parameters(const ros::NodeHandle& nh) {
  NodeParameters p;
  robot::RobotLoopOptions& o = p.loop;
  if (!read(nh, "artifact", o.artifact_path, "a string (a compiled map, .fsm)") || o.artifact_path.empty())
    fail("artifact", "required: the compiled map (.fsm) from `foresight compile`");
  std::string mode = "search";
  read(nh, "mode", mode, "a string");
  if (!robot::parse_session_kind(mode, o.session)) fail("mode", "'" + mode + "' is not search, follow or assist");
  read(nh, "policy", o.policy_path, "a string (Q-tables, .fsq)");
  if (o.session == robot::SessionKind::kSearch) o.policy_path.clear();  // a search has no policy to load
  if (o.session == robot::SessionKind::kAssist && o.policy_path.empty())
    fail("policy", "required for mode assist: the Q-tables (.fsq) from `foresight follow-train`");
  std::string selector;
  if (read(nh, "selector", selector, "a string") && !selector.empty()) {
    search::SelectorKind kind{};
    if (!robot::parse_selector_kind(selector, kind))
      fail("selector", "'" + selector + "' is not greedy, one-step, limited, full or pomcp");
    o.selector = kind;
  }
  read(nh, "map_frame", p.map_frame, "a string");
  read(nh, "base_frame", p.base_frame, "a string");
  read(nh, "person_frame", p.person_frame, "a string");
  if (p.map_frame.empty()) fail("map_frame", "must not be empty");
  if (p.base_frame.empty()) fail("base_frame", "must not be empty");
  p.rate_hz = positive(nh, "rate_hz", p.rate_hz);
  const double infinity = std::numeric_limits<double>::infinity();
  o.max_duration_s = positive(nh, "max_duration_s", infinity);
  double lost_after_s = 0.0;
  if (read(nh, "lost_after_s", lost_after_s, "a number")) {
    if (!(lost_after_s > 0.0)) fail("lost_after_s", std::to_string(lost_after_s) + " must be > 0");
    o.lost_after_s = lost_after_s;
  }
  if (read(nh, "standoff_m", o.standoff_m, "a number") && !(o.standoff_m >= 0.0 && std::isfinite(o.standoff_m)))
    fail("standoff_m", std::to_string(o.standoff_m) + " must be >= 0");
  if (nh.hasParam("detection_range_m")) o.detection_range_m = positive(nh, "detection_range_m", 0.0);
  o.max_pose_age_s = positive(nh, "max_tf_age_s", o.max_pose_age_s);
  double switch_s = 0.0;
  if (read(nh, "switch_to_greedy_after_s", switch_s, "a number")) {
    if (!(switch_s >= 0.0)) fail("switch_to_greedy_after_s", std::to_string(switch_s) + " must be >= 0");
    o.switch_to_greedy_after_s = switch_s;
  }
  int seed = 1;
  if (read(nh, "seed", seed, "an integer") && seed < 0) fail("seed", std::to_string(seed) + " must be >= 0");
  o.seed = static_cast<std::uint64_t>(seed);
  read(nh, "no_detections_means_nobody", o.no_detections_means_nobody, "true or false");
  read(nh, "rotate_with_cmd_vel", p.rotate_with_cmd_vel, "true or false");
  read(nh, "use_move_base", p.use_move_base, "true or false");
  read(nh, "move_base_action", p.move_base_action, "a string");
  return p;
}

}  // namespace foresight::ros_node
