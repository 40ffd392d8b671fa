#include "follow_episode_file.hpp"

#include <array>
#include <cmath>

#include "bench_cli.hpp"
#include "foresight/render/packed_arrays.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFormat = "foresight-follow-episode";

render::ViewBelief belief_of(const follow::FollowSimulation& simulation) {
  const std::vector<double> histogram = simulation.filter().node_histogram();
  return {simulation.step(), std::vector<float>(histogram.begin(), histogram.end())};
}

bool parse_action(const std::string& s, follow::FollowActionKind& out) {
  for (follow::FollowActionKind k :
       {follow::FollowActionKind::kWait, follow::FollowActionKind::kObserve, follow::FollowActionKind::kMove}) {
    if (s == follow::to_string(k)) {
      out = k;
      return true;
    }
  }
  return false;
}

}  // namespace

RecordedFollowEpisode record_follow_episode(const CompiledMap& map, const follow::FollowActionSpace& space,
                                            const follow::PersonTrajectory& trajectory,
                                            const follow::FollowPolicy& policy, std::uint64_t seed,
                                            follow::FollowSimulationOptions options) {
  // The loop of follow::run_follow_episode, with the belief kept at every decision.
  options.convert_waits_to_observations = policy.converts_waits_to_observations();
  options.filter = policy.filter_options(options.filter);
  follow::FollowSimulation simulation(map, space, trajectory, seed, options);
  RecordedFollowEpisode out;
  out.beliefs.push_back(belief_of(simulation));
  while (!simulation.done()) {
    simulation.execute(policy.decide(simulation.context()));
    out.beliefs.push_back(belief_of(simulation));
  }
  follow::FollowEpisodeResult& r = out.result;
  r.met = simulation.met();
  r.robot_path_m = simulation.robot_path_m();
  r.steps = simulation.step();
  r.observations = simulation.observation_count();
  r.metrics = simulation.metrics();
  r.records = simulation.records();
  r.particles = simulation.recorded_particles();
  return out;
}

json follow_episode_json(const CompiledMap& map, const follow::PersonTrajectory& t, follow::FollowMethod method,
                         std::size_t run, const RecordedFollowEpisode& recorded, int particles_step) {
  const follow::FollowEpisodeResult& e = recorded.result;
  json j;
  j["format"] = kFormat;
  j["version"] = 2;
  j["artifact_crc32"] = artifact_checksum(map);
  j["method"] = to_string(method);
  j["run"] = run;
  j["trajectory"] = t.name;
  j["from"] = map.destinations[static_cast<std::size_t>(t.from_destination)].name;
  j["to"] = map.destinations[static_cast<std::size_t>(t.to_destination)].name;
  j["met"] = e.met;
  j["robot_path_m"] = fixed_number(e.robot_path_m);
  j["particles_step"] = particles_step;
  json steps = json::array();
  for (const follow::FollowStepRecord& r : e.records) {
    json s;
    s["step"] = r.step;
    s["robot"] = {fixed_number(r.robot.x_m), fixed_number(r.robot.y_m), fixed_number(r.robot.heading_rad)};
    s["robot_node"] = r.robot_node.value;
    s["person"] = {fixed_number(r.person.x_m), fixed_number(r.person.y_m)};
    s["visible"] = r.person_visible;
    s["rotating"] = r.rotating;
    s["predicted_node"] = r.predicted_node.value;
    s["predicted_destination_node"] = r.predicted_destination_node.value;
    s["action"] = to_string(r.action);
    steps.push_back(s);
  }
  j["steps"] = steps;
  json particles = json::array();
  for (const Point2& p : e.particles) particles.push_back({fixed_number(p.x_m, 3), fixed_number(p.y_m, 3)});
  j["particles"] = particles;
  // The filter's node weights at every decision, as little-endian float32 in base64.
  json beliefs = json::array();
  for (const render::ViewBelief& b : recorded.beliefs)
    beliefs.push_back({{"step", b.step}, {"node_weight_f32", render::pack_f32(b.node_weight)}});
  j["beliefs"] = beliefs;
  return j;
}

