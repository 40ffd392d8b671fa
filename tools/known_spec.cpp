#include "known_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "bench_cli.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight {

std::string known_scenario_path(const std::string& input) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(input, ec)) {
    const fs::path p = fs::path(input) / "scenario.yaml";
    if (!fs::exists(p, ec)) throw InputError(input, "", "folder has no scenario.yaml");
    return p.string();
  }
  if (!fs::exists(input, ec)) throw InputError(input, "", "no such file or folder");
  return input;
}

KnownEnvironmentSpec load_known_spec(const std::string& input, const std::optional<std::string>& fixed_start) {
  const std::string path = known_scenario_path(input);
  if (!is_scenario_file(path)) throw InputError(path, "map", "not a scenario file (chapter 4 needs destinations)");
  const Scenario sc = load_scenario(path);
  const LoadedMap map = load_map(sc.map_path, OctomapProjection{sc.octomap_z_min_m, sc.octomap_z_max_m, 0.0});
  KnownEnvironmentSpec spec;
  spec.name = cli::environment_name(path);
  spec.map = map.grid;
  spec.robot_radius_m = sc.parameters.robot.radius_m;
  spec.robot_speed_mps = sc.parameters.robot.speed_mps;
  spec.human_radius_m = sc.parameters.human.radius_m;
  spec.human_speed_min_mps = sc.parameters.human.speed_min_mps;
  spec.human_speed_max_mps = sc.parameters.human.speed_max_mps;
  for (const ScenarioDestination& d : sc.destinations) spec.locations.push_back({d.name, d.position});
  if (spec.locations.size() < 2) throw InputError(path, "destinations", "chapter 4 needs at least two locations");
  const auto named = [&](const std::string& name) {
    return std::any_of(spec.locations.begin(), spec.locations.end(),
                       [&](const KnownLocation& l) { return l.name == name; });
  };
  if (fixed_start) {
    if (!fixed_start->empty() && !named(*fixed_start)) {
      throw std::invalid_argument("'" + *fixed_start + "' is not a destination of " + path);
    }
    spec.fixed_start = *fixed_start;
  } else if (named("start")) {
    spec.fixed_start = "start";
  }
  return spec;
}

}  // namespace foresight
