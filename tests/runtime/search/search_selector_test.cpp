#include "foresight/runtime/search/search_selector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/route_tree.hpp"
#include "foresight/runtime/search/selector_tables.hpp"
#include "runtime/core/hand_graph.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

constexpr double kTol = 1e-12;

using test::ids;

// A hand-made compiled map: nodes, robot/human edges, hand-written O_k and
// FOV sets, distance tables from a plain Floyd–Warshall. Clock: spacing 1.5 m,
// robot 1 m/s (dt = 1.5 s), rotate_s 6 s (4 steps).
struct MapBuilder {
  CompiledMap map;

  MapBuilder() {
    map.parameters.graph.node_spacing_m = 1.5;
    map.parameters.robot.speed_mps = 1.0;
    map.parameters.robot.rotate_s = 6.0;
  }
  int node(double x, double y) {
    map.visible_nodes.emplace_back();
    return test::add_node(map, x, y);
  }
  // A skeleton branch point: where the full version may rotate (Eq. 39).
  void junction(int n) { map.nodes[n].kind = NodeKind::kJunction; }
  void edge(int u, int v, bool robot = true) {
    map.edges.push_back(test::make_edge(map, u, v, robot, /*human=*/true));
    map.fov_nodes.emplace_back();
    map.fov_nodes.emplace_back();
  }
  void visible(int k, std::initializer_list<int> set) { map.visible_nodes[static_cast<std::size_t>(k)] = ids(set); }
  // FOV set when driving from `from` toward `to`.
  void fov(int from, int to, std::initializer_list<int> set) {
    for (std::size_t e = 0; e < map.edges.size(); ++e) {
      const GraphEdge& g = map.edges[e];
      if (g.u.value == from && g.v.value == to) {
        map.fov_nodes[2 * e] = ids(set);
        return;
      }
      if (g.v.value == from && g.u.value == to) {
        map.fov_nodes[2 * e + 1] = ids(set);
        return;
      }
    }
    ADD_FAILURE() << "no edge " << from << "-" << to;
  }
  void destination(const char* name, int n) { map.destinations.push_back({name, NodeId(n)}); }

  CompiledMap finish() {
    test::finish_graph(map);
    return map;
  }
};

// Nodes 0..n-1 on the x axis 1.5 m apart, robot edges between neighbours;
// O_k = nodes within `radius` hops; driving i -> j sees i and the nodes of O_i
// on j's side.
MapBuilder line(int n, int radius = 1) {
  MapBuilder b;
  for (int i = 0; i < n; ++i) b.node(1.5 * i, 0.0);
  for (int i = 0; i + 1 < n; ++i) b.edge(i, i + 1);
  for (int k = 0; k < n; ++k) {
    std::vector<NodeId> o;
    for (int j = std::max(0, k - radius); j <= std::min(n - 1, k + radius); ++j) o.emplace_back(j);
    b.map.visible_nodes[static_cast<std::size_t>(k)] = o;
  }
  for (std::size_t e = 0; e < b.map.edges.size(); ++e) {
    const int u = b.map.edges[e].u.value;
    std::vector<NodeId> ahead{NodeId(u)}, back{NodeId(u + 1)};
    for (int j = u + 1; j <= std::min(n - 1, u + radius); ++j) ahead.emplace_back(j);
    for (int j = u; j >= std::max(0, u + 1 - radius); --j) back.emplace_back(j);
    b.map.fov_nodes[2 * e] = ahead;
    b.map.fov_nodes[2 * e + 1] = back;
  }
  return b;
}

// An HMM whose column j moves p to node `to` for each (from, to, p); the rest
// of the column stays at j.
search::PersonHmm hmm_with_moves(const CompiledMap& map, const std::vector<std::tuple<int, int, double>>& moves) {
  const auto n = static_cast<int>(map.node_count());
  std::vector<double> stay(static_cast<std::size_t>(n), 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (const auto& [from, to, p] : moves) {
    t.emplace_back(to, from, p);
    stay[static_cast<std::size_t>(from)] -= p;
  }
  for (int j = 0; j < n; ++j) {
    if (stay[static_cast<std::size_t>(j)] > 0.0) t.emplace_back(j, j, stay[static_cast<std::size_t>(j)]);
  }
  search::TransitionMatrix p(n, n);
  p.setFromTriplets(t.begin(), t.end());
  std::vector<Point2> positions;
  for (const auto& node : map.nodes) positions.push_back(node.position);
  return search::PersonHmm::from_transition(p, search::Belief::Constant(n, 1.0 / n), positions, SensorParameters{},
                                            10.0);
}

search::PersonHmm static_hmm(const CompiledMap& map) { return hmm_with_moves(map, {}); }

search::Belief belief_of(const CompiledMap& map, const std::vector<std::pair<int, double>>& mass) {
  search::Belief b = search::Belief::Zero(static_cast<Eigen::Index>(map.node_count()));
  for (const auto& [i, p] : mass) b[i] = p;
  return b;
}

SearchPlan select_once(SelectorKind kind, const CompiledMap& map, const search::PersonHmm& hmm,
                       const search::Belief& bel, int robot, const SelectorOptions& options = {}) {
  auto selector = make_selector(kind, options);
  return selector->select(SearchContext{map, hmm, bel, NodeId(robot), 0.0});
}

// Σ_{i∈O_k} Bel_t(i) with the belief as it is now: what a selector that
// ignored the person's motion and the robot's travel time would maximise.
int best_node_ignoring_time(const CompiledMap& map, const search::Belief& bel, int robot) {
  int best = -1;
  double best_score = -1.0;
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (static_cast<int>(k) == robot) continue;
    double s = 0.0;
    for (NodeId i : map.visible_nodes[k]) s += bel[static_cast<Eigen::Index>(i.index())];
    if (s > best_score + kTol) {
      best_score = s;
      best = static_cast<int>(k);
    }
  }
  return best;
}

