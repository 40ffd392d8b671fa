#pragma once
// Maps a robot's control loop, cycling at any rate on the robot's clock (ROS
// time, simulated or not), onto the session's steps. A session predicts its
// belief once per step and takes a negative observation at every call, so
// a 10 Hz loop must not call step() ten times per step: the clock says when
// one is due (the first at the first cycle, then one per step_seconds()),
// and counts elapsed_s from that first step. When the robot's clock jumps
// backwards (a bag restarting) it re-bases, so elapsed_s goes on from where
// it was and never runs backwards.
#include <cstdint>

namespace foresight::robot {

class StepClock {
 public:
  enum class Tick : std::uint8_t {
    kBetweenSteps = 0,  // nothing due
    kStepDue = 1,       // call the session now
    kJumpedBack = 2,    // the clock went backwards: re-based, nothing due this cycle
  };

  // One step lasts step_s (> 0).
  explicit StepClock(double step_s);

  // A cycle at now_s.
  Tick tick(double now_s);
  // The session was stepped at now_s (after kStepDue): the next step is due
  // one step later (on the grid of whole steps since the first).
  void step_taken(double now_s);
  // Before the first step again (a fresh session).
  void restart();

  bool started() const { return started_; }
  // Since the first step, on the re-based clock; 0 before it.
  double elapsed_s(double now_s) const;
  // The step index of the last step taken: round(elapsed_s / step_s).
  std::int64_t step() const { return step_; }
  double step_seconds() const { return step_s_; }

 private:
  double step_s_;
  bool started_ = false;
  double origin_s_ = 0.0;  // the time of elapsed 0
  bool have_now_ = false;
  double last_now_s_ = 0.0;
  std::int64_t step_ = 0;
};

}  // namespace foresight::robot
