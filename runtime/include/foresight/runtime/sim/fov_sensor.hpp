#pragma once
// The robot's person detector in simulation (dissertation 6.5.1): a camera
// with a horizontal opening angle of robot.fov_deg (58° for an ASUS Xtion) and
// a view distance of robot.range_m (10 m), blind behind walls and dynamic
// obstacles, and missing a person in view with a false-negative probability
// that grows linearly from sensor.false_negative_near (distance 0) to
// sensor.false_negative_far (distance range_m). No false positives.
//
// Free functions over plain values; nothing here keeps state, so concurrent
// calls are safe (the Rng& overload mutates only the generator passed in).
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/false_negative_model.hpp"
#include "foresight/runtime/core/robot_pose.hpp"
#include "foresight/runtime/sim/disc.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::sim {

// Robot pose in the map frame (core/robot_pose.hpp).
using RobotPose = foresight::RobotPose;

// kCone: the fov_deg cone around the heading (driving, waiting).
// kFullRotation: all around, for a step spent in a 360° observation action.
enum class ViewMode : std::uint8_t { kCone = 0, kFullRotation = 1 };

// Why a person is or is not detected; the first failing test in this order.
enum class Detection : std::uint8_t {
  kSeen = 0,
  kOutOfRange = 1,         // farther than range_m
  kOutsideCone = 2,        // outside the fov_deg cone (kCone only)
  kBlockedByWall = 3,      // grid_line_of_sight fails
  kBlockedByObstacle = 4,  // the line of sight hits an obstacle disc
  kFalseNegative = 5,      // in view, but the detector missed
};

const char* to_string(Detection detection);

// The linear false-negative model lives in false_negative_model.hpp.
using foresight::false_negative_probability;

// Geometry only: kSeen when a person at `target` is in view (range, cone,
// walls, obstacles), never kFalseNegative.
Detection visibility_of(const RobotPose& robot, Point2 target, const std::vector<Disc>& obstacles,
                        const CompiledMap& map, ViewMode mode);

// Geometry plus the false-negative model with a given uniform draw u in
// [0, 1): a person in view is missed when u < false_negative_probability.
// Passing the same u to every method of a paired comparison gives them the
// same sensor noise.
Detection detect_person(const RobotPose& robot, Point2 person, const std::vector<Disc>& obstacles,
                        const CompiledMap& map, ViewMode mode, double noise_u);

// As detect_person, drawing u from `rng`; draws exactly one number per call,
// whatever the outcome, so the stream does not depend on the geometry.
bool sees_person(const RobotPose& robot, Point2 person, const std::vector<Disc>& obstacles, const CompiledMap& map,
                 ViewMode mode, Rng& rng);

struct NodesInViewOptions {
  // Also require grid_line_of_sight from the robot's actual position to each
  // node (the compiled sets are computed from node positions). Always on when
  // the map carries no visibility sets.
  bool check_grid_line_of_sight = false;
};

// Graph nodes currently in view, sorted by id, for the HMM's negative
// observation update (Eq. 33): the compiled 360° visibility set O_k of the
// robot's node k = map.node_at(robot), kept if within range_m of the robot's
// actual position, inside the cone (kCone) and not hidden by an obstacle
// disc. A map without visibility sets falls back to all nodes with grid line
// of sight. Empty when the robot is not on a mapped cell.
std::vector<NodeId> nodes_in_view(const RobotPose& robot, const std::vector<Disc>& obstacles, const CompiledMap& map,
                                  ViewMode mode, const NodesInViewOptions& options = {});

}  // namespace foresight::sim