// --------------------------------------------------------------------------
// Names and the clock

TEST(SearchSelectorNames, RoundTripAndUnknownName) {
  for (SelectorKind k : {SelectorKind::kGreedy, SelectorKind::kOneStep, SelectorKind::kLimited, SelectorKind::kFull}) {
    EXPECT_EQ(selector_from_string(to_string(k)), k);
    EXPECT_EQ(make_selector(k)->kind(), k);
  }
  EXPECT_STREQ(to_string(SelectorKind::kOneStep), "one-step");
  EXPECT_THROW(selector_from_string("Full"), std::invalid_argument);
  EXPECT_THROW(selector_from_string("one_step"), std::invalid_argument);
  try {
    selector_from_string("astar");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("astar"), std::string::npos);
  }
}

TEST(SearchSelectorClock, RobotStepsAndRotationSteps) {
  const CompiledMap map = line(3).finish();
  EXPECT_EQ(robot_steps_for(map, 0.0), 0);
  EXPECT_EQ(robot_steps_for(map, 1e-9), 1);
  EXPECT_EQ(robot_steps_for(map, 1.5), 1);
  EXPECT_EQ(robot_steps_for(map, static_cast<double>(1.5f * 3.0f)), 3);
  EXPECT_EQ(robot_steps_for(map, 4.5 + 1e-6), 3);  // float noise in the table costs no step
  EXPECT_EQ(robot_steps_for(map, 1.6), 2);
  EXPECT_EQ(robot_steps_for(map, 3.0), 2);
  EXPECT_EQ(robot_steps_for(map, std::numeric_limits<double>::infinity()), std::numeric_limits<int>::max());
  EXPECT_EQ(rotation_steps(map), 4);  // 6 s / 1.5 s
  CompiledMap slow = map;
  slow.parameters.robot.rotate_s = 7.0;
  EXPECT_EQ(rotation_steps(slow), 5);
  slow.parameters.robot.rotate_s = 0.0;
  EXPECT_EQ(rotation_steps(slow), 0);
}

TEST(SearchSelectorClock, ArrivalStepsUseCumulativeLength) {
  MapBuilder b;
  for (int i = 0; i < 4; ++i) b.node(1.0 * i, 0.0);  // 1 m edges, spacing 1.5 m
  for (int i = 0; i < 3; ++i) b.edge(i, i + 1);
  const CompiledMap map = b.finish();
  EXPECT_EQ(route_arrival_steps(map, ids({0, 1, 2, 3})), (std::vector<int>{0, 1, 2, 2}));
  EXPECT_EQ(route_arrival_steps(map, ids({2})), (std::vector<int>{0}));
}

// --------------------------------------------------------------------------
// limited (Eq. 34-35, Algorithm 2)

TEST(SearchSelectorLimited, StaticPersonAtTheEndIsSeenFromTheNearestNodeThatSeesIt) {
  const CompiledMap map = line(7).finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{6, 1.0}});
  const SearchPlan plan = select_once(SelectorKind::kLimited, map, hmm, bel, 0);
  EXPECT_EQ(plan.route, ids({0, 1, 2, 3, 4, 5}));  // 5 and 6 both see node 6; 5 is nearer
  EXPECT_TRUE(plan.rotate_at_goal);
  EXPECT_TRUE(plan.rotate_at.empty());
  EXPECT_NEAR(plan.score, 1.0, kTol);
}

TEST(SearchSelectorLimited, PersonWalkingTowardTheRobotIsMetWhereTheyWillBe) {
  // The person is at node 8 and walks one node per step toward node 0. At
  // step J the robot reaches node J and the person is at 8 - J: they meet at 4.
  const CompiledMap map = line(9).finish();
  std::vector<std::tuple<int, int, double>> moves;
  for (int k = 1; k <= 8; ++k) moves.emplace_back(k, k - 1, 1.0);
  const search::PersonHmm hmm = hmm_with_moves(map, moves);
  const search::Belief bel = belief_of(map, {{8, 1.0}});
  const SearchPlan plan = select_once(SelectorKind::kLimited, map, hmm, bel, 0);
  EXPECT_EQ(plan.goal(), NodeId(4));
  EXPECT_NEAR(plan.score, 1.0, kTol);
  // Where the person is now is seen from node 7, which is empty by the time the robot gets there.
  EXPECT_EQ(best_node_ignoring_time(map, bel, 0), 7);
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kLimited);
  EXPECT_EQ(scores[7].drive_steps, 7);
  EXPECT_NEAR(scores[7].score, 0.0, kTol);
  EXPECT_EQ(scores[4].arrival_step, 4);
}

TEST(SearchSelectorLimited, PersonWalkingAwayIsAwaitedAtTheirDestination) {
  // The person is at node 2 walking away at the robot's own speed to node 12
  // (where they stay): the robot can only catch them at the end of the line.
  const CompiledMap map = line(13).finish();
  std::vector<std::tuple<int, int, double>> moves;
  for (int k = 2; k < 12; ++k) moves.emplace_back(k, k + 1, 1.0);
  const search::PersonHmm hmm = hmm_with_moves(map, moves);
  const search::Belief bel = belief_of(map, {{2, 1.0}});
  const SearchPlan plan = select_once(SelectorKind::kLimited, map, hmm, bel, 0);
  EXPECT_EQ(plan.goal(), NodeId(11));  // sees 12 at step 11; 12 itself is further
  EXPECT_NEAR(plan.score, 1.0, kTol);
  EXPECT_EQ(best_node_ignoring_time(map, bel, 0), 1);
}

