// POMCP over the search graph: a known first action, the belief update and
// tree reuse keeping only particles consistent with what the robot saw, and
// determinism.
#include "foresight/runtime/search/pomcp_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

// The loop map with a person who waits at a destination for a long time.
CompiledMap patient_loop(double false_negative = 0.05) {
  CompiledMap m = test::loop_map(10.0, false_negative, false_negative);
  m.parameters.human.wait_min_s = 600.0;
  m.parameters.human.wait_max_s = 600.0;
  m.person.human = m.parameters.human;
  return m;
}

Belief one_hot(const CompiledMap& map, int node) {
  Belief b = Belief::Zero(static_cast<Eigen::Index>(map.node_count()));
  b[node] = 1.0;
  return b;
}

// The person is certainly at destination d (node 16, the top-left corner).
// From node 20 in the cross corridor, up (21, 22, 13, 14, 15, 16: 6 edges)
// is shorter than down (3, 2, 1, 0, 19, 18, 17, 16: 8 edges), and a turn
// at 20 sees only the cross corridor: the first action is the edge to 21.
TEST(PomcpPlanner, PicksTheWayToThePersonBehindTheCorner) {
  const CompiledMap map = patient_loop();
  PomcpOptions o;
  o.simulations = 3000;
  o.particles = 200;
  PomcpPlanner planner(map, map.person, o);
  planner.reset(one_hot(map, 16));
  const PomcpAction a = planner.decide(NodeId(20));
  EXPECT_FALSE(a.observe);
  EXPECT_EQ(a.to, NodeId(21));
  EXPECT_EQ(planner.last_simulations(), 3000);
}

// After a turn at node 3 without a detection (no false negatives), no
// particle stands where the robot looked; and the tree's root is the
// subtree of that action.
TEST(PomcpPlanner, UpdateKeepsOnlyParticlesTheRobotCouldNotHaveSeen) {
  const CompiledMap map = patient_loop(0.0);
  PomcpOptions o;
  o.simulations = 200;
  o.particles = 500;
  o.reinvigorate_share = 0.0;
  PomcpPlanner planner(map, map.person, o);
  Belief uniform = Belief::Constant(static_cast<Eigen::Index>(map.node_count()), 1.0 / map.node_count());
  planner.reset(uniform);
  const std::size_t before = planner.particles().size();
  (void)planner.decide(NodeId(3));
  const PomcpAction turn{true, NodeId()};
  const int steps = planner.action_steps(NodeId(3), turn);
  planner.update(NodeId(3), turn, steps, uniform);
  const std::vector<NodeId>& seen = map.visible_nodes[3];
  ASSERT_FALSE(planner.particles().empty());
  EXPECT_LT(planner.particles().size(), before);  // the ones in view are gone
  for (const sim::PersonWalker& w : planner.particles()) {
    EXPECT_FALSE(std::binary_search(seen.begin(), seen.end(), w.node())) << "particle at node " << w.node().value;
  }
  // The next decision reuses the subtree: it runs from the same planner without a reset.
  const PomcpAction next = planner.decide(NodeId(3));
  EXPECT_TRUE(next.observe || robot_edge_between(map, NodeId(3), next.to).valid());
}

TEST(PomcpPlanner, SameSeedSameDecisionsAndEpisodes) {
  const CompiledMap map = test::loop_map();
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  EpisodeOptions options;
  options.selector.pomcp.simulations = 200;
  options.selector.pomcp.particles = 100;
  options.max_time_s = 300.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const EpisodeResult a = run_search_episode(map, hmm, SelectorKind::kPomcp, sim::episode_seed(5, seed), options);
    const EpisodeResult b = run_search_episode(map, hmm, SelectorKind::kPomcp, sim::episode_seed(5, seed), options);
    EXPECT_EQ(a.search_time_s, b.search_time_s);
    EXPECT_EQ(a.robot_path_m, b.robot_path_m);
    EXPECT_TRUE(a.found);
  }
  PomcpOptions bad;
  bad.discount = 0.0;
  EXPECT_THROW(check(bad), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::search