FollowEpisodeFile read_follow_episode(const CompiledMap& map, const std::string& path) {
  const json j = read_json_file(path);
  require_format(j, kFormat, path, "a follow episode (write one with follow-bench --episode-json)");
  if (!j.contains("steps") || !j.at("steps").is_array() || j.at("steps").empty())
    throw InputError(path, "steps", "missing or empty");
  FollowEpisodeFile f;
  f.method = optional_string(j, "method", "?", path, "method");
  f.trajectory = optional_string(j, "trajectory", "?", path, "trajectory");
  f.from = optional_string(j, "from", "?", path, "from");
  f.to = optional_string(j, "to", "?", path, "to");
  f.run = optional_integer(j, "run", 0, path, "run");
  f.met = optional_bool(j, "met", false, path, "met");
  f.particles_step = optional_integer(j, "particles_step", 0, path, "particles_step");
  f.artifact_crc32 = optional_checksum(j, "artifact_crc32", path);
  const auto number = [&](const json& v, const std::string& field) { return finite_number(v, path, field); };
  const auto node_of = [&](const json& v, const std::string& field, bool allow_none) {
    if (!v.is_number_integer()) throw InputError(path, field, "must be a node id");
    const long long id = v.get<long long>();
    if ((allow_none && id == -1) || (id >= 0 && id < static_cast<long long>(map.node_count())))
      return NodeId(static_cast<std::int32_t>(id));
    throw InputError(path, field, "node id out of range for this map");
  };
  const json& steps = j.at("steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!s.is_object()) throw InputError(path, where, "must be an object");
    follow::FollowStepRecord r;
    r.step = optional_integer(s, "step", -1, path, where + ".step");
    r.robot_node = node_of(s.value("robot_node", json()), where + ".robot_node", false);
    const std::array<double, 3> robot = finite_point(s.value("robot", json()), 3, path, where + ".robot");
    r.robot = {robot[0], robot[1], robot[2]};
    const std::array<double, 3> person = finite_point(s.value("person", json()), 2, path, where + ".person");
    r.person = {person[0], person[1]};
    r.person_visible = optional_bool(s, "visible", false, path, where + ".visible");
    r.rotating = optional_bool(s, "rotating", false, path, where + ".rotating");
    if (s.contains("predicted_node"))
      r.predicted_node = node_of(s.at("predicted_node"), where + ".predicted_node", true);
    if (s.contains("predicted_destination_node"))
      r.predicted_destination_node =
          node_of(s.at("predicted_destination_node"), where + ".predicted_destination_node", true);
    const std::string action = optional_string(s, "action", "wait", path, where + ".action");
    if (!parse_action(action, r.action)) throw InputError(path, where + ".action", "must be wait, observe or move");
    f.steps.push_back(r);
  }
  const json particles = j.value("particles", json::array());
  if (!particles.is_array()) throw InputError(path, "particles", "must be [x, y] pairs");
  for (const json& p : particles) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(path, "particles", "must be [x, y] pairs");
    f.particles.push_back({number(p[0], "particles"), number(p[1], "particles")});
  }
  const json beliefs = j.value("beliefs", json::array());
  if (!beliefs.is_array()) throw InputError(path, "beliefs", "must be an array");
  for (std::size_t i = 0; i < beliefs.size(); ++i) {
    const std::string where = "beliefs[" + std::to_string(i) + "]";
    render::ViewBelief b;
    b.step = optional_integer(beliefs[i], "step", -1, path, where + ".step");
    if (b.step < 0) throw InputError(path, where + ".step", "must be a step >= 0");
    b.node_weight = read_node_weights(beliefs[i], "node_weight_f32", map.node_count(), path, where);
    f.beliefs.push_back(std::move(b));
  }
  return f;
}

}  // namespace foresight::cli