// T-junction: stem 0-1-2-3 (3 = junction), arm A 3-4-5-6, arm B 3-7-8-9.
// Straight segments see along themselves; the junction sees everything.
MapBuilder t_junction() {
  MapBuilder b;
  b.node(0, 0);       // 0 robot end of the stem
  b.node(0, 1.5);     // 1
  b.node(0, 3);       // 2
  b.node(0, 4.5);     // 3 junction
  b.node(-1.5, 4.5);  // 4 arm A
  b.node(-3, 4.5);    // 5
  b.node(-4.5, 4.5);  // 6
  b.node(1.5, 4.5);   // 7 arm B
  b.node(3, 4.5);     // 8
  b.node(4.5, 4.5);   // 9
  b.edge(0, 1);
  b.edge(1, 2);
  b.edge(2, 3);
  b.edge(3, 4);
  b.edge(4, 5);
  b.edge(5, 6);
  b.edge(3, 7);
  b.edge(7, 8);
  b.edge(8, 9);
  for (int k : {0, 1, 2}) b.visible(k, {0, 1, 2, 3});
  b.visible(3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
  for (int k : {4, 5, 6}) b.visible(k, {3, 4, 5, 6});
  for (int k : {7, 8, 9}) b.visible(k, {3, 7, 8, 9});
  return b;
}

TEST(SearchSelectorLimited, TJunctionPersonMustPassTheJunction) {
  // The person walks 6 -> 5 -> 4 -> 3 -> 7 -> 8 -> 9 (one node per step) and stays at 9.
  const CompiledMap map = t_junction().finish();
  const search::PersonHmm hmm =
      hmm_with_moves(map, {{6, 5, 1.0}, {5, 4, 1.0}, {4, 3, 1.0}, {3, 7, 1.0}, {7, 8, 1.0}, {8, 9, 1.0}});
  const search::Belief bel = belief_of(map, {{6, 1.0}});
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kLimited);
  // Arm A sees the person now, but not when the robot could be there.
  for (int k : {4, 5, 6}) EXPECT_NEAR(scores[static_cast<std::size_t>(k)].score, 0.0, kTol) << k;
  for (int k : {1, 2}) EXPECT_NEAR(scores[static_cast<std::size_t>(k)].score, 0.0, kTol) << k;
  for (int k : {3, 7, 8, 9}) EXPECT_NEAR(scores[static_cast<std::size_t>(k)].score, 1.0, kTol) << k;
  const SearchPlan plan = select_once(SelectorKind::kLimited, map, hmm, bel, 0);
  EXPECT_EQ(plan.route, ids({0, 1, 2, 3}));  // the junction, reached as the person passes it
}

TEST(SearchSelectorLimited, RobotNodeIsNotACandidateAndTiesGoToTheSmallerId) {
  const CompiledMap map = line(7).finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{3, 1.0}});
  const SearchPlan plan = select_once(SelectorKind::kLimited, map, hmm, bel, 3);
  EXPECT_EQ(plan.route, ids({3, 2}));  // 2 and 4 both see 3 at the same distance
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(3), 0.0}, SelectorKind::kLimited);
  EXPECT_FALSE(scores[3].candidate);
}

// 0-1-2 robot line, 3 beyond a human-only passage from 2; only 3 sees itself.
MapBuilder line_with_human_only_end() {
  MapBuilder b = line(3);
  b.node(4.5, 0.0);
  b.edge(2, 3, /*robot=*/false);
  b.visible(2, {1, 2});
  b.visible(3, {3});
  b.fov(2, 3, {2});
  b.fov(3, 2, {3});
  b.destination("near", 1);
  b.destination("behind", 3);
  return b;
}

TEST(SearchSelectorLimited, UnreachableNodesAreNeverGoals) {
  const CompiledMap map = line_with_human_only_end().finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{3, 0.9}, {1, 0.1}});
  // limited: l_1 = l_2 = 0.1 (nearer wins); full adds fov(1 -> 2) = {1, 2} on the way to 2.
  EXPECT_EQ(select_once(SelectorKind::kLimited, map, hmm, bel, 0).route, ids({0, 1}));
  EXPECT_EQ(select_once(SelectorKind::kFull, map, hmm, bel, 0).route, ids({0, 1, 2}));
  for (SelectorKind kind : {SelectorKind::kLimited, SelectorKind::kFull}) {
    const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, kind);
    EXPECT_FALSE(scores[3].candidate);
    EXPECT_TRUE(std::isinf(scores[3].distance_m));
  }
}

TEST(SearchSelectorLimited, IsolatedRobotStaysAndRotates) {
  MapBuilder b;
  b.node(0, 0);
  b.node(1.5, 0);
  b.edge(0, 1, /*robot=*/false);
  b.visible(0, {0});
  b.visible(1, {1});
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{1, 1.0}});
  for (SelectorKind kind : {SelectorKind::kLimited, SelectorKind::kFull}) {
    const SearchPlan plan = select_once(kind, map, hmm, bel, 0);
    EXPECT_EQ(plan.route, ids({0}));
    EXPECT_TRUE(plan.rotate_at_goal);
  }
}

TEST(SearchSelectorLimited, BadContextThrows) {
  const CompiledMap map = line(3).finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{1, 1.0}});
  auto selector = make_selector(SelectorKind::kLimited);
  EXPECT_THROW(selector->select(SearchContext{map, hmm, bel, NodeId(7), 0.0}), std::invalid_argument);
  const search::Belief short_bel = search::Belief::Constant(2, 0.5);
  EXPECT_THROW(selector->select(SearchContext{map, hmm, short_bel, NodeId(0), 0.0}), std::invalid_argument);
  EXPECT_THROW(score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kGreedy),
               std::invalid_argument);
}

