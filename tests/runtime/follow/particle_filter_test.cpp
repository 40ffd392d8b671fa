#include "foresight/runtime/follow/particle_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "foresight/runtime/sim/person_walker.hpp"
#include "runtime/search/search_test_map.hpp"
#include "runtime/sim/sim_test_map.hpp"

namespace foresight {
namespace {

// Loop map (search_test_map.hpp): destinations a = node 0, b = 6, c = 10,
// d = 16; from a the counter-clockwise branch runs 1, 2, 3, ... (toward b),
// the clockwise branch 19, 18, 17 (toward d), the cross corridor 3, 20, 21,
// 22, 13 only on a -> c; the slit node 23 is on no path from a.
constexpr std::int32_t kA = 0, kC = 2, kD = 3;

sim::Rng rng(std::uint64_t seed = 7) { return sim::Rng(seed); }

double total(const std::vector<double>& w) { return std::accumulate(w.begin(), w.end(), 0.0); }

double mass(const std::vector<double>& histogram, const std::vector<int>& nodes) {
  double m = 0.0;
  for (int k : nodes) m += histogram[static_cast<std::size_t>(k)];
  return m;
}

void expect_normalised(const follow::GraphParticleFilter& f) {
  EXPECT_NEAR(total(f.weights()), 1.0, 1e-9);
  for (double w : f.weights()) ASSERT_GE(w, 0.0);
}

std::set<int> nodes_on_paths_from(const CompiledMap& m, std::int32_t from) {
  std::set<int> out;
  for (const TypicalPath& p : m.person.paths) {
    if (p.from != from) continue;
    for (NodeId k : p.nodes) out.insert(k.value);
  }
  return out;
}

CompiledMap corridor() {
  CompiledMap m = test::corridor_map();
  m.person = test::corridor_model();
  return m;
}

TEST(ParticleFilter, StartsAtTheStartDestinationWithSampledLegs) {
  const CompiledMap m = test::loop_map();
  const auto f = follow::GraphParticleFilter::create(m, kA, rng());
  ASSERT_EQ(f.size(), 1000u);
  std::set<std::int32_t> destinations;
  for (const follow::Particle& p : f.particles()) {
    EXPECT_EQ(p.node, NodeId(0));
    EXPECT_EQ(m.person.paths[static_cast<std::size_t>(p.path)].from, kA);
    destinations.insert(p.destination);
  }
  EXPECT_EQ(destinations, (std::set<std::int32_t>{1, 2, 3}));  // b, c, d all drawn
  EXPECT_NEAR(f.effective_sample_size(), 1000.0, 1e-6);
  expect_normalised(f);
}

TEST(ParticleFilter, WithoutObservationsMassSpreadsAlongTheTypicalPaths) {
  const CompiledMap m = test::loop_map();
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  const std::set<int> on_paths = nodes_on_paths_from(m, kA);
  ASSERT_EQ(on_paths.count(test::kSlitNode), 0u);
  for (int step = 0; step < 6; ++step) {
    f.predict();
    expect_normalised(f);
  }
  const std::vector<double> h = f.node_histogram();
  ASSERT_EQ(h.size(), m.node_count());
  double on = 0.0;
  int occupied = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (on_paths.count(static_cast<int>(k))) on += h[k];
    if (h[k] > 0.01) ++occupied;
  }
  EXPECT_GT(on, 0.97);  // detours carry little
  EXPECT_LT(h[test::kSlitNode], 0.03);
  EXPECT_LT(h[0], 0.1);                    // the mass has left the start
  EXPECT_GE(occupied, 9);                  // spread over several nodes of several branches
  EXPECT_GT(mass(h, {4, 5, 6}), 0.1);      // counter-clockwise, ~6 m out
  EXPECT_GT(mass(h, {17, 16, 15}), 0.1);   // clockwise
  EXPECT_GT(mass(h, {20, 21, 22}), 0.03);  // cross corridor
  EXPECT_EQ(f.resample_count(), 0u);

