#include "foresight/runtime/search/person_hmm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace foresight {
namespace {

constexpr double kTol = 1e-12;

NodeId node(int i) { return NodeId(i); }

std::vector<NodeId> nodes(std::initializer_list<int> ids) {
  std::vector<NodeId> out;
  for (int i : ids) out.emplace_back(i);
  return out;
}

void add_edge(CompiledMap& map, int u, int v) {
  GraphEdge e;
  e.u = NodeId(u);
  e.v = NodeId(v);
  const Point2 a = map.nodes[static_cast<std::size_t>(u)].position;
  const Point2 b = map.nodes[static_cast<std::size_t>(v)].position;
  e.length_m = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
  e.robot_passable = e.human_passable = true;
  map.edges.push_back(e);
}

void add_destination(CompiledMap& map, const char* name, int n) {
  map.destinations.push_back({name, NodeId(n)});
  map.nodes[static_cast<std::size_t>(n)].kind = NodeKind::kDestination;
  map.nodes[static_cast<std::size_t>(n)].name = name;
}

TypicalPath path(int from, int to, std::vector<NodeId> on_graph, double weight = 1.0) {
  TypicalPath p;
  p.from = from;
  p.to = to;
  p.weight = weight;
  p.nodes = std::move(on_graph);
  return p;
}

// Clock: node_spacing 1.5 m / robot 1 m/s -> dt = 1.5 s. Sensor: γ from 0.1 at
// 0 m to 0.5 at 10 m.
AgentParameters parameters(double speed_min, double speed_max, double wait_min, double wait_max) {
  AgentParameters p;
  p.graph.node_spacing_m = 1.5;
  p.robot.speed_mps = 1.0;
  p.robot.range_m = 10.0;
  p.human.speed_min_mps = speed_min;
  p.human.speed_max_mps = speed_max;
  p.human.wait_min_s = wait_min;
  p.human.wait_max_s = wait_max;
  p.sensor.false_negative_near = 0.1;
  p.sensor.false_negative_far = 0.5;
  return p;
}

// Nodes 0-1-2-3 on the x axis 1.5 m apart; destinations A (node 0) and B (node 3);
// the person alternates A -> B -> A along the line.
struct LineFixture {
  CompiledMap map;
  PersonModel person;
};

LineFixture four_node_line(double speed_min, double speed_max, double wait_min = 3.0, double wait_max = 6.0) {
  LineFixture f;
  f.map.parameters = parameters(speed_min, speed_max, wait_min, wait_max);
  for (int i = 0; i < 4; ++i) {
    GraphNode n;
    n.position = {1.5 * i, 0.0};
    f.map.nodes.push_back(n);
  }
  for (int i = 0; i < 3; ++i) add_edge(f.map, i, i + 1);
  add_destination(f.map, "A", 0);
  add_destination(f.map, "B", 3);
  f.person.transition = {{0.0, 1.0}, {1.0, 0.0}};
  f.person.human = f.map.parameters.human;
  f.person.paths = {path(0, 1, nodes({0, 1, 2, 3})), path(1, 0, nodes({3, 2, 1, 0}))};
  return f;
}

// 6 x 4 grid 1.5 m apart (id = 6y + x), 4-neighbour edges. Destinations
// A = 0 (lower left), B = 5 (lower right), C = 23 (upper right). Typical paths
// run along the border only, so the 8 interior nodes are on no path.
struct GridFixture {
  CompiledMap map;
  PersonModel person;
  std::vector<int> off_path = {7, 8, 9, 10, 13, 14, 15, 16};
};

GridFixture grid(double wait_min = 10.0, double wait_max = 60.0) {
  GridFixture f;
  f.map.parameters = parameters(0.5, 1.2, wait_min, wait_max);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      GraphNode n;
      n.position = {1.5 * x, 1.5 * y};
      f.map.nodes.push_back(n);
    }
  }
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 6; ++x) {
      if (x + 1 < 6) add_edge(f.map, 6 * y + x, 6 * y + x + 1);
      if (y + 1 < 4) add_edge(f.map, 6 * y + x, 6 * (y + 1) + x);
    }
  }
  f.map.rebuild_adjacency();
  add_destination(f.map, "A", 0);
  add_destination(f.map, "B", 5);
  add_destination(f.map, "C", 23);
  f.person.transition = {{0.0, 0.6, 0.4}, {0.5, 0.0, 0.5}, {0.2, 0.8, 0.0}};
  f.person.human = f.map.parameters.human;
  f.person.paths = {
      path(0, 1, nodes({0, 1, 2, 3, 4, 5})),
      path(1, 0, nodes({5, 4, 3, 2, 1, 0})),
      path(1, 2, nodes({5, 11, 17, 23})),
      path(2, 1, nodes({23, 17, 11, 5})),
      path(0, 2, nodes({0, 6, 12, 18, 19, 20, 21, 22, 23})),
      path(2, 0, nodes({23, 22, 21, 20, 19, 18, 12, 6, 0})),
  };
  return f;
}