// --------------------------------------------------------------------------
// full (Eq. 36-39)

TEST(SearchSelectorFull, RepetitionFactorAlpha) {
  EXPECT_DOUBLE_EQ(repetition_factor({}), 1.0);
  EXPECT_DOUBLE_EQ(repetition_factor({{}, {}}), 1.0);
  EXPECT_DOUBLE_EQ(repetition_factor({ids({1, 2}), ids({3})}), 1.0);           // no repeats
  EXPECT_DOUBLE_EQ(repetition_factor({ids({1, 2}), ids({2, 3})}), 3.0 / 4.0);  // 2 twice
  EXPECT_DOUBLE_EQ(repetition_factor({ids({1, 2, 3}), ids({2, 3, 4}), ids({3, 4, 5})}), 5.0 / 9.0);
}

TEST(SearchSelectorFull, AlphaAlongARouteWithOverlappingViews) {
  // Line 0..5, each FOV sees two nodes ahead: driving 0 -> 4 observes
  // {1,2,3}, {2,3,4}, {3,4,5} at steps 1..3, so α = 5/9.
  const CompiledMap map = line(6, 2).finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{3, 0.5}, {5, 0.5}});
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull);
  EXPECT_EQ(scores[4].route, ids({0, 1, 2, 3, 4}));
  EXPECT_EQ(scores[4].drive_steps, 4);
  EXPECT_NEAR(scores[4].alpha, 5.0 / 9.0, kTol);
  // Σ over the three steps: 0.5 + 0.5 + 1.0; averaged over J - 1 = 3 steps, times α.
  EXPECT_NEAR(scores[4].path_term, 5.0 / 9.0 * 2.0 / 3.0, kTol);
  EXPECT_NEAR(scores[4].goal_term, 1.0, kTol);  // O_4 = {2..5} holds everything
  EXPECT_NEAR(scores[2].alpha, 1.0, kTol);      // one intermediate step, no repeats
  EXPECT_NEAR(scores[1].alpha, 1.0, kTol);      // J = 1: no intermediate step
  EXPECT_NEAR(scores[1].path_term, 0.0, kTol);
  EXPECT_TRUE(scores[4].rotate_at.empty());  // a line has no intersections
}

// Centre 0 with branches 0-1-2 (left) and 0-3-4 (right); 5 is a side room
// off 3 that only a person can enter, seen from 3 and while driving 3 -> 4.
MapBuilder two_branches() {
  MapBuilder b;
  b.node(0, 0);     // 0
  b.node(-1.5, 0);  // 1
  b.node(-3, 0);    // 2
  b.node(1.5, 0);   // 3
  b.node(3, 0);     // 4
  b.node(3, 1.0);   // 5
  b.edge(0, 1);
  b.edge(1, 2);
  b.edge(0, 3);
  b.edge(3, 4);
  b.edge(3, 5, /*robot=*/false);
  b.visible(0, {0, 1, 3});
  b.visible(1, {0, 1, 2});
  b.visible(2, {1, 2});
  b.visible(3, {0, 3, 4, 5});
  b.visible(4, {3, 4});
  b.visible(5, {3, 5});
  b.fov(0, 1, {0, 1});
  b.fov(1, 2, {1, 2});
  b.fov(0, 3, {0, 3});
  b.fov(3, 4, {3, 4, 5});
  b.fov(1, 0, {1, 0});
  b.fov(2, 1, {2, 1});
  b.fov(3, 0, {3, 0});
  b.fov(4, 3, {4, 3});
  return b;
}

TEST(SearchSelectorFull, PrefersARouteThatObservesBeliefOnTheWay) {
  const CompiledMap map = two_branches().finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{2, 0.3}, {4, 0.3}, {5, 0.4}});
  // limited: l_3 = 0.3 + 0.4 (O_3 sees 4 and 5) beats both branch ends (0.3).
  const SearchPlan limited = select_once(SelectorKind::kLimited, map, hmm, bel, 0);
  EXPECT_EQ(limited.route, ids({0, 3}));
  EXPECT_NEAR(limited.score, 0.7, kTol);
  // full: l_4 = 0.3 + (1/1)·Σ_{fov 3->4} = 0.3 + 0.7 beats l_3 = 0.7 and l_2 = 0.3 + 0.3.
  const SearchPlan full = select_once(SelectorKind::kFull, map, hmm, bel, 0);
  EXPECT_EQ(full.route, ids({0, 3, 4}));
  EXPECT_NEAR(full.score, 1.0, kTol);
  EXPECT_TRUE(full.rotate_at.empty());  // 3 has two robot neighbours: no intersection
  EXPECT_TRUE(full.rotate_at_goal);
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull);
  EXPECT_NEAR(scores[2].score, 0.6, kTol);
  EXPECT_NEAR(scores[3].score, 0.7, kTol);
  EXPECT_NEAR(scores[4].path_term, 0.7, kTol);
  EXPECT_FALSE(scores[5].candidate);
}

// T: 0 - 1 - 2 - 4 along x, junction 1 with a side branch 3; 5 beyond a
// human-only passage from 4.
MapBuilder junction_with_side_branch() {
  MapBuilder b;
  b.node(0, 0);      // 0
  b.node(1.5, 0);    // 1 junction (neighbours 0, 2, 3)
  b.node(3, 0);      // 2
  b.node(1.5, 1.5);  // 3 side branch
  b.node(4.5, 0);    // 4
  b.node(6, 0);      // 5
  b.edge(0, 1);
  b.edge(1, 2);
  b.edge(1, 3);
  b.edge(2, 4);
  b.edge(4, 5, /*robot=*/false);
  b.junction(1);
  b.visible(0, {0, 1});
  b.visible(1, {0, 1, 2, 3});
  b.visible(2, {1, 2, 4});
  b.visible(3, {1, 3});
  b.visible(4, {2, 4, 5});
  b.visible(5, {4, 5});
  b.fov(0, 1, {0, 1});
  b.fov(1, 2, {1, 2});
  b.fov(1, 3, {1, 3});
  b.fov(2, 4, {2, 4});
  b.fov(1, 0, {1, 0});
  b.fov(2, 1, {2, 1});
  b.fov(3, 1, {3, 1});
  b.fov(4, 2, {4, 2});
  return b;
}