  // Corridor: node 12 hangs off by a human-impassable edge: never reached.
  const CompiledMap c = corridor();
  auto g = follow::GraphParticleFilter::create(c, 0, rng());
  for (int step = 0; step < 5; ++step) g.predict();
  const std::vector<double> hc = g.node_histogram();
  EXPECT_EQ(hc[12], 0.0);
  // ~5 * 1.275 m = 6.4 m = node 4.25 along the corridor.
  EXPECT_GT(mass(hc, {3, 4, 5}), 0.6);
}

TEST(ParticleFilter, NegativeObservationMovesMassOutOfTheView) {
  const CompiledMap m = test::loop_map();
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  for (int step = 0; step < 3; ++step) f.predict();
  const std::vector<int> view_ids{1, 2, 3, 4, 5};
  std::vector<NodeId> view;
  for (int k : view_ids) view.emplace_back(k);
  const std::vector<double> before = f.node_histogram();
  const double in_before = mass(before, view_ids);
  ASSERT_GT(in_before, 0.3);
  f.update_no_detection(view, m.nodes[0].position);
  expect_normalised(f);
  const std::vector<double> after = f.node_histogram();
  const double in_after = mass(after, view_ids);
  EXPECT_LT(in_after, 0.25 * in_before);
  // Outside the view every node gains (the same factor for all).
  EXPECT_GT(mass(after, {19, 18, 17}), mass(before, {19, 18, 17}) * 1.3);
}

TEST(ParticleFilter, PositiveObservationConcentratesMassOnTheObservedBranch) {
  const CompiledMap m = test::loop_map();
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  for (int step = 0; step < 4; ++step) f.predict();
  const std::vector<int> ccw{1, 2, 3, 4, 5, 6, 20, 21};
  const std::vector<int> cw{19, 18, 17, 16, 15};
  ASSERT_LT(mass(f.node_histogram(), ccw), 0.8);
  f.update_detection(m.nodes[3].position);  // (6, 1.5), counter-clockwise branch
  expect_normalised(f);
  const std::vector<double> h = f.node_histogram();
  EXPECT_GT(mass(h, ccw), 0.95);
  EXPECT_LT(mass(h, cw), 0.01);
  EXPECT_GT(mass(h, {2, 3, 4}), 0.7);
}

TEST(ParticleFilter, ResamplesOnlyWhenTheEffectiveSampleSizeFallsBelowHalf) {
  const CompiledMap m = test::loop_map();
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  for (int step = 0; step < 4; ++step) f.predict();
  const double n = static_cast<double>(f.size());

  // A view over a node nobody is on: weights unchanged, no resampling.
  f.update_no_detection({NodeId(10)}, m.nodes[10].position);
  EXPECT_NEAR(f.last_update_effective_sample_size(), n, 1e-6);
  EXPECT_EQ(f.resample_count(), 0u);

  // A view over one branch node with part of the mass: weights change but N_eff stays above N/2.
  const double w_node2 = f.node_histogram()[2];
  ASSERT_GT(w_node2, 0.02);
  ASSERT_LT(w_node2, 0.3);
  f.update_no_detection({NodeId(2)}, m.nodes[0].position);
  EXPECT_LT(f.last_update_effective_sample_size(), n);
  EXPECT_GE(f.last_update_effective_sample_size(), 0.5 * n);
  EXPECT_EQ(f.resample_count(), 0u);
  EXPECT_GT(*std::max_element(f.weights().begin(), f.weights().end()), 1.0 / n);
  expect_normalised(f);

  // A detection on one branch: N_eff collapses below N/2, one resampling to uniform weights.
  f.update_detection(m.nodes[3].position);
  EXPECT_LT(f.last_update_effective_sample_size(), 0.5 * n);
  EXPECT_EQ(f.resample_count(), 1u);
  EXPECT_NEAR(f.effective_sample_size(), n, 1e-6);
  for (double w : f.weights()) EXPECT_DOUBLE_EQ(w, 1.0 / n);
  expect_normalised(f);
}

TEST(ParticleFilter, ThreeStepPredictionLiesAheadOfAPersonWalkingThePath) {
  const CompiledMap m = corridor();
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    sim::PersonStartOptions start;
    start.destination = 0;
    start.initial_wait = sim::InitialWait::kNone;
    sim::PersonWalker person(m, m.person, start, sim::Rng(100 + seed));
    auto f = follow::GraphParticleFilter::create(m, 0, sim::Rng(seed));
    for (int step = 0; step < 4; ++step) {
      person.step();
      f.predict();
      f.update_detection(person.position());
    }
    ASSERT_FALSE(person.waiting());
    const follow::ParticlePrediction now = f.predict_ahead(0);
    const follow::ParticlePrediction ahead = f.predict_ahead();
    EXPECT_EQ(ahead.steps, 3);
    // Corridor node ids increase along a -> b.
    EXPECT_LE(std::abs(now.node.value - person.node().value), 1) << "seed " << seed;
    EXPECT_GT(ahead.node.value, person.node().value) << "seed " << seed;
    EXPECT_LE(ahead.node.value, person.node().value + 5) << "seed " << seed;
    EXPECT_GT(ahead.cluster_weight, 0.3);
    EXPECT_EQ(ahead.destination, 1);
    EXPECT_EQ(ahead.destination_node, NodeId(11));
  }
}

