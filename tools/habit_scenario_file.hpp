#pragma once
// The scenario YAML `learn-habits` writes: the input scenario's settings
// (robot, sensor, graph, ...) unchanged, or defaults for a bare map, with the
// learned destinations, transitions, typical paths and the person's speed
// and waits put in. A comment header names the recordings it was learned
// from. `compile`, `find-bench` and `follow-train` read it unchanged.
#include <string>
#include <vector>

#include "foresight/planning/learning/habit_learning.hpp"

namespace foresight::cli {

struct HabitScenarioInputs {
  std::string input_path;          // the scenario.yaml or map given to learn-habits
  bool input_is_scenario = false;  // else a bare map file
  std::string output_path;         // where the YAML goes (its folder anchors `map:`)
  std::vector<std::string> trajectory_files;
  std::string selection;  // which tracks were used, when not all ("tracks starting before 180 s")
  HabitOptions options;
};

// The YAML text. Throws InputError when the input scenario cannot be re-read.
std::string habit_scenario_yaml(const HabitScenarioInputs& in, const LearnedHabits& habits);

// Probabilities rounded to `decimals` whose sum stays exactly 1 (the largest
// entry takes the rounding remainder), so a reader's row-sum check passes.
std::vector<double> rounded_row(const std::vector<double>& row, int decimals);

}  // namespace foresight::cli