TEST(SearchSelectorFull, Eq39RotatesAtAnIntersectionIffRotationRevealsMoreThanCTimesTheFov) {
  const CompiledMap map = junction_with_side_branch().finish();
  const search::PersonHmm hmm = static_hmm(map);
  // Candidate 2, route 0-1-2, step 1 at junction 1: Σ_F = b2, Σ_O = b2 + b3.
  struct Case {
    double b2, b3, c;
    bool rotate;
  };
  for (const Case& cs : {Case{0.2, 0.8, 2.0, true}, Case{0.5, 0.5, 2.0, false},  // equal: not strictly greater
                         Case{0.6, 0.4, 2.0, false}, Case{0.5, 0.5, 1.5, true}, Case{0.2, 0.8, 6.0, false}}) {
    const search::Belief bel = belief_of(map, {{2, cs.b2}, {3, cs.b3}});
    SelectorOptions options;
    options.rotation_gain_c = cs.c;
    const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull, options);
    const CandidateScore& s = scores[2];
    ASSERT_EQ(s.route, ids({0, 1, 2}));
    SCOPED_TRACE(testing::Message() << "b2=" << cs.b2 << " b3=" << cs.b3 << " c=" << cs.c);
    if (cs.rotate) {
      EXPECT_EQ(s.rotate_at, ids({1}));
      EXPECT_NEAR(s.path_term, cs.b2 + cs.b3, kTol);  // Q = O_1, α = 1, J - 1 = 1
      EXPECT_EQ(s.arrival_step, 2 + 4);               // the rotation delays the arrival
    } else {
      EXPECT_TRUE(s.rotate_at.empty());
      EXPECT_NEAR(s.path_term, cs.b2, kTol);  // Q = fov(1 -> 2)
      EXPECT_EQ(s.arrival_step, 2);
    }
    EXPECT_TRUE(scores[1].rotate_at.empty());  // the goal itself is not an intermediate node
  }
}

TEST(SearchSelectorFull, OnlyJunctionNodesAreIntersections) {
  // The same degree-3 node, but a room/corridor node rather than a skeleton
  // branch point: the full version never rotates there.
  MapBuilder b = junction_with_side_branch();
  b.map.nodes[1].kind = NodeKind::kRoom;
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{2, 0.2}, {3, 0.8}});
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull);
  EXPECT_TRUE(scores[2].rotate_at.empty());
  EXPECT_EQ(scores[2].arrival_step, 2);
}

TEST(SearchSelectorFull, RotationDelaysTheTimeIndexOfLaterSteps) {
  // A person walking a chain of nodes 6 -> ... -> 10 -> 4 (one per step, off
  // the robot's graph) reaches node 4 at step 5. Driving 0-1-2 takes 2 steps;
  // with the 4-step rotation at junction 1 the robot looks from 2 at step 6
  // and sees 4; without it, at step 2, the person is still on the chain.
  MapBuilder b = junction_with_side_branch();
  for (int i = 0; i < 5; ++i) b.visible(b.node(20.0 + i, 20.0), {});  // nodes 6..10
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm =
      hmm_with_moves(map, {{6, 7, 1.0}, {7, 8, 1.0}, {8, 9, 1.0}, {9, 10, 1.0}, {10, 4, 1.0}});
  // A little belief in the FOV at 1 (node 2) so that a huge c can veto the rotation
  // (with Σ_F = 0, Eq. 39 rotates for any c).
  const search::Belief bel = belief_of(map, {{3, 0.79}, {2, 0.01}, {6, 0.2}});
  SelectorOptions rotate, never;
  never.rotation_gain_c = 1e9;
  const auto with = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull, rotate);
  const auto without = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull, never);
  ASSERT_EQ(with[2].rotate_at, ids({1}));
  EXPECT_EQ(with[2].arrival_step, 6);
  EXPECT_NEAR(with[2].goal_term, 0.21, kTol);
  ASSERT_TRUE(without[2].rotate_at.empty());
  EXPECT_EQ(without[2].arrival_step, 2);
  EXPECT_NEAR(without[2].goal_term, 0.01, kTol);
}

TEST(SearchSelectorFull, PlanCarriesTheIntermediateRotations) {
  const CompiledMap map = junction_with_side_branch().finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{3, 0.3}, {5, 0.7}});
  // l_1 = 0.3; l_3 = 0.3 + 0.3 = 0.6; l_2 = 0 + 0.3 (rotation at 1);
  // l_4 = 0.7 + α/2 · (0.3 + 0) with α = 5/6 (Q = O_1 = {0,1,2,3}, then {2,4}) = 0.825.
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull);
  EXPECT_NEAR(scores[1].score, 0.3, kTol);
  EXPECT_NEAR(scores[3].score, 0.6, kTol);
  EXPECT_TRUE(scores[3].rotate_at.empty());  // 0.3 is not > 2 · 0.3
  EXPECT_NEAR(scores[2].score, 0.3, kTol);
  EXPECT_NEAR(scores[4].alpha, 5.0 / 6.0, kTol);
  EXPECT_NEAR(scores[4].score, 0.825, kTol);
  const SearchPlan plan = select_once(SelectorKind::kFull, map, hmm, bel, 0);
  EXPECT_EQ(plan.route, ids({0, 1, 2, 4}));
  EXPECT_EQ(plan.rotate_at, ids({1}));
  EXPECT_TRUE(plan.rotate_at_goal);
  EXPECT_NEAR(plan.score, 0.825, kTol);
  // limited ignores the path: O_4 = 0.7 is its best.
  EXPECT_EQ(select_once(SelectorKind::kLimited, map, hmm, bel, 0).goal(), NodeId(4));
  EXPECT_TRUE(select_once(SelectorKind::kLimited, map, hmm, bel, 0).rotate_at.empty());
}