TEST(ParticleFilter, PredictionLeavesTheLiveFilterUntouched) {
  const CompiledMap m = test::loop_map();
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  auto g = follow::GraphParticleFilter::create(m, kA, rng());
  for (int step = 0; step < 5; ++step) {
    f.predict();
    g.predict();
    const follow::ParticlePrediction p1 = f.predict_ahead();
    const follow::ParticlePrediction p2 = f.predict_ahead();  // same state, same prediction
    EXPECT_EQ(p1.node, p2.node);
    EXPECT_EQ(p1.cluster_weight, p2.cluster_weight);
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_EQ(f.particles()[i].node, g.particles()[i].node);
    ASSERT_EQ(f.particles()[i].along_m, g.particles()[i].along_m);
  }
}

TEST(ParticleFilter, PredictedDestinationFollowsAnObservationOnOneBranch) {
  const CompiledMap m = test::loop_map();
  // Before any observation b, c and d are about equally likely.
  {
    auto f = follow::GraphParticleFilter::create(m, kA, rng());
    double w = 0.0;
    f.predicted_destination(&w);
    EXPECT_LT(w, 0.4);
  }
  // Seen in the cross corridor: only a -> c goes there.
  {
    auto f = follow::GraphParticleFilter::create(m, kA, rng());
    for (int step = 0; step < 5; ++step) f.predict();
    f.update_detection(m.nodes[20].position);
    f.predict();
    f.update_detection(m.nodes[21].position);
    const follow::ParticlePrediction p = f.predict_ahead();
    EXPECT_EQ(p.destination, kC);
    EXPECT_GT(p.destination_weight, 0.6);
    EXPECT_EQ(p.destination_node, NodeId(10));
  }
  // Seen on the clockwise branch: a -> d is the short way round there.
  {
    auto f = follow::GraphParticleFilter::create(m, kA, rng());
    for (int step = 0; step < 3; ++step) f.predict();
    f.update_detection(m.nodes[18].position);
    f.predict();
    f.update_detection(m.nodes[17].position);
    const follow::ParticlePrediction p = f.predict_ahead();
    EXPECT_EQ(p.destination, kD);
    EXPECT_GT(p.destination_weight, 0.45);
  }
}

TEST(ParticleFilter, WaitsAtTheDestinationThenStartsTheNextLeg) {
  CompiledMap m = corridor();
  m.person.human.wait_min_s = 3.0;  // 2 steps of 1.5 s
  m.person.human.wait_max_s = 3.0;
  auto f = follow::GraphParticleFilter::create(m, 0, rng());
  bool seen_waiting_at_b = false, seen_walking_back = false;
  for (int step = 0; step < 30; ++step) {
    f.predict();
    for (const follow::Particle& p : f.particles()) {
      if (p.waiting && p.destination == 1 && p.node == NodeId(11)) seen_waiting_at_b = true;
      if (!p.waiting && p.destination == 0 && p.legs == 2) seen_walking_back = true;
    }
  }
  EXPECT_TRUE(seen_waiting_at_b);
  EXPECT_TRUE(seen_walking_back);
  // After human.visits (4) legs every particle stays for good.
  for (int step = 0; step < 300; ++step) f.predict();
  for (const follow::Particle& p : f.particles()) {
    EXPECT_TRUE(p.finished);
    EXPECT_EQ(p.legs, 4);
    EXPECT_EQ(p.node, NodeId(0));  // a -> b -> a -> b -> a
  }
}

