#include "foresight/runtime/sim/person_walker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "runtime/sim/sim_test_map.hpp"

namespace foresight::sim {
namespace {

using test::corridor_map;
using test::corridor_model;
using test::straight_path;

constexpr double kLength = 16.5;
constexpr double kDt = 1.5;

PersonStartOptions at_a(InitialWait wait = InitialWait::kNone) {
  PersonStartOptions s;
  s.destination = 0;
  s.initial_wait = wait;
  return s;
}

TEST(SimPersonWalker, ReachesTheDestinationAfterPathLengthOverSpeed) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    PersonWalker w(map, model, at_a(), Rng(seed));
    ASSERT_TRUE(w.waiting());
    EXPECT_EQ(w.position().x_m, 1.5);
    int steps = 0;
    double last_x = w.position().x_m;
    do {
      w.step();
      ++steps;
      ASSERT_LE(steps, 100);
      if (!w.waiting()) {
        // Advances speed * dt per step along the polyline.
        EXPECT_NEAR(w.position().x_m - last_x, w.speed_mps() * kDt, 1e-9);
        EXPECT_EQ(w.position().y_m, 1.5);
      }
      last_x = w.position().x_m;
    } while (!w.waiting());
    const double v = w.speed_mps();
    EXPECT_GE(v, 0.5);
    EXPECT_LE(v, 1.2);
    const double t = steps * kDt;
    EXPECT_GE(t, kLength / v - 1e-9) << "seed " << seed;
    EXPECT_LT(t, kLength / v + kDt) << "seed " << seed;
    EXPECT_EQ(w.position().x_m, 18.0);
    EXPECT_EQ(w.target_destination(), 1);
    EXPECT_EQ(w.visits_completed(), 1);
    EXPECT_EQ(w.node(), NodeId(11));
  }
}

TEST(SimPersonWalker, WaitsBetweenWaitMinAndWaitMaxAtEachDestination) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  double shortest_s = 1e9, longest_s = 0.0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    PersonWalker w(map, model, at_a(), Rng(seed));
    while (!w.waiting() || w.visits_completed() == 0) w.step();
    // Arrived at b: count the steps standing there.
    const Point2 at = w.position();
    int waited = 0;
    for (;;) {
      w.step();
      if (w.position().x_m != at.x_m) break;
      ++waited;
      ASSERT_TRUE(w.waiting());
      ASSERT_LT(waited, 1000);
    }
    const double wait_s = waited * kDt;
    EXPECT_GE(wait_s, model.human.wait_min_s - 1e-9) << "seed " << seed;
    EXPECT_LT(wait_s, model.human.wait_max_s + kDt) << "seed " << seed;
    shortest_s = std::min(shortest_s, wait_s);
    longest_s = std::max(longest_s, wait_s);
  }
  EXPECT_GT(longest_s - shortest_s, 20.0);  // the wait is drawn, not fixed
}

TEST(SimPersonWalker, StopsAfterVisitsLegs) {
  const CompiledMap map = corridor_map();
  PersonModel model = corridor_model();
  for (int visits : {1, 4}) {
    model.human.visits = visits;
    PersonWalker w(map, model, at_a(), Rng(5));
    EXPECT_EQ(w.visits_planned(), visits);
    int arrivals = 0;
    bool was_waiting = w.waiting();
    std::vector<std::int32_t> reached;
    for (int i = 0; i < 2000; ++i) {
      w.step();
      if (w.waiting() && !was_waiting) {
        ++arrivals;
        reached.push_back(w.target_destination());
      }
      was_waiting = w.waiting();
    }
    EXPECT_EQ(arrivals, visits);
    EXPECT_TRUE(w.finished());
    EXPECT_EQ(w.visits_completed(), visits);
    for (std::size_t i = 0; i < reached.size(); ++i) EXPECT_EQ(reached[i], i % 2 == 0 ? 1 : 0);
    const Point2 final_position = w.position();
    for (int i = 0; i < 50; ++i) w.step();
    EXPECT_EQ(w.position().x_m, final_position.x_m);
    EXPECT_EQ(w.position().x_m, visits % 2 == 0 ? 1.5 : 18.0);
  }
}

TEST(SimPersonWalker, PicksTypicalPathsByWeightAndWalksTheDetour) {
  const CompiledMap map = corridor_map();
  PersonModel model = corridor_model();
  TypicalPath detour = straight_path(0, 1);
  detour.points = {{1.5, 1.5}, {9.75, 2.5}, {18.0, 1.5}};
  detour.weight = 3.0;
  model.paths.push_back(detour);  // index 2, three times as likely as path 0
  int took_detour = 0;
  const int n = 2000;
  for (int seed = 0; seed < n; ++seed) {
    PersonWalker w(map, model, at_a(), Rng(static_cast<std::uint64_t>(seed)));
    w.step();
    ASSERT_TRUE(w.path() == 0 || w.path() == 2);
    if (w.path() == 2) {
      ++took_detour;
      EXPECT_GT(w.position().y_m, 1.5);  // off the straight line
    }
  }
  EXPECT_NEAR(took_detour / static_cast<double>(n), 0.75, 0.04);
}

