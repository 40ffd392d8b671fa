#include "team_episode_file.hpp"

#include <array>

#include "bench_cli.hpp"
#include "foresight/render/packed_arrays.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFormat = "foresight-team-episode";
constexpr const char* kWriter = "find-bench --robots K --episode-json";

// `key` of `s` as an array of exactly `size` entries.
const json& sized_array(const json& s, const char* key, std::size_t size, const std::string& path,
                        const std::string& where) {
  if (!s.contains(key) || !s.at(key).is_array() || s.at(key).size() != size)
    throw InputError(path, where + "." + key,
                     "must be an array of " + std::to_string(size) + " entries (one per robot)");
  return s.at(key);
}

}  // namespace

json team_episode_json(const CompiledMap& map, const TeamEpisodeFile& e) {
  json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["artifact_crc32"] = artifact_checksum(map);
  j["environment"] = e.environment;
  j["method"] = e.method;
  j["selector"] = e.selector;
  j["robots"] = e.robots;
  j["run"] = e.run;
  j["seed"] = e.seed;
  j["found"] = e.found;
  j["found_by"] = e.found_by;
  j["search_time_s"] = fixed_number(e.search_time_s, 2);
  json paths = json::array();
  for (const double m : e.robot_path_m) paths.push_back(fixed_number(m, 2));
  j["robot_path_m"] = paths;
  json steps = json::array();
  for (const search::TeamEpisodeStep& s : e.steps) {
    json robots = json::array();
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      robots.push_back({fixed_number(s.robots[r].x_m, 3), fixed_number(s.robots[r].y_m, 3),
                        fixed_number(s.robot_headings_rad[r], 4)});
    }
    json goals = json::array();
    for (const NodeId g : s.goals) goals.push_back(g.value);
    const std::vector<float> belief(s.belief.data(), s.belief.data() + s.belief.size());
    steps.push_back({{"t", fixed_number(s.time_s, 2)},
                     {"robots", robots},
                     {"goals", goals},
                     {"person", {fixed_number(s.person.x_m, 3), fixed_number(s.person.y_m, 3)}},
                     {"belief_f32", render::pack_f32(belief)}});
  }
  j["steps"] = steps;
  return j;
}

TeamEpisodeFile read_team_episode(const CompiledMap& map, const std::string& path) {
  const json j = read_json_file(path);
  require_format(j, kFormat, path, std::string("a team episode (write one with ") + kWriter + ")");
  check_recorded_map(path, optional_checksum(j, "artifact_crc32", path), artifact_checksum(map), kWriter);
  TeamEpisodeFile f;
  const long long robots = optional_integer(j, "robots", 0, path, "robots");
  if (robots < 1 || robots > 64) throw InputError(path, "robots", std::to_string(robots) + " must be 1 .. 64");
  f.robots = static_cast<int>(robots);
  const auto k = static_cast<std::size_t>(robots);
  f.environment = optional_string(j, "environment", "?", path, "environment");
  f.method = optional_string(j, "method", "?", path, "method");
  f.selector = optional_string(j, "selector", "?", path, "selector");
  f.run = optional_integer(j, "run", 0, path, "run");
  f.seed = static_cast<std::uint64_t>(optional_integer(j, "seed", 0, path, "seed"));
  f.found = optional_bool(j, "found", false, path, "found");
  f.found_by = static_cast<int>(optional_integer(j, "found_by", -1, path, "found_by"));
  if (f.found_by < -1 || f.found_by >= f.robots) throw InputError(path, "found_by", "not a robot of the team");
  const auto number = [&](const json& v, const std::string& field) { return finite_number(v, path, field); };
  f.search_time_s = number(j.value("search_time_s", json(0.0)), "search_time_s");
  if (j.contains("robot_path_m")) {
    const json& paths = sized_array(j, "robot_path_m", k, path, "file");
    for (std::size_t r = 0; r < k; ++r) f.robot_path_m.push_back(number(paths[r], "robot_path_m"));
  }
  if (!j.contains("steps") || !j.at("steps").is_array() || j.at("steps").empty())
    throw InputError(path, "steps", "missing or empty");
  const json& steps = j.at("steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!s.is_object()) throw InputError(path, where, "must be an object");
    search::TeamEpisodeStep r;
    r.time_s = number(s.value("t", json()), where + ".t");
    const json& poses = sized_array(s, "robots", k, path, where);
    const json& goals = sized_array(s, "goals", k, path, where);
    for (std::size_t q = 0; q < k; ++q) {
      const std::string at = where + ".robots[" + std::to_string(q) + "]";
      const std::array<double, 3> pose = finite_point(poses[q], 3, path, at);
      r.robots.push_back({pose[0], pose[1]});
      r.robot_headings_rad.push_back(pose[2]);
      const std::string goal_at = where + ".goals[" + std::to_string(q) + "]";
      if (!goals[q].is_number_integer()) throw InputError(path, goal_at, "must be a node id (-1: none)");
      const long long goal = goals[q].get<long long>();
      if (goal < -1 || goal >= static_cast<long long>(map.node_count()))
        throw InputError(path, goal_at, "node id out of range for this map");
      r.goals.emplace_back(static_cast<std::int32_t>(goal));
    }
    const std::array<double, 3> person = finite_point(s.value("person", json()), 2, path, where + ".person");
    r.person = {person[0], person[1]};
    const std::vector<float> w = read_node_weights(s, "belief_f32", map.node_count(), path, where);
    r.belief = search::Belief(static_cast<Eigen::Index>(w.size()));
    for (std::size_t n = 0; n < w.size(); ++n) r.belief[static_cast<Eigen::Index>(n)] = w[n];
    f.steps.push_back(std::move(r));
  }
  return f;
}

}  // namespace foresight::cli
