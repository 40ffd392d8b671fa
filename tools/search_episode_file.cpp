#include "search_episode_file.hpp"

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

constexpr const char* kFormat = "foresight-search-episode";

}  // namespace

json search_episode_json(const CompiledMap& map, const SearchEpisodeFile& e) {
  json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["artifact_crc32"] = artifact_checksum(map);
  j["environment"] = e.environment;
  j["method"] = e.method;
  j["run"] = e.run;
  j["seed"] = e.seed;
  j["found"] = e.found;
  j["search_time_s"] = fixed_number(e.search_time_s, 2);
  json steps = json::array();
  for (const search::EpisodeStep& s : e.steps) {
    const std::vector<float> belief(s.belief.data(), s.belief.data() + s.belief.size());
    steps.push_back(
        {{"t", fixed_number(s.time_s, 2)},
         {"robot", {fixed_number(s.robot.x_m, 3), fixed_number(s.robot.y_m, 3), fixed_number(s.robot_heading_rad, 4)}},
         {"person", {fixed_number(s.person.x_m, 3), fixed_number(s.person.y_m, 3)}},
         {"rotating", s.rotating},
         {"goal", s.goal.value},
         {"belief_f32", render::pack_f32(belief)}});
  }
  j["steps"] = steps;
  return j;
}

SearchEpisodeFile read_search_episode(const CompiledMap& map, const std::string& path) {
  const json j = read_json_file(path);
  require_format(j, kFormat, path, "a search episode (write one with find-bench --episode-json)");
  SearchEpisodeFile f;
  f.environment = optional_string(j, "environment", "?", path, "environment");
  f.method = optional_string(j, "method", "?", path, "method");
  f.run = optional_integer(j, "run", 0, path, "run");
  const long long seed = optional_integer(j, "seed", 0, path, "seed");
  f.seed = static_cast<std::uint64_t>(seed);
  f.found = optional_bool(j, "found", false, path, "found");
  f.artifact_crc32 = optional_checksum(j, "artifact_crc32", path);
  const auto number = [&](const json& v, const std::string& field) { return finite_number(v, path, field); };
  f.search_time_s = number(j.value("search_time_s", json(0.0)), "search_time_s");
  if (!j.contains("steps") || !j.at("steps").is_array() || j.at("steps").empty())
    throw InputError(path, "steps", "missing or empty");
  const json& steps = j.at("steps");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!s.is_object()) throw InputError(path, where, "must be an object");
    search::EpisodeStep r;
    r.time_s = number(s.value("t", json()), where + ".t");
    const std::array<double, 3> robot = finite_point(s.value("robot", json()), 3, path, where + ".robot");
    r.robot = {robot[0], robot[1]};
    r.robot_heading_rad = robot[2];
    const std::array<double, 3> person = finite_point(s.value("person", json()), 2, path, where + ".person");
    r.person = {person[0], person[1]};
    r.rotating = optional_bool(s, "rotating", false, path, where + ".rotating");
    const long long goal = optional_integer(s, "goal", -1, path, where + ".goal");
    if (goal < -1 || goal >= static_cast<long long>(map.node_count()))
      throw InputError(path, where + ".goal", "node id out of range for this map");
    r.goal = NodeId(static_cast<std::int32_t>(goal));
    const std::vector<float> w = read_node_weights(s, "belief_f32", map.node_count(), path, where);
    r.belief = search::Belief(static_cast<Eigen::Index>(w.size()));
    for (std::size_t k = 0; k < w.size(); ++k) r.belief[static_cast<Eigen::Index>(k)] = w[k];
    f.steps.push_back(std::move(r));
  }
  return f;
}

}  // namespace foresight::cli
