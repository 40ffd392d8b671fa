#pragma once
// The middleware-free core of a robot node: timestamped robot poses and
// person detections in, one session step per step out, and between steps
// the last decision's path re-anchored where the robot stands. A ROS node
// (ros/src/, docs/ros.md) is a thin shell around it: it looks up transforms,
// converts messages and calls add_pose / add_detections / tick once per
// cycle; a ROS 2 node or a behaviour-tree leaf would do the same.
//
// How a loop of any rate (10 Hz) maps onto the session's steps (1.5 s on
// find1):
//  * one step per step_seconds(): the first at the first cycle with a fresh
//    pose, elapsed_s 0 there (StepClock, step_clock.hpp);
//  * the step's Observation: the pose of that cycle; `person` the latest
//    detection of the period (a period with a detection is a step with a
//    detection); `observed_nodes` what the detector really looked at: the
//    union, over the period's detection messages, of the nodes in the camera
//    cone from the robot's pose at each message's stamp, and after an
//    observe step in which the robot turned, its whole visibility set. An
//    empty array is "looked, saw nobody"; a period without any message is a
//    look from the step's pose (no_detections_means_nobody, default) or
//    none;
//  * the detection range: the session runs on the map cut to it
//    (detection_range.hpp), so it plans for the detector the robot has and
//    counts only what that detector can see;
//  * rotated_last_step: the last decision was kObserve (the step was spent
//    on it). Whether the robot really turned decides only the nodes counted
//    as seen, so a robot that does not turn does not stall the plan;
//  * between steps: the last decision's path from the robot's position on
//    (path_ahead.hpp); while following, cut standoff_m before the person;
//    a robot that stands (observe, wait, finished) gets {position};
//  * bad input (non-finite poses, detections outside the map, poses older
//    than max_pose_age_s, the clock jumping backwards, observations the
//    session refuses) is dropped and counted (LoopState::rejected); nothing
//    throws after creation.
//
// A loop is a value (movable, not copyable); one loop is not to be used from
// two threads at once.
#include <memory>
#include <optional>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/core/robot_pose.hpp"
#include "foresight/runtime/robot/loop_options.hpp"
#include "foresight/runtime/robot/loop_state.hpp"
#include "foresight/runtime/robot/rejected_input.hpp"

namespace foresight::robot {

// What the robot should do after a cycle.
struct LoopOutput {
  bool has_pose = false;  // the cycle had a fresh pose: `pose`, `path` and `goal` are valid
  bool stepped = false;   // the session was stepped in this cycle
  RobotPose pose;
  // The way to drive, first point at the robot; {position} while standing.
  std::vector<Point2> path;
  // path.back() with the heading of the path's last segment; none while
  // standing.
  std::optional<RobotPose> goal;
  // The goal differs from the last cycle's (moved by more than 5 cm, or
  // appeared or went away): send it to the navigation stack, or cancel.
  bool goal_changed = false;
  // While observing: turn in place at 2π / robot.rotate_s (rad/s, counter-
  // clockwise); else 0.
  double turn_rate_radps = 0.0;
};

// What the session believes about the person, for display.
struct BeliefSnapshot {
  // Searching and re-finding: P(person at node k), one entry per map node.
  std::vector<double> node_probability;
  // Following: the particle filter's particles (map frame) and weights.
  std::vector<Point2> particles;
  std::vector<double> particle_weights;
};

class RobotLoop {
 public:
  // A loop on a loaded map (which must outlive it), with the Q-tables for
  // follow (may be null: the heuristic rule) and assist (required).
  // SessionError for bad options or tables that do not fit the map. When
  // the detection range is shorter than the map's, the loop keeps its own
  // copy of the map cut to it (map() is that copy).
  static RobotLoop create(const CompiledMap& map, const RobotLoopOptions& options,
                          std::shared_ptr<const QTableFile> tables = nullptr);
  // Loads options.artifact_path and options.policy_path (ArtifactError,
  // QTableFileError naming the file) and keeps the map.
  static RobotLoop load(const RobotLoopOptions& options);

  RobotLoop(RobotLoop&&) noexcept;
  RobotLoop& operator=(RobotLoop&&) noexcept;
  ~RobotLoop();

  // The robot's pose in the map frame at stamp_s (the latest transform).
  void add_pose(double stamp_s, const RobotPose& pose);
  // A detector's message at stamp_s: the robot's pose at that stamp and the
  // people it saw there, in the map frame (empty: looked, saw nobody). Of
  // several people the one nearest the last detection (else the robot) is
  // the person. A message with a non-finite pose is dropped; people outside
  // the map are dropped one by one.
  void add_detections(double stamp_s, const RobotPose& robot_at_stamp, const std::vector<Point2>& people);
  // An input the caller refused itself (a frame it cannot transform).
  void reject(RejectedInput input);

  // One cycle at now_s (the robot's clock, seconds).
  LoopOutput tick(double now_s);
  // The caller's whole cycle took cycle_s (tick and its own work).
  void record_cycle(double cycle_s);
  // A fresh session: same map, model and options; the counters stay.
  void reset();

  const LoopState& state() const;
  // The last decision (a default kWait before the first step).
  const Decision& decision() const;
  BeliefSnapshot belief() const;
  const CompiledMap& map() const;
  const RobotLoopOptions& options() const;
  double step_seconds() const;
  double detection_range_m() const;

 private:
  struct State;
  explicit RobotLoop(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace foresight::robot
