// The softened-MDP predictor (Eq. 19-27): soft value iteration against
// values computed by hand, the destination posterior of Eq. 23 and the
// i-step prediction of Eq. 27.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "foresight/runtime/known/soft_mdp.hpp"

#include "runtime/known/known_test_maps.hpp"

namespace foresight::known {
namespace {

// 3 x 3 cells of 1 m, goal in the middle, no obstacle term, θ_len = 3 per m:
// straight moves and staying earn -3, diagonal moves -3√2. With Z = e^V the
// soft Bellman equations are linear; by symmetry corners share Z_c and edge
// cells Z_e:
//   corner: Z_c = s Z_c + 2 o Z_e + d              (stay, two edges, the goal diagonally)
//   edge:   Z_e = s Z_e + 2 o Z_c + 2 d Z_e + o    (stay, two corners, two edges diagonally, the goal)
// so  Z_e = (o + 2 o d / (1 - s)) / ((1 - s - 2d) - 4 o² / (1 - s)),  Z_c = (2 o Z_e + d) / (1 - s).
TEST(KnownSoftMdp, ValueIterationOnThreeByThreeMatchesHandValues) {
  const GridWorld grid =
      GridWorld::build(test::free_room(3.0, 3.0, 0.1), 0.2, GridWorld::CellRule::kAnywhere, {1.0, 0.03});
  const int goal = grid.index({1, 1});
  const SoftMdp mdp = SoftMdp::build(grid, {goal}, {3.0, 0.0, 1.0});
  const double s = std::exp(-3.0), o = std::exp(-3.0), d = std::exp(-3.0 * std::sqrt(2.0));
  const double z_e = (o + 2.0 * o * d / (1.0 - s)) / ((1.0 - s - 2.0 * d) - 4.0 * o * o / (1.0 - s));
  const double z_c = (2.0 * o * z_e + d) / (1.0 - s);
  EXPECT_DOUBLE_EQ(mdp.value(0, goal), 0.0);
  for (const GridCell c : {GridCell{0, 0}, GridCell{2, 0}, GridCell{0, 2}, GridCell{2, 2}}) {
    EXPECT_NEAR(mdp.value(0, grid.index(c)), std::log(z_c), 1e-9);
  }
  for (const GridCell c : {GridCell{1, 0}, GridCell{0, 1}, GridCell{2, 1}, GridCell{1, 2}}) {
    EXPECT_NEAR(mdp.value(0, grid.index(c)), std::log(z_e), 1e-9);
  }
  // Dominated by the shortest paths: a corner is one diagonal step or two
  // straight steps from the goal, an edge one straight step (or a stay and a
  // step, or one of four two-step paths with a diagonal).
  EXPECT_NEAR(std::log(z_c), std::log(std::exp(-3.0 * std::sqrt(2.0)) + 2.0 * std::exp(-6.0)), 0.1);
  EXPECT_NEAR(std::log(z_e), std::log(std::exp(-3.0) + std::exp(-6.0) + 4.0 * std::exp(-3.0 - 3.0 * std::sqrt(2.0))),
              0.05);
  // The soft policy is a distribution.
  for (int c = 0; c < grid.cell_count(); ++c) {
    double sum = 0.0;
    for (int a = 0; a < kActionCount; ++a) sum += mdp.policy(0, c, a);
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(KnownSoftMdp, DivergingRewardsAreRejected) {
  const GridWorld grid =
      GridWorld::build(test::free_room(3.0, 3.0, 0.1), 0.2, GridWorld::CellRule::kAnywhere, {1.0, 0.03});
  // e^{-0.1} per action: the soft sum over ever longer paths grows without bound.
  EXPECT_THROW(SoftMdp::build(grid, {grid.index({1, 1})}, {0.1, 0.0, 1.0}, {500, 1e-10}), std::invalid_argument);
  EXPECT_THROW(SoftMdp::build(grid, {99}, {3.0, 0.0, 1.0}), std::invalid_argument);
}

class KnownPosterior : public ::testing::Test {
 protected:
  // 4.8 x 3.6 m at 0.6 m cells; start bottom middle, destinations top left and top right.
  KnownPosterior()
      : grid_(GridWorld::build(test::free_room(4.8, 3.6, 0.03), 0.2, GridWorld::CellRule::kAnywhere)),
        left_(grid_.index({0, 5})),
        right_(grid_.index({7, 5})),
        mdp_(SoftMdp::build(grid_, {left_, right_}, {4.0, 0.1, 0.8})) {}
  GridWorld grid_;
  int left_, right_;
  SoftMdp mdp_;
};

TEST_F(KnownPosterior, MovesTowardTheDestinationAStraightPrefixPointsAt) {
  const std::vector<double> prior{0.5, 0.5};
  std::vector<int> prefix{grid_.index({3, 0})};
  std::vector<double> p = mdp_.destination_posterior(prefix, prior);
  EXPECT_NEAR(p[0], 0.5, 1e-12);  // nothing observed yet: the prior
  double last = p[1];
  // Walk diagonally up and to the right: the right destination gains every step.
  for (int k = 1; k <= 4; ++k) {
    prefix.push_back(grid_.index({3 + k, k}));
    p = mdp_.destination_posterior(prefix, prior);
    EXPECT_NEAR(p[0] + p[1], 1.0, 1e-12);
    EXPECT_GT(p[1], last) << "step " << k;
    last = p[1];
  }
  EXPECT_GT(p[1], 0.95);
  // The prediction three steps ahead lies toward (or at) the right destination.
  const int predicted = mdp_.predict_cell(prefix.back(), p, 3);
  EXPECT_GE(grid_.cell(predicted).x, 6);
  EXPECT_EQ(grid_.cell(predicted).y, 5);
}

TEST_F(KnownPosterior, PriorsWeighAndZeroPriorsExclude) {
  const std::vector<int> prefix{grid_.index({3, 0}), grid_.index({3, 1})};  // straight up: ambiguous
  const std::vector<double> p = mdp_.destination_posterior(prefix, {0.8, 0.2});
  EXPECT_GT(p[0], p[1]);
  const std::vector<double> only_right = mdp_.destination_posterior(prefix, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(only_right[0], 0.0);
  EXPECT_DOUBLE_EQ(only_right[1], 1.0);
  EXPECT_THROW(mdp_.destination_posterior({}, {0.5, 0.5}), std::invalid_argument);
  EXPECT_THROW(mdp_.destination_posterior(prefix, {1.0}), std::invalid_argument);
}

TEST_F(KnownPosterior, FutureDistributionSumsToOneAndStaysAtTheGoal) {
  const std::vector<double> d = mdp_.future_cell_distribution(grid_.index({3, 0}), {0.5, 0.5}, 3);
  EXPECT_NEAR(std::accumulate(d.begin(), d.end(), 0.0), 1.0, 1e-9);
  const std::vector<double> at_goal = mdp_.future_cell_distribution(right_, {0.0, 1.0}, 3);
  EXPECT_NEAR(at_goal[static_cast<std::size_t>(right_)], 1.0, 1e-12);
}

}  // namespace
}  // namespace foresight::known