void expect_column_stochastic(const search::PersonHmm& hmm) {
  const search::TransitionMatrix& p = hmm.transition();
  for (Eigen::Index j = 0; j < p.cols(); ++j) {
    double sum = 0.0;
    for (search::TransitionMatrix::InnerIterator it(p, j); it; ++it) {
      EXPECT_GE(it.value(), 0.0) << "p(" << it.row() << " | " << j << ")";
      sum += it.value();
    }
    EXPECT_NEAR(sum, 1.0, kTol) << "column " << j;
  }
}

// ---------------------------------------------------------------------------
// The 4-node line by hand.
//
// Speed [0.25, 0.75] -> v = 0.5 m/s, dt = 1.5 s: the person advances
// s = 0.75 m per step, half an edge, so on the path they move on with
// probability s/L = 0.5 and stay with 0.5 (expected 2 steps = 3 s = L/v per
// edge). Wait [3, 6] s -> w = 4.5 s = W = 3 steps. The destination chain
// alternates, so its stationary distribution is π = (0.5, 0.5) and each path
// is started at rate f = 0.5.
//
// Occupancies μ (expected steps × rate):
//   node 0: waiting at A 0.5·3 = 1.5, walking A→B from node 0: 0.5·2 = 1 -> 2.5
//   node 1: walking A→B 0.5·2 = 1, walking B→A 0.5·2 = 1                 -> 2
//   node 2: 2 (mirror of node 1),   node 3: 2.5 (mirror of node 0)
// total 9, so the occupation likelihood is (2.5, 2, 2, 2.5) / 9.
//
// Columns of P (occupancy-weighted mixture of the fine states at the node):
//   p(.|0): waiting stays (1.5), A→B walker stays 0.5 / moves to 1 0.5 (of 1)
//           -> p(0|0) = (1.5 + 0.5)/2.5 = 0.8, p(1|0) = 0.5/2.5 = 0.2
//   p(.|1): A→B walker stays 0.5 / to 2 0.5; B→A walker stays 0.5 / to 0 0.5
//           -> p(1|1) = 0.5, p(2|1) = 0.25, p(0|1) = 0.25
//   p(.|2): p(2|2) = 0.5, p(3|2) = 0.25, p(1|2) = 0.25
//   p(.|3): p(3|3) = 0.8, p(2|3) = 0.2
// ---------------------------------------------------------------------------

search::TransitionMatrix hand_transition() {
  search::TransitionMatrix p(4, 4);
  std::vector<Eigen::Triplet<double>> t = {
      {0, 0, 0.8},  {1, 0, 0.2},                // column 0
      {0, 1, 0.25}, {1, 1, 0.5}, {2, 1, 0.25},  // column 1
      {1, 2, 0.25}, {2, 2, 0.5}, {3, 2, 0.25},  // column 2
      {2, 3, 0.2},  {3, 3, 0.8},                // column 3
  };
  p.setFromTriplets(t.begin(), t.end());
  return p;
}

