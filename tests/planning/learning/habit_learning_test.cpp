// Add-one smoothed transitions and the held-out log-likelihood.
#include "foresight/planning/learning/habit_learning.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight {
namespace {

TEST(HabitLearning, AddOneSmoothingRowsSumToOneWithAZeroDiagonal) {
  const std::vector<std::vector<int>> counts{{0, 3, 0}, {1, 0, 1}, {0, 0, 0}};
  const auto p = smoothed_transitions(counts);
  EXPECT_DOUBLE_EQ(p[0][1], 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(p[0][2], 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(p[1][0], 0.5);
  EXPECT_DOUBLE_EQ(p[2][0], 0.5);  // an unseen row is uniform
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(p[a][a], 0.0);
    EXPECT_NEAR(p[a][0] + p[a][1] + p[a][2], 1.0, 1e-12);
  }
  EXPECT_TRUE(smoothed_transitions({{0}})[0][0] == 0.0);
}

TEST(HabitLearning, LeaveOneOutAlphaSmoothsFewOrEvenWalksMoreThanManyConsistentOnes) {
  // Many walks that always take the same next destination: little smoothing.
  EXPECT_EQ(leave_one_out_alpha({{0, 40, 0}, {40, 0, 0}, {0, 40, 0}}), 0.25);
  // Walks spread evenly: as much smoothing as the grid has.
  EXPECT_EQ(leave_one_out_alpha({{0, 10, 10}, {10, 0, 10}, {10, 10, 0}}), 64.0);
  EXPECT_EQ(leave_one_out_alpha({{0}}), 1.0);
  const auto p = smoothed_transitions({{0, 2, 0}, {1, 0, 1}, {0, 0, 0}}, 0.5);
  EXPECT_DOUBLE_EQ(p[0][1], 2.5 / 3.0);
}

TEST(HabitLearning, MeanLogLikelihoodSkipsUnlabelledWalks) {
  const std::vector<std::vector<double>> p{{0.0, 0.25, 0.75}, {0.5, 0.0, 0.5}, {1.0, 0.0, 0.0}};
  EXPECT_NEAR(mean_log_likelihood(p, {{0, 2}, {1, 0}, {-1, 2}}), (std::log(0.75) + std::log(0.5)) / 2.0, 1e-12);
  EXPECT_NEAR(mean_log_likelihood(p, {{2, 1}}), std::log(1e-9), 1e-9);  // zero floored
  EXPECT_EQ(mean_log_likelihood(p, {}), 0.0);
}

TEST(HabitLearning, BadOptionsAreNamed) {
  HabitOptions o;
  o.cluster_radius_m = 0.0;
  const CompiledMap empty;
  EXPECT_THROW(learn_habits(empty, WalkRecording{}, o), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
