#pragma once
// A stand-in robot for a RobotLoop, for tests and calibration (like
// search::drive_toward for a session): it cycles the loop every cycle_s,
// drives the loop's path at speed_mps with its heading along the motion,
// turns in place at the loop's turn rate when `turns`, and its detector
// reports at every cycle the person within detect_m and in grid line of
// sight, all round (an empty report otherwise).
#include <cstdint>

#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/core/robot_pose.hpp"
#include "foresight/runtime/robot/robot_loop.hpp"

namespace foresight::robot {

struct SimulatedRobotOptions {
  double cycle_s = 0.1;  // a 10 Hz loop
  double speed_mps = 1.0;
  double detect_m = 3.0;
  bool turns = true;  // carries out observe steps (else stands through them)
};

// The pose after one cycle of doing what `out` says.
RobotPose drive_one_cycle(const RobotPose& pose, const LoopOutput& out, const SimulatedRobotOptions& options);

struct LoopEpisodeResult {
  bool found = false;  // finished with a detection (reason kNone)
  double elapsed_s = 0.0;
  GiveUpReason reason = GiveUpReason::kNone;
  std::uint64_t cycles = 0;
};

// Runs `loop` (fresh, or reset) from `start` with a person standing at
// `person` until the session finishes or limit_s of loop time have passed;
// the loop's clock starts at t0_s.
LoopEpisodeResult run_loop_episode(RobotLoop& loop, const RobotPose& start, Point2 person, double limit_s,
                                   const SimulatedRobotOptions& options = {}, double t0_s = 0.0);

}  // namespace foresight::robot
