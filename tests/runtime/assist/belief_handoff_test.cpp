#include "foresight/runtime/assist/belief_handoff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "runtime/assist/assist_test_support.hpp"

namespace foresight {
namespace {

// Share of the weight on hypotheses walking a path through the cross corridor (node 20).
double cross_corridor_share(const CompiledMap& m, const std::vector<follow::LegHypothesis>& hs) {
  double cross = 0.0, total = 0.0;
  for (const follow::LegHypothesis& h : hs) {
    total += h.weight;
    if (h.path < 0) continue;
    for (NodeId k : m.person.paths[static_cast<std::size_t>(h.path)].nodes)
      if (k.value == 20) {
        cross += h.weight;
        break;
      }
  }
  return cross / total;
}

search::Belief point_belief(std::size_t n, int node) {
  search::Belief b = search::Belief::Zero(static_cast<Eigen::Index>(n));
  b[node] = 1.0;
  return b;
}

// Weight 3 walking path 0 past its node 2, weight 1 waiting at destination 1.
std::vector<follow::LegHypothesis> walking_and_waiting() {
  std::vector<follow::LegHypothesis> hs(2);
  hs[0].path = 0;
  hs[0].path_index = 2;
  hs[0].weight = 3.0;
  hs[1].destination = 1;
  hs[1].weight = 1.0;
  return hs;
}

// 400 particles drawn from walking_and_waiting().
follow::GraphParticleFilter walking_and_waiting_filter(const CompiledMap& m, follow::ParticleFilterOptions& o) {
  o.particle_count = 400;
  return follow::GraphParticleFilter::create_from(m, walking_and_waiting(), sim::Rng(5), o);
}

// Found at node 3 (6, 1.5), where the bottom of the ring meets the cross
// corridor: the legs the search belief supports explain the detection.
TEST(BeliefHandoff, LegsComeFromWhereTheSearchBelievedThePersonWas) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const Point2 z = m.nodes[3].position;
  const auto in_corridor = assist::hypotheses_from_belief(m, hmm, point_belief(m.node_count(), 20), z);
  const auto on_ring = assist::hypotheses_from_belief(m, hmm, point_belief(m.node_count(), 2), z);
  ASSERT_FALSE(in_corridor.empty());
  ASSERT_FALSE(on_ring.empty());
  EXPECT_GT(cross_corridor_share(m, in_corridor), 0.99);
  EXPECT_LT(cross_corridor_share(m, on_ring), cross_corridor_share(m, assist::hypotheses_uniform(m, hmm, z)));
  // Only fine states near the detection.
  for (const follow::LegHypothesis& h : on_ring) {
    const NodeId k =
        h.path >= 0 ? m.person.paths[static_cast<std::size_t>(h.path)].nodes[static_cast<std::size_t>(h.path_index)]
                    : m.destinations[static_cast<std::size_t>(h.destination)].node;
    EXPECT_LE(distance_m(m.nodes[k.index()].position, z), assist::HandoffOptions{}.radius_m + 1e-9);
  }
}

TEST(BeliefHandoff, UniformGuessWeighsByDistanceOnly) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const auto hs = assist::hypotheses_uniform(m, hmm, m.nodes[3].position);
  std::map<std::int32_t, double> per_node;  // node -> weight, equal for every state there
  for (const follow::LegHypothesis& h : hs) {
    const NodeId k =
        h.path >= 0 ? m.person.paths[static_cast<std::size_t>(h.path)].nodes[static_cast<std::size_t>(h.path_index)]
                    : m.destinations[static_cast<std::size_t>(h.destination)].node;
    auto it = per_node.emplace(k.value, h.weight).first;
    EXPECT_DOUBLE_EQ(it->second, h.weight) << "node " << k.value;
  }
  EXPECT_DOUBLE_EQ(per_node.at(3), 1.0);
  EXPECT_LT(per_node.at(2), 1.0);
}

TEST(BeliefHandoff, ABeliefWithNoMassNearTheDetectionFallsBackToTheModel) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const auto hs = assist::hypotheses_from_belief(m, hmm, point_belief(m.node_count(), 13), m.nodes[3].position);
  EXPECT_FALSE(hs.empty());
}

TEST(BeliefHandoff, FilterStartsOnTheHypotheses) {
  const CompiledMap m = test::assist_loop_map();
  follow::ParticleFilterOptions o;
  const follow::GraphParticleFilter f = walking_and_waiting_filter(m, o);
  int walking = 0;
  for (const follow::Particle& p : f.particles()) {
    if (p.waiting) {
      EXPECT_EQ(p.destination, 1);
      EXPECT_EQ(p.node, m.destinations[1].node);
    } else {
      ++walking;
      EXPECT_EQ(p.path, 0);
      EXPECT_EQ(p.node, m.person.paths[0].nodes[2]);
    }
  }
  EXPECT_EQ(walking, 300) << "systematic draw: exactly the weights' shares";
  std::vector<follow::LegHypothesis> none(1);
  none[0].destination = 0;
  EXPECT_THROW(follow::GraphParticleFilter::create_from(m, none, sim::Rng(5), o), std::invalid_argument);
  none[0].weight = 1.0;
  none[0].destination = 9;
  EXPECT_THROW(follow::GraphParticleFilter::create_from(m, none, sim::Rng(5), o), std::invalid_argument);
}