TEST(SearchSelectorFull, WithNothingOnTheWayFullEqualsLimited) {
  // Static person at the far end, FOV sets empty: the second term vanishes.
  MapBuilder b = line(7);
  for (auto& f : b.map.fov_nodes) f.clear();
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{6, 1.0}});
  const auto limited = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kLimited);
  const auto full = score_candidates(SearchContext{map, hmm, bel, NodeId(0), 0.0}, SelectorKind::kFull);
  for (std::size_t k = 0; k < map.node_count(); ++k) EXPECT_NEAR(full[k].score, limited[k].score, kTol) << k;
  EXPECT_EQ(select_once(SelectorKind::kFull, map, hmm, bel, 0).route,
            select_once(SelectorKind::kLimited, map, hmm, bel, 0).route);
}

TEST(SearchSelectorLimited, ALongHorizonScoresLikePredictingStepByStep) {
  // 300 nodes in a line, the person drifting both ways from a spread belief:
  // the predicted steps up to J = 299 over 300 nodes pass the size above which
  // `limited` sweeps over τ with two steps kept. Each score must be the sum
  // over O_k of PersonHmm::predict applied J times, bit for bit.
  constexpr int kNodes = 300;
  const CompiledMap map = line(kNodes).finish();
  std::vector<std::tuple<int, int, double>> moves;
  for (int k = 0; k < kNodes; ++k) {
    if (k > 0) moves.emplace_back(k, k - 1, 0.3);
    if (k + 1 < kNodes) moves.emplace_back(k, k + 1, 0.2);
  }
  const search::PersonHmm hmm = hmm_with_moves(map, moves);
  search::Belief bel = search::Belief::Zero(kNodes);
  for (int k = 0; k < kNodes; k += 7) bel[k] = 1.0 + k % 5;
  bel /= bel.sum();
  constexpr int kRobot = 0;
  const auto scores = score_candidates(SearchContext{map, hmm, bel, NodeId(kRobot), 0.0}, SelectorKind::kLimited);
  std::vector<search::Belief> step{bel};
  int checked = 0;
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (!scores[k].candidate) continue;
    const auto J = static_cast<std::size_t>(scores[k].arrival_step);
    ASSERT_EQ(J, k) << "one node per step along the line";
    while (step.size() <= J) step.push_back(hmm.predict(step.back()));
    double want = 0.0;
    for (NodeId i : map.visible_nodes[k]) want += step[J][static_cast<Eigen::Index>(i.index())];
    EXPECT_TRUE(test::same_bits(scores[k].score, want)) << k << ": " << scores[k].score << " vs " << want;
    ++checked;
  }
  EXPECT_EQ(checked, kNodes - 1);
}

// --------------------------------------------------------------------------
// greedy

TEST(SearchSelectorGreedy, VisitsDestinationsNearestFirstAndStartsOver) {
  // Line 0..6 (robot), 6-7 human-only. Destinations 2, 5 (twice), 6 and 7 (unreachable).
  MapBuilder b = line(7);
  b.node(10.5, 0.0);
  b.edge(6, 7, /*robot=*/false);
  b.visible(7, {7});
  b.destination("a", 2);
  b.destination("b", 5);
  b.destination("b-again", 5);
  b.destination("c", 6);
  b.destination("behind", 7);
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{7, 1.0}});  // greedy ignores the belief
  auto greedy = make_selector(SelectorKind::kGreedy);
  int robot = 3;
  std::vector<int> goals;
  for (int i = 0; i < 7; ++i) {
    const SearchPlan plan = greedy->select(SearchContext{map, hmm, bel, NodeId(robot), 0.0});
    EXPECT_TRUE(plan.rotate_at_goal);
    EXPECT_EQ(plan.route, robot_route(map, NodeId(robot), plan.goal()));
    robot = plan.goal().value;
    goals.push_back(robot);
  }
  // 2 (nearest from 3), 5, 6; start over at 6 (skipping 6): 5, 2; start over at 2: 5, 6.
  EXPECT_EQ(goals, (std::vector<int>{2, 5, 6, 5, 2, 5, 6}));
}

TEST(SearchSelectorGreedy, StartsByLookingAroundAtAnUnvisitedDestinationAndHandlesOneDestination) {
  MapBuilder b = line(4);
  b.destination("only", 2);
  const CompiledMap map = b.finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{0, 1.0}});
  auto greedy = make_selector(SelectorKind::kGreedy);
  EXPECT_EQ(greedy->select(SearchContext{map, hmm, bel, NodeId(2), 0.0}).route, ids({2}));
  EXPECT_EQ(greedy->select(SearchContext{map, hmm, bel, NodeId(2), 0.0}).route, ids({2}));
  EXPECT_EQ(greedy->select(SearchContext{map, hmm, bel, NodeId(0), 0.0}).route, ids({0, 1, 2}));
}

