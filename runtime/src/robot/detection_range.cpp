#include "foresight/runtime/robot/detection_range.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "foresight/runtime/core/fov_sets.hpp"
#include "foresight/runtime/core/session_error.hpp"

namespace foresight::robot {

double effective_detection_range_m(const CompiledMap& map, std::optional<double> requested) {
  const double compiled_m = map.parameters.robot.range_m;
  if (!requested) return std::min(kDefaultDetectionRangeM, compiled_m);
  const double r = *requested;
  if (!(r > 0.0 && std::isfinite(r)))
    throw SessionError("RobotLoop", "options.detection_range_m", std::to_string(r) + " must be > 0 and finite");
  if (r > compiled_m)
    throw SessionError("RobotLoop", "options.detection_range_m",
                       std::to_string(r) + " exceeds the map's robot.range_m " + std::to_string(compiled_m) +
                           " (its visibility sets end there; compile with a longer range)");
  return r;
}

CompiledMap with_detection_range(const CompiledMap& map, double range_m) {
  CompiledMap out = map;
  out.parameters.robot.range_m = range_m;
  for (std::size_t k = 0; k < out.visible_nodes.size() && k < out.node_count(); ++k) {
    std::vector<NodeId> kept;
    for (NodeId j : out.visible_nodes[k]) {
      if (j.index() == k || distance_m(out.nodes[k].position, out.nodes[j.index()].position) <= range_m)
        kept.push_back(j);
    }
    out.visible_nodes[k] = std::move(kept);
  }
  if (!out.fov_nodes.empty()) out.fov_nodes = fov_sets_from_visibility(out);
  return out;
}

}  // namespace foresight::robot