TEST(BeliefHandoff, RefindBeliefIsTheFilterMixedWithTheOccupation) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  follow::GraphParticleFilter f = follow::GraphParticleFilter::create(m, 0, sim::Rng(3));
  for (int i = 0; i < 3; ++i) f.predict();
  assist::HandoffOptions o;
  o.alternative = assist::RefindAlternative::kOccupation;
  const search::Belief& occ = hmm.occupation_likelihood();
  double weight = -1.0;
  const search::Belief b = assist::belief_from_filter(f, hmm, occ, 0.0, -50.0, o, &weight);
  EXPECT_EQ(weight, o.prior_mix) << "kOccupation ignores the evidence";
  EXPECT_NEAR(b.sum(), 1.0, 1e-12);
  const std::vector<double> h = f.node_histogram();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (occ[k] > 0.0) {
      EXPECT_NEAR(b[k], (1.0 - o.prior_mix) * h[i] + o.prior_mix * occ[k], 1e-12) << i;
    }
  }
  o.prior_mix = 1.0;
  EXPECT_TRUE((assist::belief_from_filter(f, hmm, occ, 0.0, 0.0, o) - occ).cwiseAbs().maxCoeff() < 1e-12);
  o.prior_mix = 1.5;
  EXPECT_THROW(assist::belief_from_filter(f, hmm, occ, 0.0, 0.0, o), std::invalid_argument);
}

// kTracked: the evidence decides between the filter and the tracked HMM.
TEST(BeliefHandoff, EvidenceWeighsTheFilterAgainstTheTrackedHmm) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  follow::GraphParticleFilter f = follow::GraphParticleFilter::create(m, 0, sim::Rng(3));
  const search::Belief tracked = point_belief(m.node_count(), 13);
  assist::HandoffOptions o;  // ε = 0.05
  o.alternative = assist::RefindAlternative::kTracked;
  double equal = -1.0, filter_wins = -1.0, tracked_wins = -1.0;
  assist::belief_from_filter(f, hmm, tracked, -2.0, -2.0, o, &equal);
  assist::belief_from_filter(f, hmm, tracked, -1.0, -6.0, o, &filter_wins);
  const search::Belief b = assist::belief_from_filter(f, hmm, tracked, -6.0, -1.0, o, &tracked_wins);
  EXPECT_NEAR(equal, 0.05, 1e-12) << "equal evidence keeps the prior ε";
  EXPECT_LT(filter_wins, 0.01);
  EXPECT_GT(tracked_wins, 0.8);
  EXPECT_NEAR(b[13], tracked_wins, 1e-9) << "node 13 holds the tracked belief only";
  EXPECT_NEAR(b.sum(), 1.0, 1e-12);
}

// H2-legs: the particles' weight per fine state, each on its own leg, plus ε μ.
TEST(BeliefHandoff, LegsBeliefPutsEachParticleOnItsLeg) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const search::FineChain& chain = hmm.fine_chain();
  follow::ParticleFilterOptions o;
  const follow::GraphParticleFilter f = walking_and_waiting_filter(m, o);
  assist::HandoffOptions ho;
  ho.prior_mix = 0.1;
  const search::FineBelief b = assist::fine_belief_from_filter(f, hmm, ho);
  ASSERT_EQ(static_cast<std::size_t>(b.size()), chain.state_count());
  EXPECT_NEAR(b.sum(), 1.0, 1e-12);
  const int walk = chain.walking_state(0, 2);
  const int wait = chain.waiting_state(1);
  ASSERT_GE(walk, 0);
  ASSERT_GE(wait, 0);
  const search::FineBelief mu = chain.stationary();
  EXPECT_NEAR(b[walk], 0.9 * 0.75 + 0.1 * mu[walk], 1e-12);
  EXPECT_NEAR(b[wait], 0.9 * 0.25 + 0.1 * mu[wait], 1e-12);
  // Every other state holds only its share of the prior: the other legs
  // through the same node are not given the particles' weight.
  for (std::size_t s = 0; s < chain.state_count(); ++s) {
    if (static_cast<int>(s) == walk || static_cast<int>(s) == wait) continue;
    EXPECT_NEAR(b[static_cast<Eigen::Index>(s)], 0.1 * mu[static_cast<Eigen::Index>(s)], 1e-12) << "state " << s;
  }
  ho.prior_mix = 2.0;
  EXPECT_THROW(assist::fine_belief_from_filter(f, hmm, ho), std::invalid_argument);
}