TEST(PersonHmm, FourNodeLineTransitionMatchesHandComputation) {
  const LineFixture f = four_node_line(0.25, 0.75);
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  const Eigen::MatrixXd expected = Eigen::MatrixXd(hand_transition());
  const Eigen::MatrixXd actual = Eigen::MatrixXd(hmm.transition());
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(actual(i, j), expected(i, j), kTol) << "p(" << i << " | " << j << ")";
  }
  EXPECT_NEAR(hmm.transition_probability(node(1), node(0)), 0.2, kTol);
  EXPECT_EQ(hmm.transition().nonZeros(), 10);
}

TEST(PersonHmm, FourNodeLineOccupationLikelihoodMatchesHandComputation) {
  const LineFixture f = four_node_line(0.25, 0.75);
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  const search::Belief& occ = hmm.occupation_likelihood();
  ASSERT_EQ(occ.size(), 4);
  EXPECT_NEAR(occ[0], 2.5 / 9.0, kTol);
  EXPECT_NEAR(occ[1], 2.0 / 9.0, kTol);
  EXPECT_NEAR(occ[2], 2.0 / 9.0, kTol);
  EXPECT_NEAR(occ[3], 2.5 / 9.0, kTol);
  EXPECT_NEAR((hmm.initial_belief() - occ).cwiseAbs().maxCoeff(), 0.0, 0.0);
}

TEST(PersonHmm, Eq32PredictionByHand) {
  const search::PersonHmm hmm =
      search::PersonHmm::from_transition(hand_transition(), search::Belief::Constant(4, 0.25),
                                         {{0.0, 0.0}, {1.5, 0.0}, {3.0, 0.0}, {4.5, 0.0}}, {0.1, 0.5}, 10.0);
  search::Belief b = search::Belief::Zero(4);
  b[0] = 1.0;
  // Bel_1(i) = Σ_j p(i|j) Bel_0(j) = p(i|0): (0.8, 0.2, 0, 0).
  const search::Belief b1 = hmm.predict(b);
  EXPECT_NEAR(b1[0], 0.8, kTol);
  EXPECT_NEAR(b1[1], 0.2, kTol);
  EXPECT_NEAR(b1[2], 0.0, kTol);
  EXPECT_NEAR(b1[3], 0.0, kTol);
  // Bel_2(0) = 0.8·0.8 + 0.25·0.2 = 0.69; Bel_2(1) = 0.2·0.8 + 0.5·0.2 = 0.26;
  // Bel_2(2) = 0.25·0.2 = 0.05; Bel_2(3) = 0.
  const search::Belief b2 = hmm.predict(b1);
  EXPECT_NEAR(b2[0], 0.69, kTol);
  EXPECT_NEAR(b2[1], 0.26, kTol);
  EXPECT_NEAR(b2[2], 0.05, kTol);
  EXPECT_NEAR(b2[3], 0.0, kTol);

  // The learned model predicts the same.
  const LineFixture f = four_node_line(0.25, 0.75);
  const search::Belief learned = search::PersonHmm::build(f.map, f.person).predict(b1);
  EXPECT_NEAR((learned - b2).cwiseAbs().maxCoeff(), 0.0, kTol);
}

