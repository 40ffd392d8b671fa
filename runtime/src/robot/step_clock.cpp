#include "foresight/runtime/robot/step_clock.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace foresight::robot {

namespace {
// Clock readings this close count as equal (a cycle stamped with the step's time).
constexpr double kSameTimeS = 1e-9;
}  // namespace

StepClock::StepClock(double step_s) : step_s_(step_s) {
  if (!(std::isfinite(step_s) && step_s > 0.0)) throw std::invalid_argument("StepClock: step_s must be > 0");
}

StepClock::Tick StepClock::tick(double now_s) {
  if (have_now_ && now_s < last_now_s_ - kSameTimeS) {
    // Keep elapsed_s where it was: the session must never see time run backwards.
    if (started_) origin_s_ = now_s - elapsed_s(last_now_s_);
    last_now_s_ = now_s;
    return Tick::kJumpedBack;
  }
  have_now_ = true;
  last_now_s_ = now_s;
  if (!started_) return Tick::kStepDue;
  return elapsed_s(now_s) >= static_cast<double>(step_ + 1) * step_s_ - kSameTimeS ? Tick::kStepDue
                                                                                   : Tick::kBetweenSteps;
}

void StepClock::step_taken(double now_s) {
  if (!started_) {
    started_ = true;
    origin_s_ = now_s;
    step_ = 0;
    return;
  }
  // The session counts round(elapsed_s / dt) steps: a late cycle catches up.
  step_ = std::max(step_ + 1, static_cast<std::int64_t>(std::llround(elapsed_s(now_s) / step_s_)));
}

void StepClock::restart() {
  started_ = false;
  origin_s_ = 0.0;
  step_ = 0;
}

double StepClock::elapsed_s(double now_s) const { return started_ ? std::max(0.0, now_s - origin_s_) : 0.0; }

}  // namespace foresight::robot
