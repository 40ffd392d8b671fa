// Add-one smoothed transitions, their balancing and the held-out log-likelihood.
#include "foresight/planning/learning/habit_learning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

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

// Sinkhorn-Knopp: rows and columns sum to 1, the diagonal stays 0, the
// stationary distribution is uniform, and the cross-ratios (what a row and
// a column scaling cannot change: which next destinations people prefer
// relative to each other) are those of the counted matrix.
TEST(HabitLearning, BalancedTransitionsAreDoublyStochasticWithTheCountedCrossRatios) {
  const auto counted = smoothed_transitions({{0, 9, 1, 2}, {3, 0, 0, 1}, {5, 6, 0, 0}, {0, 0, 1, 0}});
  const auto p = balanced_transitions(counted);
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t a = 0; a < 4; ++a) {
    double row = 0.0, column = 0.0;
    for (std::size_t b = 0; b < 4; ++b) {
      row += p[a][b];
      column += p[b][a];
    }
    EXPECT_NEAR(row, 1.0, 1e-15);
    EXPECT_NEAR(column, 1.0, 1e-10);
    EXPECT_EQ(p[a][a], 0.0);
  }
  // pi = (1/4, ...) is stationary: pi P = pi.
  for (std::size_t b = 0; b < 4; ++b) {
    double next = 0.0;
    for (std::size_t a = 0; a < 4; ++a) next += 0.25 * p[a][b];
    EXPECT_NEAR(next, 0.25, 1e-10);
  }
  const auto cross = [](const std::vector<std::vector<double>>& m, int a, int b, int c, int e) {
    return m[a][b] * m[c][e] / (m[a][e] * m[c][b]);
  };
  EXPECT_NEAR(cross(p, 0, 1, 2, 3), cross(counted, 0, 1, 2, 3), 1e-9);
  EXPECT_NEAR(cross(p, 1, 2, 3, 0), cross(counted, 1, 2, 3, 0), 1e-9);
  EXPECT_NEAR(cross(p, 3, 1, 2, 0), cross(counted, 3, 1, 2, 0), 1e-9);
  // Preferences survive: from 0, destination 1 stays the most likely.
  EXPECT_GT(p[0][1], p[0][2]);
  EXPECT_GT(p[0][1], p[0][3]);
  // Already doubly stochastic: unchanged.
  const std::vector<std::vector<double>> even{{0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}};
  const auto same = balanced_transitions(even);
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t b = 0; b < 3; ++b) EXPECT_NEAR(same[a][b], even[a][b], 1e-15);
  }
  EXPECT_NEAR(balanced_transitions({{0, 1}, {1, 0}})[0][1], 1.0, 1e-15);
  EXPECT_THROW(balanced_transitions({{0, 1}, {1}}), std::invalid_argument);
  EXPECT_THROW(balanced_transitions({{0, 1, 0}, {0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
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