// H1 from a fine belief: the leg the search tracked explains the detection,
// not every leg through the node in the model's shares.
TEST(BeliefHandoff, LegsFromAFineBeliefKeepTheTrackedLeg) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const search::FineChain& chain = hmm.fine_chain();
  const search::FineState& x = chain.states()[static_cast<std::size_t>(chain.walking_state(0, 2))];
  search::FineBelief b = search::FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
  b[chain.walking_state(0, 2)] = 1.0;
  const auto hs = assist::hypotheses_from_fine_belief(m, hmm, b, m.nodes[x.node.index()].position);
  ASSERT_EQ(hs.size(), 1u);
  EXPECT_EQ(hs[0].path, 0);
  EXPECT_EQ(hs[0].path_index, 2);
  // No mass near the detection: the model's shares.
  b.setZero();
  b[chain.waiting_state(3)] = 1.0;
  EXPECT_GT(assist::hypotheses_from_fine_belief(m, hmm, b, m.nodes[x.node.index()].position).size(), 1u);
  EXPECT_THROW(assist::hypotheses_from_fine_belief(m, hmm, search::FineBelief::Ones(2), m.nodes[0].position),
               std::invalid_argument);
}

// The fine forward filter: hypotheses become a fine belief; a detection
// keeps the states near it, in the belief's proportions; a detection no
// state explains falls back to the model's states near it.
TEST(BeliefHandoff, FineFilterTakesHypothesesAndDetections) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const search::FineChain& chain = hmm.fine_chain();
  const search::FineBelief b = assist::fine_belief_from_hypotheses(hmm, walking_and_waiting());
  EXPECT_NEAR(b[chain.walking_state(0, 2)], 0.75, 1e-12);
  EXPECT_NEAR(b[chain.waiting_state(1)], 0.25, 1e-12);
  EXPECT_TRUE((assist::fine_belief_from_hypotheses(hmm, {}) - chain.stationary()).cwiseAbs().maxCoeff() < 1e-15);
  // Seen at the walking state's node: it keeps (almost) all the mass.
  const NodeId walk_node = chain.states()[static_cast<std::size_t>(chain.walking_state(0, 2))].node;
  const search::FineBelief seen = assist::detection_update(m, hmm, b, m.nodes[walk_node.index()].position);
  EXPECT_NEAR(seen.sum(), 1.0, 1e-12);
  EXPECT_GT(seen[chain.walking_state(0, 2)], 0.99);
  // A belief with all its mass at states far from the detection still
  // carries it (the likelihood is relative to the nearest state), and one
  // with no mass anywhere falls back to the model.
  const search::FineBelief none = search::FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
  const search::FineBelief fallback = assist::detection_update(m, hmm, none, m.nodes[3].position);
  EXPECT_NEAR(fallback.sum(), 1.0, 1e-12);
  for (std::size_t s = 0; s < chain.state_count(); ++s) {
    if (fallback[static_cast<Eigen::Index>(s)] > 0.0) {
      EXPECT_LE(distance_m(m.nodes[chain.states()[s].node.index()].position, m.nodes[3].position),
                assist::HandoffOptions{}.radius_m + 1e-9);
    }
  }
  EXPECT_THROW(assist::detection_update(m, hmm, search::FineBelief::Ones(2), m.nodes[3].position),
               std::invalid_argument);
}

// τ of the hand-over comes from the fine filter, 1 - τ from the particles.
TEST(BeliefHandoff, FineFilterShareMixesTheFilterIn) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person);
  const search::FineChain& chain = hmm.fine_chain();
  follow::ParticleFilterOptions o;
  const follow::GraphParticleFilter f = walking_and_waiting_filter(m, o);
  search::FineBelief tracked = search::FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
  const int elsewhere = chain.waiting_state(3);
  tracked[elsewhere] = 2.0;  // normalised inside
  assist::HandoffOptions ho;
  ho.prior_mix = 0.0;
  ho.fine_filter_share = 0.25;
  const search::FineBelief b = assist::fine_belief_from_filter(f, hmm, ho, &tracked);
  EXPECT_NEAR(b[elsewhere], 0.25, 1e-12);
  EXPECT_NEAR(b[chain.walking_state(0, 2)], 0.75 * 0.75, 1e-12);
  ho.fine_filter_share = 1.5;
  EXPECT_THROW(assist::fine_belief_from_filter(f, hmm, ho, &tracked), std::invalid_argument);
}

// With speed classes, a particle's or a hypothesis's weight is split evenly
// over the classes of its leg (neither knows the speed).
TEST(BeliefHandoff, SpeedClassesShareTheWeightOfALeg) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person, 3);
  const search::FineChain& chain = hmm.fine_chain();
  const search::FineBelief b = assist::fine_belief_from_hypotheses(hmm, walking_and_waiting());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[chain.walking_state(0, 2, c)], 0.25, 1e-12) << "class " << c;
  EXPECT_NEAR(b[chain.waiting_state(1)], 0.25, 1e-12);
  follow::ParticleFilterOptions o;
  const follow::GraphParticleFilter f = walking_and_waiting_filter(m, o);
  assist::HandoffOptions ho;
  ho.prior_mix = 0.0;
  ho.speed_classes = 3;
  const search::FineBelief p = assist::fine_belief_from_filter(f, hmm, ho);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[chain.walking_state(0, 2, c)], 0.25, 1e-12) << "class " << c;
}

}  // namespace
}  // namespace foresight
