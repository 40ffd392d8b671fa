#pragma once
// `learn-habits --plot`: the learned habits over the map: the destinations
// (sized by how many track ends and stays they gather), an arrow per
// destination pair with a width growing with its transition probability,
// and the typical paths (line width by share of the pair's walks). PNG or
// SVG by the extension; written atomically.
#include <string>

#include "foresight/planning/learning/habit_learning.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::render {

void render_habit_plot(const CompiledMap& map, const LearnedHabits& habits, const std::string& title,
                       const std::string& path);

}  // namespace foresight::render