TEST(ParticleFilter, DetoursLeaveThePathAndComeBack) {
  const CompiledMap m = test::loop_map();
  follow::ParticleFilterOptions o;
  o.detour_probability = 0.3;
  auto f = follow::GraphParticleFilter::create(m, kA, rng(), o);
  bool seen_off = false;
  for (int step = 0; step < 12; ++step) {
    f.predict();
    for (const follow::Particle& p : f.particles()) seen_off = seen_off || p.off_path;
  }
  EXPECT_TRUE(seen_off);
  follow::ParticleFilterOptions none;
  none.detour_probability = 0.0;
  auto g = follow::GraphParticleFilter::create(m, kA, rng(), none);
  for (int step = 0; step < 12; ++step) {
    g.predict();
    for (const follow::Particle& p : g.particles()) ASSERT_FALSE(p.off_path);
  }
  // Without detours the slit (on no path from a) stays empty.
  EXPECT_EQ(g.node_histogram()[test::kSlitNode], 0.0);
}

bool same_particles(const follow::GraphParticleFilter& a, const follow::GraphParticleFilter& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const follow::Particle &p = a.particles()[i], &q = b.particles()[i];
    if (p.node != q.node || p.path != q.path || p.destination != q.destination || p.off_path != q.off_path ||
        p.waiting != q.waiting || !test::same_bits(p.along_m, q.along_m) ||
        !test::same_bits(a.weights()[i], b.weights()[i])) {
      return false;
    }
  }
  return true;
}

TEST(ParticleFilter, SameSeedGivesIdenticalParticles) {
  const CompiledMap m = test::loop_map();
  auto run = [&](std::uint64_t seed) {
    auto f = follow::GraphParticleFilter::create(m, kA, sim::Rng(seed));
    for (int step = 0; step < 8; ++step) {
      f.predict();
      if (step == 3) f.update_detection(m.nodes[3].position);
      if (step == 5) f.update_no_detection({NodeId(5), NodeId(6)}, m.nodes[3].position);
      expect_normalised(f);
    }
    return f;
  };
  const auto a = run(11), b = run(11), c = run(12);
  EXPECT_TRUE(same_particles(a, b));
  EXPECT_FALSE(same_particles(a, c));
  EXPECT_EQ(a.resample_count(), b.resample_count());
}

// A model built once and shared gives the filter it would have built itself.
TEST(ParticleFilter, ASharedModelGivesTheSameFilter) {
  const CompiledMap m = test::loop_map();
  const auto model = follow::ParticleFilterModel::build(m);
  auto own = follow::GraphParticleFilter::create(m, kA, sim::Rng(4));
  auto shared = follow::GraphParticleFilter::create(m, kA, sim::Rng(4), {}, model);
  for (int step = 0; step < 6; ++step) {
    own.predict();
    shared.predict();
  }
  EXPECT_TRUE(same_particles(own, shared));
  EXPECT_EQ(own.predict_ahead().node, shared.predict_ahead().node);
  const CompiledMap other = test::loop_map();
  EXPECT_THROW(follow::GraphParticleFilter::create(other, kA, sim::Rng(4), {}, model), std::invalid_argument);
}

