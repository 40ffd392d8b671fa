#pragma once
// How far the robot's person detector sees, and the map as the session must
// see it for that detector. A session plans search locations with the
// compiled visibility sets (O_k within robot.range_m) and counts the nodes in
// view as looked at; when the real detector sees less far, the robot is sent
// to places that see a room from afar, does not detect the person there, and
// is sent there again. A loop therefore runs its session on the map as if
// compiled for the detector's range.
#include <optional>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight::robot {

// The range a loop assumes when none is given. Chosen on the calibration
// maps data/find2 and data/find3 (never find1, the ROS test's map) among 2,
// 3, 4, 5 and 10 m, for detectors that see 3, 5 and 10 m: planning for 2 m
// or 3 m found every standing person with every detector, 2 m with the
// shorter mean search; assuming more than the detector sees missed up to 94
// of 120 (docs/ros.md, "The detection range", written by
// scripts/calibrate-detection-range.sh).
constexpr double kDefaultDetectionRangeM = 2.0;

// The range a loop runs with: `requested`, or kDefaultDetectionRangeM; never
// more than the map's robot.range_m (its visibility sets end there).
// SessionError ("RobotLoop", "options.detection_range_m") for a requested
// range that is not positive and finite or exceeds the map's.
double effective_detection_range_m(const CompiledMap& map, std::optional<double> requested);

// `map` as `foresight compile` would have made it with robot.range_m =
// range_m (<= the map's): O_k cut to the nodes within range_m of node k (k
// itself kept), the FOV sets recomputed from them, the sensor's range set.
// Visibility polygons do not depend on the range and stay.
CompiledMap with_detection_range(const CompiledMap& map, double range_m);

}  // namespace foresight::robot
