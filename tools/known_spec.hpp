#pragma once
// A chapter-4 environment from the user's files: an environment folder (its
// scenario.yaml) or a scenario.yaml, loaded with the scenario and map
// loaders of preprocess/ into the plain KnownEnvironmentSpec of planning/.
#include <optional>
#include <string>

#include "foresight/planning/learning/known_world.hpp"

namespace foresight {

// The scenario of an environment folder, or `input` itself; InputError when
// neither exists.
std::string known_scenario_path(const std::string& input);

// `fixed_start`: the location every trajectory starts at ("" = every ordered
// pair); unset = the location named "start" if there is one (Fig. 7a).
// Throws InputError for unreadable or invalid files and std::invalid_argument
// for a fixed start that is not a location.
KnownEnvironmentSpec load_known_spec(const std::string& input, const std::optional<std::string>& fixed_start);

}  // namespace foresight
