#include "foresight/runtime/robot/step_clock.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace foresight::robot {
namespace {

using Tick = StepClock::Tick;

// A 10 Hz loop on a 1.5 s step: one step every 15 cycles, the first at the first cycle.
TEST(StepClockTest, OneStepPerStepAtTenHertz) {
  StepClock clock(1.5);
  int steps = 0;
  for (int k = 0; k <= 300; ++k) {
    const double now_s = 100.0 + 0.1 * k;
    if (clock.tick(now_s) == Tick::kStepDue) {
      clock.step_taken(now_s);
      EXPECT_EQ(k % 15, 0) << "cycle " << k;
      EXPECT_EQ(clock.step(), steps);
      ++steps;
    }
  }
  EXPECT_EQ(steps, 21);  // 0, 1.5, ..., 30 s
  EXPECT_NEAR(clock.elapsed_s(130.0), 30.0, 1e-9);
}

// A loop that falls behind steps once and counts the steps that passed, as the session does.
TEST(StepClockTest, ALateCycleCatchesUp) {
  StepClock clock(1.5);
  ASSERT_EQ(clock.tick(0.0), Tick::kStepDue);
  clock.step_taken(0.0);
  EXPECT_EQ(clock.tick(1.4), Tick::kBetweenSteps);
  ASSERT_EQ(clock.tick(4.6), Tick::kStepDue);  // three steps later
  clock.step_taken(4.6);
  EXPECT_EQ(clock.step(), 3);
  EXPECT_EQ(clock.tick(5.9), Tick::kBetweenSteps);
  EXPECT_EQ(clock.tick(6.0), Tick::kStepDue);
}

// A bag restarting: elapsed_s goes on from where it was, and the next step is one step after the last.
TEST(StepClockTest, ABackwardJumpRebasesWithoutRunningBackwards) {
  StepClock clock(1.5);
  clock.tick(50.0);
  clock.step_taken(50.0);
  ASSERT_EQ(clock.tick(51.5), Tick::kStepDue);
  clock.step_taken(51.5);
  EXPECT_EQ(clock.tick(52.0), Tick::kBetweenSteps);
  EXPECT_EQ(clock.tick(10.0), Tick::kJumpedBack);
  EXPECT_NEAR(clock.elapsed_s(10.0), 2.0, 1e-9);
  EXPECT_EQ(clock.tick(10.9), Tick::kBetweenSteps);
  EXPECT_EQ(clock.tick(11.0), Tick::kStepDue);  // elapsed 3.0 = step 2
  clock.step_taken(11.0);
  EXPECT_EQ(clock.step(), 2);
  EXPECT_EQ(clock.tick(11.0), Tick::kBetweenSteps);  // the same time again is no jump
}

TEST(StepClockTest, RestartBeginsAgainAtTheNextCycle) {
  StepClock clock(1.5);
  clock.tick(3.0);
  clock.step_taken(3.0);
  clock.restart();
  EXPECT_FALSE(clock.started());
  EXPECT_EQ(clock.tick(3.2), Tick::kStepDue);
  clock.step_taken(3.2);
  EXPECT_EQ(clock.elapsed_s(4.7), 1.5);
  EXPECT_THROW(StepClock(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::robot