TEST(SimPersonWalker, StartDrawnOnAPathNodeStartsMidPath) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  PersonStartOptions start;
  start.node_likelihood.assign(map.node_count(), 0.0);
  start.node_likelihood[5] = 1.0;  // x = 9.0
  std::set<std::int32_t> targets;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    PersonWalker w(map, model, start, Rng(seed));
    EXPECT_FALSE(w.waiting());
    EXPECT_NEAR(w.position().x_m, 9.0, 1e-12);
    EXPECT_EQ(w.position().y_m, 1.5);
    EXPECT_EQ(w.node(), NodeId(5));
    EXPECT_EQ(w.target_destination(), w.path() == 0 ? 1 : 0);
    EXPECT_NEAR(w.along_m(), w.path() == 0 ? 7.5 : 9.0, 1e-12);
    targets.insert(w.target_destination());
    // The partial leg is the first of the `visits` legs.
    int arrivals = 0;
    bool was_waiting = false;
    for (int i = 0; i < 2000; ++i) {
      w.step();
      if (w.waiting() && !was_waiting) ++arrivals;
      was_waiting = w.waiting();
    }
    EXPECT_EQ(arrivals, model.human.visits);
  }
  EXPECT_EQ(targets.size(), 2u);  // both directions pass node 5
}

TEST(SimPersonWalker, StartOnADestinationNodeWaitsOffPathNodeGoesToNearestDestination) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  Rng rng(1);
  const PersonPlacement at_b = placement_at_node(map, model, NodeId(11), rng);
  EXPECT_EQ(at_b.destination, 1);
  EXPECT_LT(at_b.path, 0);
  const PersonPlacement off_path = placement_at_node(map, model, NodeId(12), rng);
  EXPECT_EQ(off_path.destination, 0);  // a at 3.2 m, b at 13.5 m
  EXPECT_LT(off_path.path, 0);
  const PersonPlacement on_path = placement_at_node(map, model, NodeId(3), rng);
  EXPECT_GE(on_path.path, 0);
  const Point2 p = placement_position(map, model, on_path);
  EXPECT_NEAR(p.x_m, 6.0, 1e-12);

  PersonStartOptions start;
  start.node_likelihood.assign(map.node_count(), 0.0);
  start.node_likelihood[11] = 1.0;
  PersonWalker w(map, model, start, Rng(2));
  EXPECT_TRUE(w.waiting());
  EXPECT_EQ(w.target_destination(), 1);
  EXPECT_EQ(w.position().x_m, 18.0);
}

TEST(SimPersonWalker, StartConstraintRedrawsDeterministically) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  PersonStartOptions start;
  start.node_likelihood.assign(map.node_count(), 1.0);
  start.node_likelihood[12] = 0.0;
  start.accept = [](Point2 p) { return p.x_m >= 10.0; };
  int unconstrained_left = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    PersonWalker w(map, model, start, Rng(seed));
    EXPECT_TRUE(w.start_accepted());
    EXPECT_GE(w.position().x_m, 10.0) << "seed " << seed;
    PersonWalker again(map, model, start, Rng(seed));
    EXPECT_EQ(again.position().x_m, w.position().x_m);
    PersonStartOptions free_start = start;
    free_start.accept = nullptr;
    if (PersonWalker(map, model, free_start, Rng(seed)).position().x_m < 10.0) ++unconstrained_left;
  }
  EXPECT_GT(unconstrained_left, 20);  // the constraint did change starts

  // Only x = 18 (destination b) is acceptable: found by the sweep if not drawn.
  start.accept = [](Point2 p) { return p.x_m > 17.9; };
  start.max_attempts = 1;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    PersonWalker w(map, model, start, Rng(seed));
    EXPECT_TRUE(w.start_accepted());
    EXPECT_EQ(w.position().x_m, 18.0);
  }

  start.accept = [](Point2) { return false; };
  PersonWalker a(map, model, start, Rng(9)), b(map, model, start, Rng(9));
  EXPECT_FALSE(a.start_accepted());
  EXPECT_EQ(a.position().x_m, b.position().x_m);
}

TEST(SimPersonWalker, InitialWaitPolicies) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    PersonWalker none(map, model, at_a(InitialWait::kNone), Rng(seed));
    EXPECT_EQ(none.wait_remaining_steps(), 0);
    none.step();
    EXPECT_GT(none.position().x_m, 1.5);
    PersonWalker full(map, model, at_a(InitialWait::kFull), Rng(seed));
    EXPECT_GE(full.wait_remaining_steps() * kDt, model.human.wait_min_s - 1e-9);
    EXPECT_LT(full.wait_remaining_steps() * kDt, model.human.wait_max_s + kDt);
    PersonWalker residual(map, model, at_a(InitialWait::kResidual), Rng(seed));
    EXPECT_LT(residual.wait_remaining_steps() * kDt, model.human.wait_max_s + kDt);
  }
}

