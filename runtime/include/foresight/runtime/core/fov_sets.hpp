#pragma once
// The FOV sets used while driving: for each directed edge, the nodes of O_from
// inside the robot.fov_deg cone along the heading the robot leaves with (the
// first piece of the edge's path, or the straight segment; the start node
// included). Index 2e is u -> v of edge e, 2e + 1 is v -> u. Computed by the
// map compiler, and by tests that build maps by hand.
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

std::vector<std::vector<NodeId>> fov_sets_from_visibility(const CompiledMap& map);

}  // namespace foresight