TEST(PersonHmm, Eq33NegativeObservationByHand) {
  const LineFixture f = four_node_line(0.25, 0.75);
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  search::Belief prior(4);
  prior << 0.69, 0.26, 0.05, 0.0;
  // Robot at node 0 sees nodes 0 and 1: γ_0 = γ(0 m) = 0.1,
  // γ_1 = γ(1.5 m) = 0.1 + 0.4·1.5/10 = 0.16.
  EXPECT_NEAR(hmm.false_negative_at(node(0), {0.0, 0.0}), 0.1, kTol);
  EXPECT_NEAR(hmm.false_negative_at(node(1), {0.0, 0.0}), 0.16, kTol);
  // Unnormalised: (0.069, 0.0416, 0.05, 0), sum 0.1606 = p(miss).
  const search::NegativeObservationUpdate u = hmm.observe_negative(prior, nodes({0, 1}), {0.0, 0.0});
  EXPECT_FALSE(u.degenerate);
  EXPECT_NEAR(u.miss_likelihood, 0.1606, kTol);
  EXPECT_NEAR(u.belief[0], 0.069 / 0.1606, kTol);   // 0.42964
  EXPECT_NEAR(u.belief[1], 0.0416 / 0.1606, kTol);  // 0.25903
  EXPECT_NEAR(u.belief[2], 0.05 / 0.1606, kTol);    // 0.31133
  EXPECT_NEAR(u.belief[3], 0.0, kTol);
  EXPECT_NEAR(u.belief.sum(), 1.0, kTol);

  // A node listed twice is observed once.
  const search::NegativeObservationUpdate twice = hmm.observe_negative(prior, nodes({0, 1, 0}), {0.0, 0.0});
  EXPECT_NEAR((twice.belief - u.belief).cwiseAbs().maxCoeff(), 0.0, kTol);
  // Nothing observed: nothing changes.
  const search::NegativeObservationUpdate none = hmm.observe_negative(prior, {}, {0.0, 0.0});
  EXPECT_NEAR(none.miss_likelihood, 1.0, kTol);
  EXPECT_NEAR((none.belief - prior).cwiseAbs().maxCoeff(), 0.0, kTol);
}

TEST(PersonHmm, FasterThanOneEdgePerStepSkipsAhead) {
  // Speed [1, 2] -> v = 1.5 m/s, s = 2.25 m = 1.5 edges per step. From node 0
  // the walker reaches arc 2.25 m, halfway between nodes 1 and 2: 0.5 each, no
  // stay (1 step of occupancy, rate 0.5 -> μ 0.5). Waiting: 0.5·3 = 1.5.
  // p(0|0) = 1.5/2 = 0.75, p(1|0) = p(2|0) = 0.25/2 = 0.125.
  const LineFixture f = four_node_line(1.0, 2.0);
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  EXPECT_NEAR(hmm.transition_probability(node(0), node(0)), 0.75, kTol);
  EXPECT_NEAR(hmm.transition_probability(node(1), node(0)), 0.125, kTol);
  EXPECT_NEAR(hmm.transition_probability(node(2), node(0)), 0.125, kTol);
  EXPECT_NEAR(hmm.transition_probability(node(3), node(0)), 0.0, kTol);
  expect_column_stochastic(hmm);
}

TEST(PersonHmm, WalkingTimePerEdgeMatchesEdgeLengthOverSpeed) {
  // Speed [0.2, 0.4] -> v = 0.3 m/s, s = 0.45 m: an inner node's dwell is
  // 1/(1 - p(i|i)) = L/s = 1.5/0.45 steps.
  const LineFixture f = four_node_line(0.2, 0.4);
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  EXPECT_NEAR(1.0 / (1.0 - hmm.transition_probability(node(1), node(1))), 1.5 / 0.45, 1e-9);
  // Destination dwell: W = 3 waiting steps plus L/s steps until node 1 is passed.
  EXPECT_NEAR(1.0 / (1.0 - hmm.transition_probability(node(0), node(0))), 3.0 + 1.5 / 0.45, 1e-9);
}

// ---------------------------------------------------------------------------
// Properties on the grid.
// ---------------------------------------------------------------------------