TEST(SimPersonWalker, ScriptedRouteWalksItsLegsInOrder) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  PersonStartOptions start;
  start.route = {0, 1, 0};
  start.initial_wait = InitialWait::kNone;
  PersonWalker w(map, model, start, Rng(4));
  EXPECT_EQ(w.visits_planned(), 3);
  EXPECT_EQ(w.position().x_m, 1.5);
  std::vector<std::int32_t> paths;
  for (int i = 0; i < 2000; ++i) {
    w.step();
    if (w.path() >= 0 && (paths.empty() || paths.back() != w.path())) paths.push_back(w.path());
  }
  EXPECT_EQ(paths, (std::vector<std::int32_t>{0, 1, 0}));
  EXPECT_TRUE(w.finished());
  EXPECT_EQ(w.position().x_m, 18.0);
}

}  // namespace
}  // namespace foresight::sim

namespace foresight::sim {
namespace {

// Two recorded walks along the corridor, a -> b in 11 s and b -> a in 16.5 s.
std::shared_ptr<const RecordedWalks> corridor_replay() {
  auto walks = std::make_shared<RecordedWalks>();
  walks->walks.push_back(RecordedWalk{{0.0, 11.0}, {{1.5, 1.5}, {18.0, 1.5}}});
  walks->walks.push_back(RecordedWalk{{0.0, 8.0, 16.5}, {{18.0, 1.5}, {10.0, 1.4}, {1.5, 1.5}}});
  walks->wait_min_s = 3.0;
  walks->wait_max_s = 3.0;
  walks->visits = 3;
  return walks;
}

TEST(SimRecordedWalk, InterpolatesInTimeAndHoldsTheEnds) {
  const RecordedWalk w{{5.0, 7.0, 9.0}, {{0.0, 0.0}, {2.0, 0.0}, {2.0, 4.0}}};
  EXPECT_DOUBLE_EQ(w.duration_s(), 4.0);
  EXPECT_DOUBLE_EQ(w.at(1.0).x_m, 1.0);
  EXPECT_DOUBLE_EQ(w.at(3.0).y_m, 2.0);
  EXPECT_DOUBLE_EQ(w.at(-1.0).x_m, 0.0);
  EXPECT_DOUBLE_EQ(w.at(10.0).y_m, 4.0);
}

TEST(SimPersonWalker, ReplayFollowsTheRecordingThenChainsWalksThatStartWhereItStands) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  PersonStartOptions start;
  start.replay = corridor_replay();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    PersonWalker w(map, model, start, Rng(seed));
    EXPECT_EQ(w.path(), -1);
    EXPECT_EQ(w.target_destination(), -1);
    std::set<int> ends_visited;
    int legs_seen = 0;
    bool was_waiting = w.waiting();
    for (int step = 0; step < 200 && !w.finished(); ++step) {
      w.step();
      EXPECT_TRUE(w.node().valid());
      // The corridor's two walks only ever put the person on y in [1.4, 1.5].
      EXPECT_GE(w.position().y_m, 1.4 - 1e-9);
      EXPECT_LE(w.position().y_m, 1.5 + 1e-9);
      if (w.waiting() && !was_waiting) {
        ++legs_seen;
        ends_visited.insert(w.position().x_m > 10.0 ? 1 : 0);
        // Arrived at a walk's end: one of the corridor's two ends.
        EXPECT_TRUE(std::abs(w.position().x_m - 18.0) < 1e-9 || std::abs(w.position().x_m - 1.5) < 1e-9);
      }
      was_waiting = w.waiting();
    }
    EXPECT_TRUE(w.finished()) << "seed " << seed;
    EXPECT_EQ(w.visits_completed(), 3);
    EXPECT_LE(legs_seen, 3);
  }
}

TEST(SimPersonWalker, ReplayIsDeterministicAndRedrawsRefusedStarts) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  PersonStartOptions start;
  start.replay = corridor_replay();
  start.accept = [](Point2 p) { return p.x_m > 12.0; };
  PersonWalker a(map, model, start, Rng(9)), b(map, model, start, Rng(9));
  EXPECT_TRUE(a.start_accepted());
  EXPECT_GT(a.position().x_m, 12.0);
  for (int step = 0; step < 60; ++step) {
    a.step();
    b.step();
    EXPECT_EQ(a.position().x_m, b.position().x_m);
    EXPECT_EQ(a.waiting(), b.waiting());
  }
}

}  // namespace
}  // namespace foresight::sim