// With a pace per particle, a detection picks the particles that walk at
// the person's pace: after a slow person has been seen for a while the
// filter's mean pace is below the range's midpoint.
TEST(ParticleFilter, EachParticleWalksAtItsOwnPace) {
  const CompiledMap m = corridor();
  const HumanParameters& human = m.person.human;
  follow::ParticleFilterOptions o;
  auto same = follow::GraphParticleFilter::create(m, 0, sim::Rng(3), o);
  for (const follow::Particle& p : same.particles()) EXPECT_EQ(p.speed_mps, same.speed_mps());
  o.speed_per_particle = true;
  auto f = follow::GraphParticleFilter::create(m, 0, sim::Rng(3), o);
  double lo = 1e9, hi = 0.0;
  for (const follow::Particle& p : f.particles()) {
    lo = std::min(lo, p.speed_mps);
    hi = std::max(hi, p.speed_mps);
  }
  EXPECT_GE(lo, human.speed_min_mps);
  EXPECT_LE(hi, human.speed_max_mps);
  EXPECT_GT(hi - lo, 0.5 * (human.speed_max_mps - human.speed_min_mps));
  // The person walks the corridor at the slowest pace, seen every step.
  const TypicalPath& path = m.person.paths.front();
  const double dt = f.dt_s();
  double walked = 0.0;
  std::size_t k = 0;
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < path.nodes.size(); ++i)
    cumulative.push_back(cumulative.back() + distance_m(m.nodes[path.nodes[i - 1].index()].position,
                                                        m.nodes[path.nodes[i].index()].position));
  for (int step = 0; step < 6; ++step) {
    walked += human.speed_min_mps * dt;
    while (k + 1 < cumulative.size() && cumulative[k + 1] <= walked) ++k;
    f.predict();
    f.update_detection(m.nodes[path.nodes[k].index()].position);
  }
  double pace = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) pace += f.weights()[i] * f.particles()[i].speed_mps;
  EXPECT_LT(pace, 0.5 * (human.speed_min_mps + human.speed_max_mps));
}

// The prediction from a quarter of the particles (drawn by weight) agrees
// with the one from all of them on a corridor, and repeats for one state.
TEST(ParticleFilter, APredictionFromASampleAgreesWithOneFromAll) {
  const CompiledMap m = corridor();
  follow::ParticleFilterOptions all, quarter;
  quarter.prediction_sample = 0.25;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    auto a = follow::GraphParticleFilter::create(m, 0, sim::Rng(seed), all);
    auto q = follow::GraphParticleFilter::create(m, 0, sim::Rng(seed), quarter);
    for (int step = 0; step < 4; ++step) {
      a.predict();
      q.predict();
    }
    const follow::ParticlePrediction pa = a.predict_ahead(), pq = q.predict_ahead();
    EXPECT_LE(std::abs(pa.node.value - pq.node.value), 1) << "seed " << seed;
    EXPECT_EQ(pa.destination, pq.destination);
    EXPECT_EQ(q.predict_ahead().node, pq.node);
  }
  quarter.prediction_sample = 0.0;
  EXPECT_THROW(follow::GraphParticleFilter::create(m, 0, sim::Rng(1), quarter), std::invalid_argument);
}

TEST(ParticleFilter, WeightsStayNormalisedWhenEveryParticleIsRuledOut) {
  const CompiledMap m = test::loop_map(10.0, 0.0, 0.0);  // a perfect detector
  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  std::vector<NodeId> all;
  for (std::size_t k = 0; k < m.node_count(); ++k) all.emplace_back(static_cast<std::int32_t>(k));
  f.update_no_detection(all, m.nodes[0].position);  // every weight is 0: reset to uniform
  expect_normalised(f);
  f.update_detection({100.0, 100.0});  // far from every particle: no underflow to 0
  expect_normalised(f);
}

// The person is seen in the cross corridor (only a -> c goes there), then on
// the clockwise branch toward d, where after resampling no particle on the
// way to d is left. Returns the weight of the particles heading to d.
double seen_going_elsewhere(const CompiledMap& m, const follow::ParticleFilterOptions& options, std::size_t* injected) {
  auto f = follow::GraphParticleFilter::create(m, kA, rng(), options);
  for (int step = 0; step < 5; ++step) f.predict();
  f.update_detection(m.nodes[20].position);
  f.predict();
  f.update_detection(m.nodes[21].position);
  EXPECT_EQ(f.predict_ahead().destination, kC);
  for (int node : {17, 17, 16, 16}) {
    f.predict();
    f.update_detection(m.nodes[static_cast<std::size_t>(node)].position);
    expect_normalised(f);
  }
  *injected = f.injected_count();
  double to_d = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.particles()[i].destination == kD) to_d += f.weights()[i];
  return to_d;
}

