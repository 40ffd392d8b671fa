#pragma once
// The scenario file (docs/maps-and-scenarios.md): which map, the robot's and the person's
// bodies and habits, sensor model and graph settings. Loaded and validated once.
#include <string>
#include <vector>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

struct ScenarioDestination {
  std::string name;
  Point2 position;
};

struct ScenarioTransition {
  std::string from, to;
  double probability = 0.0;
};

struct ScenarioPath {
  std::string from, to;
  double weight = 1.0;
  std::vector<Point2> points;
};

struct Scenario {
  std::string source_path;  // the scenario YAML (empty when built from a bare map)
  std::string map_path;     // resolved path of the map (.yaml, .bt or .ot)
  std::string text;         // raw scenario text, hashed into the artifact
  AgentParameters parameters;
  double octomap_z_min_m = 0.0;  // for OctoMap maps: height band
  double octomap_z_max_m = 2.0;
  std::vector<ScenarioDestination> destinations;
  std::vector<ScenarioTransition> transitions;
  std::vector<ScenarioPath> paths;
  std::string trajectories_path;  // resolved; empty when absent
};

// Parses and validates a scenario.yaml. Unknown keys, wrong types and out of
// range values throw InputError(file, "robot.radius_m", "must be > 0").
Scenario load_scenario(const std::string& yaml_path);

// A scenario with default parameters for a bare map (map.yaml, .bt, .ot).
Scenario default_scenario(const std::string& map_path);

// cleanup.unknown_speck_area_m2 when the scenario does not set it: an
// OctoMap's height band leaves unobserved columns inside rooms
// (kUnknownSpeckAreaOctomapM2); a ROS map keeps its unknown cells (0).
double default_unknown_speck_area_m2(const std::string& map_path);

// True if the YAML file looks like a scenario (has a `map` key) rather than a
// ROS map (has `image`). Throws InputError if it cannot be read or parsed.
bool is_scenario_file(const std::string& yaml_path);

}  // namespace foresight