TEST(SearchSelectorGreedy, NoReachableDestinationStays) {
  const CompiledMap map = line_with_human_only_end().finish();
  const search::PersonHmm hmm = static_hmm(map);
  const search::Belief bel = belief_of(map, {{3, 1.0}});
  auto greedy = make_selector(SelectorKind::kGreedy);
  // Destinations: 1 (reachable), 3 (behind the human-only passage).
  EXPECT_EQ(greedy->select(SearchContext{map, hmm, bel, NodeId(0), 0.0}).route, ids({0, 1}));
  EXPECT_EQ(greedy->select(SearchContext{map, hmm, bel, NodeId(1), 0.0}).route, ids({1}));
  CompiledMap none = map;
  none.destinations = {{"behind", NodeId(3)}};
  auto g2 = make_selector(SelectorKind::kGreedy);
  EXPECT_EQ(g2->select(SearchContext{none, hmm, bel, NodeId(0), 0.0}).route, ids({0}));
}

// --------------------------------------------------------------------------
// one-step

// The edge reading (before issue 15): one graph edge toward the most likely node.
TEST(SearchSelectorOneStep, EdgeReadingMovesOneEdgeTowardTheMostLikelyNode) {
  const CompiledMap map = line_with_human_only_end().finish();  // 0-1-2 robot, 2-3 human-only
  const search::PersonHmm hmm = static_hmm(map);
  SelectorOptions edge;
  edge.one_step_move = OneStepMove::kEdge;
  {
    const search::Belief bel = belief_of(map, {{2, 0.6}, {0, 0.4}});
    SearchPlan plan = select_once(SelectorKind::kOneStep, map, hmm, bel, 0, edge);
    EXPECT_EQ(plan.route, ids({0, 1}));
    EXPECT_EQ(plan.drive_steps, 0);
    EXPECT_FALSE(plan.rotate_at_goal);
    EXPECT_TRUE(plan.rotate_at.empty());
    EXPECT_EQ(select_once(SelectorKind::kOneStep, map, hmm, bel, 2, edge).route, ids({2}));  // already there
  }
  {
    // Most likely node behind the human-only passage: the most likely reachable one instead.
    const search::Belief bel = belief_of(map, {{3, 0.7}, {0, 0.3}});
    EXPECT_EQ(select_once(SelectorKind::kOneStep, map, hmm, bel, 2, edge).route, ids({2, 1}));
  }
  {
    // Ties: the nearer node, then the smaller id.
    const search::Belief bel = belief_of(map, {{0, 0.5}, {2, 0.5}});
    EXPECT_EQ(select_once(SelectorKind::kOneStep, map, hmm, bel, 1, edge).route, ids({1, 0}));
    const CompiledMap longer = line(5).finish();
    const search::PersonHmm hmm5 = static_hmm(longer);
    const search::Belief bel5 = belief_of(longer, {{0, 0.5}, {3, 0.5}});
    EXPECT_EQ(select_once(SelectorKind::kOneStep, longer, hmm5, bel5, 2, edge).route, ids({2, 3}));
  }
}

// The default, 6.5.1 read literally: the whole route toward the most likely
// node, driven for one time step before the next selection.
TEST(SearchSelectorOneStep, DrivesOneTimeStepAlongTheRouteToTheMostLikelyNode) {
  const CompiledMap longer = line(5).finish();
  const search::PersonHmm hmm = static_hmm(longer);
  const search::Belief bel = belief_of(longer, {{4, 0.6}, {0, 0.4}});
  const SearchPlan plan = select_once(SelectorKind::kOneStep, longer, hmm, bel, 1);
  EXPECT_EQ(plan.route, ids({1, 2, 3, 4}));
  EXPECT_EQ(plan.drive_steps, 1);
  EXPECT_FALSE(plan.rotate_at_goal);
  EXPECT_EQ(select_once(SelectorKind::kOneStep, longer, hmm, bel, 4).route, ids({4}));  // already there
}