TEST(PersonHmm, ColumnsSumToOneAndOccupationIsStationary) {
  const GridFixture f = grid();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  ASSERT_EQ(hmm.node_count(), 24u);
  expect_column_stochastic(hmm);
  // Sparse: at most self-loop + two path neighbours per node, never dense.
  EXPECT_LE(hmm.transition().nonZeros(), 24 * 4);
  const search::Belief& occ = hmm.occupation_likelihood();
  EXPECT_NEAR(occ.sum(), 1.0, kTol);
  EXPECT_GE(occ.minCoeff(), 0.0);
  // The occupation likelihood is the stationary distribution of P.
  EXPECT_NEAR((hmm.predict(occ) - occ).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  // Off-path nodes: self-loop and no occupancy.
  for (int i : f.off_path) {
    EXPECT_EQ(occ[i], 0.0) << "node " << i;
    EXPECT_EQ(hmm.transition_probability(node(i), node(i)), 1.0) << "node " << i;
  }
}

TEST(PersonHmm, MassSpreadsAlongTypicalPathsOnly) {
  const GridFixture f = grid();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  search::Belief b = search::Belief::Zero(24);
  b[0] = 1.0;  // at destination A
  const std::vector<search::Belief> future = hmm.predict_steps(b, 300);
  ASSERT_EQ(future.size(), 300u);
  for (const search::Belief& bt : future) {
    EXPECT_NEAR(bt.sum(), 1.0, kTol);
    for (int i : f.off_path) ASSERT_EQ(bt[i], 0.0) << "node " << i;
  }
  // Every node on a path has been reached.
  for (int i = 0; i < 24; ++i) {
    if (std::find(f.off_path.begin(), f.off_path.end(), i) == f.off_path.end()) {
      EXPECT_GT(future.back()[i], 0.0) << "node " << i;
    }
  }
}

TEST(PersonHmm, PredictStepsEqualsRepeatedPredict) {
  const GridFixture f = grid();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  search::Belief b = search::Belief::Zero(24);
  b[23] = 1.0;
  const std::vector<search::Belief> future = hmm.predict_steps(b, 5);
  ASSERT_EQ(future.size(), 5u);
  search::Belief step = b;
  for (const search::Belief& bt : future) {
    step = hmm.predict(step);
    EXPECT_NEAR((bt - step).cwiseAbs().maxCoeff(), 0.0, kTol);
  }
  EXPECT_TRUE(hmm.predict_steps(b, 0).empty());
}

TEST(PersonHmm, BeliefStaysNormalisedWithObservations) {
  const GridFixture f = grid();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  search::Belief b = hmm.initial_belief();
  for (int t = 0; t < 2000; ++t) {
    b = hmm.predict(b);
    // The robot circles the border and looks at the nodes within 3 m.
    const Point2 robot = f.map.nodes[static_cast<std::size_t>((t / 5) % 6)].position;
    std::vector<NodeId> seen;
    for (int i = 0; i < 24; ++i) {
      const Point2 p = f.map.nodes[static_cast<std::size_t>(i)].position;
      if (std::hypot(p.x_m - robot.x_m, p.y_m - robot.y_m) <= 3.0) seen.emplace_back(i);
    }
    const search::NegativeObservationUpdate u = hmm.observe_negative(b, seen, robot);
    ASSERT_FALSE(u.degenerate);
    b = u.belief;
    ASSERT_NEAR(b.sum(), 1.0, kTol) << "step " << t;
    ASSERT_GE(b.minCoeff(), 0.0);
  }
  for (int i : f.off_path) EXPECT_EQ(b[i], 0.0);
}

TEST(PersonHmm, NegativeObservationMovesMassOutOfObservedNodes) {
  const GridFixture f = grid();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  const search::Belief prior = hmm.occupation_likelihood();
  const std::vector<NodeId> seen = nodes({0, 1, 2, 6});
  const Point2 robot = f.map.nodes[0].position;
  const search::NegativeObservationUpdate u = hmm.observe_negative(prior, seen, robot);
  ASSERT_FALSE(u.degenerate);
  EXPECT_LT(u.miss_likelihood, 1.0);
  double observed_before = 0.0;
  double observed_after = 0.0;
  for (NodeId n : seen) {
    EXPECT_LT(u.belief[n.value], prior[n.value]) << "node " << n.value;
    observed_before += prior[n.value];
    observed_after += u.belief[n.value];
  }
  EXPECT_LT(observed_after, observed_before);
  for (int i : {3, 4, 5, 23}) EXPECT_GT(u.belief[i], prior[i]) << "node " << i;
  for (int i : f.off_path) EXPECT_EQ(u.belief[i], 0.0);
}

TEST(PersonHmm, FarObservedNodeKeepsMoreBeliefThanNearOne) {
  // Three nodes at 0, 5 and 10 m from the robot, equal prior, all observed:
  // γ = 0.1, 0.3, 0.5, so the posterior is (0.1, 0.3, 0.5)/0.9.
  search::TransitionMatrix identity(3, 3);
  identity.setIdentity();
  const search::PersonHmm hmm = search::PersonHmm::from_transition(
      identity, search::Belief::Constant(3, 1.0 / 3.0), {{0.0, 0.0}, {5.0, 0.0}, {10.0, 0.0}}, {0.1, 0.5}, 10.0);
  const search::NegativeObservationUpdate u =
      hmm.observe_negative(search::Belief::Constant(3, 1.0 / 3.0), nodes({0, 1, 2}), {0.0, 0.0});
  EXPECT_GT(u.belief[2], u.belief[1]);
  EXPECT_GT(u.belief[1], u.belief[0]);
  EXPECT_NEAR(u.belief[0], 0.1 / 0.9, kTol);
  EXPECT_NEAR(u.belief[1], 0.3 / 0.9, kTol);
  EXPECT_NEAR(u.belief[2], 0.5 / 0.9, kTol);
  EXPECT_NEAR(u.miss_likelihood, 0.3, kTol);
}

TEST(PersonHmm, FalseNegativeProbabilityIsLinearInDistanceAndClamped) {
  const SensorParameters s{0.05, 0.15};
  EXPECT_NEAR(false_negative_probability(s, 10.0, 0.0), 0.05, kTol);
  EXPECT_NEAR(false_negative_probability(s, 10.0, 2.5), 0.075, kTol);
  EXPECT_NEAR(false_negative_probability(s, 10.0, 10.0), 0.15, kTol);
  EXPECT_NEAR(false_negative_probability(s, 10.0, 25.0), 0.15, kTol);
  EXPECT_NEAR(false_negative_probability(s, 10.0, -1.0), 0.05, kTol);
}

TEST(PersonHmm, ObservationThatWouldEraseAllMassKeepsThePrior) {
  search::TransitionMatrix identity(3, 3);
  identity.setIdentity();
  // A perfect sensor (γ = 0 everywhere) that sees every node holding belief.
  const search::PersonHmm hmm = search::PersonHmm::from_transition(
      identity, search::Belief::Constant(3, 1.0 / 3.0), {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}, {0.0, 0.0}, 10.0);
  search::Belief prior(3);
  prior << 0.5, 0.5, 0.0;
  const search::NegativeObservationUpdate u = hmm.observe_negative(prior, nodes({0, 1}), {0.0, 0.0});
  EXPECT_TRUE(u.degenerate);
  EXPECT_EQ(u.miss_likelihood, 0.0);
  EXPECT_NEAR((u.belief - prior).cwiseAbs().maxCoeff(), 0.0, 0.0);
  // Not degenerate as long as some mass is unobserved.
  const search::NegativeObservationUpdate partial = hmm.observe_negative(prior, nodes({0}), {0.0, 0.0});
  EXPECT_FALSE(partial.degenerate);
  EXPECT_NEAR(partial.belief[1], 1.0, kTol);
}

TEST(PersonHmm, OccupationAtDestinationsGrowsWithWaitingTime) {
  const search::PersonHmm short_wait = search::PersonHmm::build(grid(5.0, 15.0).map, grid(5.0, 15.0).person);
  const search::PersonHmm long_wait = search::PersonHmm::build(grid(100.0, 300.0).map, grid(100.0, 300.0).person);
  for (int dest : {0, 5, 23}) {
    EXPECT_GT(long_wait.occupation_likelihood()[dest], short_wait.occupation_likelihood()[dest]) << dest;
  }
  // A corridor node gets less of the time when the person waits longer.
  EXPECT_LT(long_wait.occupation_likelihood()[2], short_wait.occupation_likelihood()[2]);
  // With long waits the destinations dominate every path node.
  for (int i = 0; i < 24; ++i) {
    if (i == 0 || i == 5 || i == 23) continue;
    EXPECT_GT(long_wait.occupation_likelihood()[0], long_wait.occupation_likelihood()[i]) << i;
  }
}

TEST(PersonHmm, DepartureSplitsByTransitionProbabilityAndPathWeight) {
  // Line B(0) - 1 - A(2) - 3 - C(4): from A the person goes to B with 0.7 and
  // to C with 0.3; walkers arriving at A end there, so only departures leave
  // node A: p(1|2) / p(3|2) = 0.7 / 0.3.
  CompiledMap map;
  map.parameters = parameters(0.5, 1.2, 10.0, 60.0);
  for (int i = 0; i < 5; ++i) {
    GraphNode n;
    n.position = {1.5 * i, 0.0};
    map.nodes.push_back(n);
  }
  for (int i = 0; i < 4; ++i) add_edge(map, i, i + 1);
  add_destination(map, "A", 2);
  add_destination(map, "B", 0);
  add_destination(map, "C", 4);
  PersonModel person;
  person.human = map.parameters.human;
  person.transition = {{0.0, 0.7, 0.3}, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  person.paths = {path(0, 1, nodes({2, 1, 0})), path(0, 2, nodes({2, 3, 4})), path(1, 0, nodes({0, 1, 2})),
                  path(2, 0, nodes({4, 3, 2}))};
  const search::PersonHmm hmm = search::PersonHmm::build(map, person);
  expect_column_stochastic(hmm);
  EXPECT_NEAR(hmm.transition_probability(node(1), node(2)) / hmm.transition_probability(node(3), node(2)), 0.7 / 0.3,
              1e-9);

  // Two routes A -> B of weight 3 and 1 around a square 0-1-2-3: upper 0-1-2,
  // lower 0-3-2; the way back uses the upper route.
  CompiledMap square;
  square.parameters = map.parameters;
  for (Point2 p : {Point2{0.0, 0.0}, Point2{1.5, 1.5}, Point2{3.0, 0.0}, Point2{1.5, -1.5}}) {
    GraphNode n;
    n.position = p;
    square.nodes.push_back(n);
  }
  add_edge(square, 0, 1);
  add_edge(square, 1, 2);
  add_edge(square, 2, 3);
  add_edge(square, 3, 0);
  add_destination(square, "A", 0);
  add_destination(square, "B", 2);
  PersonModel routes;
  routes.human = square.parameters.human;
  routes.transition = {{0.0, 1.0}, {1.0, 0.0}};
  routes.paths = {path(0, 1, nodes({0, 1, 2}), 3.0), path(0, 1, nodes({0, 3, 2}), 1.0),
                  path(1, 0, nodes({2, 1, 0}), 1.0)};
  const search::PersonHmm weighted = search::PersonHmm::build(square, routes);
  expect_column_stochastic(weighted);
  EXPECT_NEAR(weighted.transition_probability(node(1), node(0)) / weighted.transition_probability(node(3), node(0)),
              3.0, 1e-9);
  // Node 3 is on the light route only, but it is walked: it holds belief.
  EXPECT_GT(weighted.occupation_likelihood()[3], 0.0);
  EXPECT_LT(weighted.occupation_likelihood()[3], weighted.occupation_likelihood()[1]);
}

// ---------------------------------------------------------------------------
// Bad models are refused, never half-built.
// ---------------------------------------------------------------------------

TEST(PersonHmm, FromTransitionRejectsInvalidModels) {
  const std::vector<Point2> positions = {{0.0, 0.0}, {1.0, 0.0}};
  search::TransitionMatrix good(2, 2);
  good.setIdentity();
  const search::Belief uniform = search::Belief::Constant(2, 0.5);
  EXPECT_NO_THROW(search::PersonHmm::from_transition(good, uniform, positions, {0.1, 0.2}, 10.0));

  search::TransitionMatrix leaky(2, 2);
  leaky.insert(0, 0) = 0.9;  // column 0 sums to 0.9
  leaky.insert(1, 1) = 1.0;
  EXPECT_THROW(search::PersonHmm::from_transition(leaky, uniform, positions, {0.1, 0.2}, 10.0), std::invalid_argument);

  search::TransitionMatrix negative(2, 2);
  negative.insert(0, 0) = 1.5;
  negative.insert(1, 0) = -0.5;
  negative.insert(1, 1) = 1.0;
  EXPECT_THROW(search::PersonHmm::from_transition(negative, uniform, positions, {0.1, 0.2}, 10.0),
               std::invalid_argument);

  EXPECT_THROW(search::PersonHmm::from_transition(good, search::Belief::Constant(2, 0.4), positions, {0.1, 0.2}, 10.0),
               std::invalid_argument);
  EXPECT_THROW(
      search::PersonHmm::from_transition(good, search::Belief::Constant(3, 1.0 / 3), positions, {0.1, 0.2}, 10.0),
      std::invalid_argument);
  EXPECT_THROW(search::PersonHmm::from_transition(good, uniform, positions, {0.1, 1.2}, 10.0), std::invalid_argument);

  const search::PersonHmm hmm = search::PersonHmm::from_transition(good, uniform, positions, {0.1, 0.2}, 10.0);
  EXPECT_THROW(hmm.predict(search::Belief::Constant(3, 1.0 / 3)), std::invalid_argument);
  EXPECT_THROW(hmm.observe_negative(uniform, nodes({2}), {0.0, 0.0}), std::invalid_argument);
}

TEST(PersonHmm, BuildRejectsModelsThatDoNotFitTheMap) {
  {
    LineFixture f = four_node_line(0.25, 0.75);
    f.person.paths[0].nodes = nodes({0, 1, 2});  // ends before B
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
  {
    LineFixture f = four_node_line(0.25, 0.75);
    f.person.paths[1].nodes = nodes({3, 2, 1, 7});  // not a graph node
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
  {
    LineFixture f = four_node_line(0.25, 0.75);
    f.person.paths[0].to = 5;  // no such destination
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
  {
    LineFixture f = four_node_line(0.25, 0.75);
    f.person.transition = {{0.0, 1.0}};  // one row for two destinations
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
  {
    LineFixture f = four_node_line(0.0, 0.0);  // the person never moves
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
  {
    LineFixture f = four_node_line(0.25, 0.75);
    f.map.destinations.clear();
    f.person.transition.clear();
    f.person.paths.clear();
    EXPECT_THROW(search::PersonHmm::build(f.map, f.person), std::invalid_argument);
  }
}

TEST(PersonHmm, PairWithoutTypicalPathIsNotWalked) {
  // A -> B has a path, B -> A has none: B keeps the person, so in the long run
  // every bit of belief ends there, and P is still column-stochastic.
  LineFixture f = four_node_line(0.25, 0.75);
  f.person.paths.pop_back();
  const search::PersonHmm hmm = search::PersonHmm::build(f.map, f.person);
  expect_column_stochastic(hmm);
  EXPECT_EQ(hmm.transition_probability(node(3), node(3)), 1.0);
  EXPECT_NEAR(hmm.occupation_likelihood()[3], 1.0, 1e-9);
  search::Belief b = search::Belief::Zero(4);
  b[0] = 1.0;
  const std::vector<search::Belief> future = hmm.predict_steps(b, 400);
  EXPECT_GT(future.back()[3], 0.99);
}

}  // namespace
}  // namespace foresight