TEST(ParticleFilter, RecoveryFindsAPersonWhoWentWhereNoParticleWent) {
  const CompiledMap m = test::loop_map();
  std::size_t injected = 0;
  // Without recovery every particle keeps its leg to c: the detections are
  // explained by particles on detours, still heading to c.
  EXPECT_LT(seen_going_elsewhere(m, {}, &injected), 0.02);
  EXPECT_EQ(injected, 0u);
  // With it, particles redrawn on the other legs from a, where they stand,
  // give d a share again.
  follow::ParticleFilterOptions recover;
  recover.recovery_alpha_slow = 0.001;
  recover.recovery_alpha_fast = 0.1;
  EXPECT_GT(seen_going_elsewhere(m, recover, &injected), 0.15);
  EXPECT_GT(injected, 0u);
}

TEST(ParticleFilter, RecoveryDoesNotFireWhileTheObservationsAreExplained) {
  const CompiledMap m = test::loop_map();
  follow::ParticleFilterOptions recover;
  recover.recovery_alpha_slow = 0.001;
  recover.recovery_alpha_fast = 0.1;
  auto f = follow::GraphParticleFilter::create(m, kA, rng(), recover);
  // Nothing in view: every update explains the observation perfectly.
  for (int step = 0; step < 20; ++step) {
    f.predict();
    f.update_no_detection({}, m.nodes[0].position);
  }
  EXPECT_EQ(f.injected_count(), 0u);
}

TEST(ParticleFilter, RejectsBadInput) {
  const CompiledMap m = test::loop_map();
  EXPECT_THROW(follow::GraphParticleFilter::create(m, -1, rng()), std::invalid_argument);
  EXPECT_THROW(follow::GraphParticleFilter::create(m, 4, rng()), std::invalid_argument);
  follow::ParticleFilterOptions o;
  o.particle_count = 0;
  EXPECT_THROW(follow::GraphParticleFilter::create(m, kA, rng(), o), std::invalid_argument);
  for (const auto& [slow, fast] :
       std::vector<std::pair<double, double>>{{0.1, 0.1}, {0.0, 0.1}, {0.2, 0.1}, {0.1, 1.5}}) {
    follow::ParticleFilterOptions r;
    r.recovery_alpha_slow = slow;
    r.recovery_alpha_fast = fast;
    EXPECT_THROW(follow::GraphParticleFilter::create(m, kA, rng(), r), std::invalid_argument) << slow << " " << fast;
  }
  o = {};
  o.observation_sigma_m = 0.0;
  EXPECT_THROW(follow::GraphParticleFilter::create(m, kA, rng(), o), std::invalid_argument);
  o = {};
  o.detour_probability = 1.5;
  EXPECT_THROW(follow::GraphParticleFilter::create(m, kA, rng(), o), std::invalid_argument);

  CompiledMap broken = m;
  broken.person.paths[0].nodes.erase(broken.person.paths[0].nodes.begin() + 2);  // a gap in the path
  EXPECT_THROW(follow::GraphParticleFilter::create(broken, kA, rng()), std::invalid_argument);
  broken = m;
  broken.person.transition.pop_back();
  EXPECT_THROW(follow::GraphParticleFilter::create(broken, kA, rng()), std::invalid_argument);
  broken = m;
  for (double& t : broken.person.transition[0]) t = 0.0;  // nobody leaves a
  EXPECT_THROW(follow::GraphParticleFilter::create(broken, kA, rng()), std::invalid_argument);

  auto f = follow::GraphParticleFilter::create(m, kA, rng());
  EXPECT_THROW(f.predict_ahead(-1), std::invalid_argument);
  EXPECT_THROW(f.set_speed_mps(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