// The variants: the target pooled with the visible neighbours, or off the destinations.
TEST(SearchSelectorOneStep, TargetReadings) {
  const CompiledMap longer = line(5).finish();
  const search::PersonHmm hmm = static_hmm(longer);
  // Node 0 is the most likely single node; nodes 2-4 hold more together around 3.
  const search::Belief bel = belief_of(longer, {{0, 0.34}, {2, 0.22}, {3, 0.22}, {4, 0.22}});
  EXPECT_EQ(select_once(SelectorKind::kOneStep, longer, hmm, bel, 1).route.back(), NodeId(0));
  SelectorOptions pooled;
  pooled.one_step_target = OneStepTarget::kNeighbourhood;
  EXPECT_EQ(select_once(SelectorKind::kOneStep, longer, hmm, bel, 1, pooled).route.back(), NodeId(3));
  EXPECT_EQ(one_step_target_from_string("off-destinations"), OneStepTarget::kOffDestinations);
  EXPECT_THROW(one_step_target_from_string("mode"), std::invalid_argument);
  EXPECT_EQ(one_step_move_from_string("edge"), OneStepMove::kEdge);
  EXPECT_THROW(one_step_move_from_string("leap"), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::search

namespace foresight::search {
namespace {

// Maps without dense tables score the full selector along the robot's route
// tree, one walk for all candidates (route_tree.hpp). Wherever the tree's
// route is the route robot_route() gives, the terms must be the same numbers
// as the per-candidate loop's; they may differ only where two routes tie.
TEST(SearchSelectorFull, TheRouteTreeWalkScoresLikeThePerCandidateLoop) {
  const CompiledMap dense = test::loop_map();
  CompiledMap rows = dense;
  rows.robot_distance_m.clear();
  rows.human_distance_m.clear();
  const PersonHmm hmm = PersonHmm::build(dense, dense.person);
  Belief bel = hmm.initial_belief();
  std::size_t compared = 0, candidates = 0;
  for (int robot = 0; robot < static_cast<int>(dense.node_count()); robot += 3) {
    bel = hmm.predict(bel);  // a belief that moves on between the robot's positions
    const auto a = score_candidates(SearchContext{dense, hmm, bel, NodeId(robot), 0.0}, SelectorKind::kFull);
    const auto b = score_candidates(SearchContext{rows, hmm, bel, NodeId(robot), 0.0}, SelectorKind::kFull);
    const RouteTree tree = robot_route_tree(rows, NodeId(robot));
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].candidate, b[k].candidate) << robot << " -> " << k;
      if (!a[k].candidate) continue;
      ++candidates;
      EXPECT_EQ(b[k].route, tree.route_to(NodeId(static_cast<std::int32_t>(k))));
      if (a[k].route != b[k].route) continue;  // a tie: another shortest route
      ++compared;
      EXPECT_TRUE(test::same_bits(a[k].score, b[k].score)) << robot << " -> " << k;
      EXPECT_TRUE(test::same_bits(a[k].alpha, b[k].alpha)) << robot << " -> " << k;
      EXPECT_EQ(a[k].arrival_step, b[k].arrival_step) << robot << " -> " << k;
      EXPECT_EQ(a[k].rotate_at, b[k].rotate_at) << robot << " -> " << k;
    }
  }
  EXPECT_GT(compared, candidates * 3 / 4);  // most routes are unique
}

// Tables built once (SelectorTables, as find-bench hands them out) carry
// robot_route()'s steps; with them `full` tells tree routes by table
// instead of walking robot_route(). Every candidate of every robot node,
// ties on the loop included, gets the same route, rotations and terms.
// With every node's tree kept (the default budget) or none (budget 0: one
// tree per decision, told by the steps).
TEST(SearchSelectorFull, SharedTablesWithRouteStepsScoreLikeTheSelectorsOwn) {
  const CompiledMap map = test::loop_map();
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  SelectorOptions forest, steps_only;
  forest.tables = std::make_shared<const SelectorTables>(map, hmm);
  steps_only.tables = std::make_shared<const SelectorTables>(map, hmm, 0.0);
  ASSERT_TRUE(forest.tables->has_route_steps() && forest.tables->has_route_forest());
  ASSERT_TRUE(steps_only.tables->has_route_steps() && !steps_only.tables->has_route_forest());
  Belief bel = hmm.initial_belief();
  std::size_t off_tree = 0;
  for (int robot = 0; robot < 2 * static_cast<int>(map.node_count()); ++robot) {
    bel = hmm.predict(bel);
    const SelectorOptions& shared = robot % 2 == 0 ? forest : steps_only;
    const SearchContext ctx{map, hmm, bel, NodeId(robot / 2), 0.0};
    const auto own = score_candidates(ctx, SelectorKind::kFull);
    const auto with_steps = score_candidates(ctx, SelectorKind::kFull, shared);
    const RouteTree tree = robot_route_tree(map, NodeId(robot / 2));
    ASSERT_EQ(own.size(), with_steps.size());
    for (std::size_t k = 0; k < own.size(); ++k) {
      const CandidateScore &a = own[k], &b = with_steps[k];
      ASSERT_EQ(a.candidate, b.candidate) << robot / 2 << " -> " << k;
      if (!a.candidate) continue;
      off_tree += a.route != tree.route_to(NodeId(static_cast<std::int32_t>(k))) ? 1 : 0;
      EXPECT_EQ(a.route, b.route) << robot / 2 << " -> " << k;
      EXPECT_EQ(a.rotate_at, b.rotate_at) << robot / 2 << " -> " << k;
      EXPECT_TRUE(test::same_bits(a.score, b.score)) << robot / 2 << " -> " << k;
      EXPECT_TRUE(test::same_bits(a.alpha, b.alpha)) << robot / 2 << " -> " << k;
      EXPECT_EQ(a.arrival_step, b.arrival_step) << robot / 2 << " -> " << k;
    }
  }
  EXPECT_GT(off_tree, 0u);  // the loop's ties: robot_route() and the tree disagree somewhere
}

}  // namespace
}  // namespace foresight::search

namespace foresight::search {
namespace {

// A fine belief proportional to the stationary masses lumps onto the
// occupation likelihood, and predicting it lumps onto P's predictions: the
// scores match the node chain's up to rounding. A fine belief of the wrong
// size is refused.
TEST(SearchSelectorFineBelief, AStationaryFineBeliefScoresLikeTheNodeChain) {
  const CompiledMap map = test::loop_map();
  const PersonHmm hmm = PersonHmm::build(map, map.person);
  const FineBelief fine = hmm.fine_chain().stationary();
  Belief lumped;
  hmm.fine_chain().lump_into(fine, lumped);
  for (SelectorKind kind : {SelectorKind::kLimited, SelectorKind::kFull}) {
    const auto nodes = score_candidates(SearchContext{map, hmm, hmm.initial_belief(), NodeId(0), 0.0}, kind);
    const auto legs = score_candidates(SearchContext{map, hmm, lumped, NodeId(0), 0.0, &fine}, kind);
    ASSERT_EQ(nodes.size(), legs.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      EXPECT_EQ(nodes[k].candidate, legs[k].candidate);
      EXPECT_NEAR(nodes[k].score, legs[k].score, 1e-12) << to_string(kind) << " node " << k;
    }
  }
  const FineBelief wrong = FineBelief::Ones(2);
  EXPECT_THROW(score_candidates(SearchContext{map, hmm, lumped, NodeId(0), 0.0, &wrong}, SelectorKind::kFull),
               std::invalid_argument);
}

}  // namespace
}  // namespace foresight::search
