#include "foresight/runtime/sim/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

#include "runtime/sim/sim_test_map.hpp"

namespace foresight::sim {
namespace {

using test::corridor_map;
using test::corridor_model;

// Every position and draw of an episode, in order, as raw doubles.
std::vector<double> trajectory(World world, int steps) {
  std::vector<double> out;
  for (int s = 0; s <= steps; ++s) {
    out.push_back(world.person().position().x_m);
    out.push_back(world.person().position().y_m);
    out.push_back(static_cast<double>(world.person().node().value));
    out.push_back(world.person().waiting() ? 1.0 : 0.0);
    for (const Disc& d : world.obstacles().discs()) {
      out.push_back(d.center.x_m);
      out.push_back(d.center.y_m);
    }
    out.push_back(world.sensor_noise());
    if (s < steps) world.step();
  }
  return out;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

WorldOptions likelihood_start(const CompiledMap& map) {
  WorldOptions o;
  o.person.node_likelihood.assign(map.node_count(), 1.0);
  o.person.node_likelihood[12] = 0.0;
  return o;
}

TEST(SimWorld, SameSeedGivesBitIdenticalTrajectories) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  const WorldOptions options = likelihood_start(map);
  for (std::uint64_t seed : {0ull, 1ull, 123456789ull}) {
    const auto a = trajectory(World(map, model, seed, options), 400);
    const auto b = trajectory(World(map, model, seed, options), 400);
    EXPECT_TRUE(bitwise_equal(a, b)) << "seed " << seed;
  }
  // A copy taken mid-episode continues exactly like the original.
  World w(map, model, 5, options);
  for (int i = 0; i < 37; ++i) w.step();
  const World copy = w;
  EXPECT_TRUE(bitwise_equal(trajectory(w, 200), trajectory(copy, 200)));
}

TEST(SimWorld, DifferentSeedsGiveDifferentEpisodes) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  const WorldOptions options = likelihood_start(map);
  const auto a = trajectory(World(map, model, episode_seed(9, 0), options), 200);
  const auto b = trajectory(World(map, model, episode_seed(9, 1), options), 200);
  const auto c = trajectory(World(map, model, episode_seed(10, 0), options), 200);
  EXPECT_FALSE(bitwise_equal(a, b));
  EXPECT_FALSE(bitwise_equal(a, c));
}

TEST(SimWorld, AnEpisodeDoesNotDependOnOtherEpisodesOrThreads) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  const WorldOptions options = likelihood_start(map);
  const int episodes = 8;
  std::vector<std::vector<double>> sequential(episodes), threaded(episodes);
  for (int k = 0; k < episodes; ++k) {
    sequential[k] = trajectory(World(map, model, episode_seed(2024, k), options), 150);
  }
  // Two threads, episodes interleaved and in reverse order.
  auto run = [&](int parity) {
    for (int k = episodes - 1; k >= 0; --k) {
      if (k % 2 == parity) threaded[k] = trajectory(World(map, model, episode_seed(2024, k), options), 150);
    }
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  for (int k = 0; k < episodes; ++k) EXPECT_TRUE(bitwise_equal(sequential[k], threaded[k])) << "episode " << k;
}

TEST(SimWorld, ClockFollowsTheScenario) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  World w(map, model, 3);
  EXPECT_EQ(w.dt_s(), 1.5);
  EXPECT_EQ(w.step_count(), 0);
  for (int i = 0; i < 10; ++i) w.step();
  EXPECT_EQ(w.step_count(), 10);
  EXPECT_DOUBLE_EQ(w.time_s(), 15.0);
  EXPECT_EQ(w.person().step_count(), 10);
  CompiledMap slow = map;
  slow.parameters.robot.speed_mps = 0.5;
  EXPECT_EQ(World(slow, model, 3).dt_s(), 3.0);
}

TEST(SimWorld, PersonStartsOutsideTheRobotsInitialView) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  WorldOptions options = likelihood_start(map);
  const RobotPose robot{1.5, 1.5, 0.0};  // at a, looking down the corridor: sees x <= 11.5
  options.robot_start = robot;
  int started_far = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const World w(map, model, seed, options);
    EXPECT_TRUE(w.person().start_accepted());
    EXPECT_NE(visibility_of(robot, w.person().position(), {}, map, ViewMode::kCone), Detection::kSeen);
    EXPECT_GT(w.person().position().x_m, 11.5);
    if (w.person().position().x_m > 11.5) ++started_far;
  }
  EXPECT_EQ(started_far, 60);
  // Looking the other way, the person may start anywhere but at a.
  options.robot_start = RobotPose{1.5, 1.5, 3.14159265358979};
  bool near_start = false;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    if (World(map, model, seed, options).person().position().x_m < 11.5) near_start = true;
  }
  EXPECT_TRUE(near_start);
}

TEST(SimWorld, SensorQueriesUseTheStepsNoiseAndTheObstacles) {
  const CompiledMap map = corridor_map();
  const PersonModel model = corridor_model();
  WorldOptions options;
  options.person.destination = 1;  // waiting at b, x = 18
  options.person.initial_wait = InitialWait::kFull;
  options.dynamic_obstacles = false;
  World w(map, model, 8, options);
  const RobotPose robot{9.0, 1.5, 0.0};  // 9 m away, looking at b
  std::vector<double> noises;
  int seen = 0;
  for (int i = 0; i < 5; ++i) {
    const double p_miss = false_negative_probability(map.parameters, 9.0);
    EXPECT_EQ(w.sees_person(robot, ViewMode::kCone), w.sensor_noise() >= p_miss);
    EXPECT_EQ(w.detect_person(robot, ViewMode::kCone),
              detect_person(robot, w.person().position(), {}, map, ViewMode::kCone, w.sensor_noise()));
    EXPECT_EQ(w.sees_person(robot, ViewMode::kCone), w.sees_person(robot, ViewMode::kCone));  // same step, same draw
    if (w.sees_person(robot, ViewMode::kCone)) ++seen;
    noises.push_back(w.sensor_noise());
    w.step();
  }
  EXPECT_GT(seen, 0);
  std::sort(noises.begin(), noises.end());
  EXPECT_EQ(std::unique(noises.begin(), noises.end()), noises.end());  // a new draw each step
  EXPECT_EQ(w.detect_person(RobotPose{9.0, 1.5, 3.14159265358979}, ViewMode::kCone), Detection::kOutsideCone);
  EXPECT_TRUE(w.obstacles().discs().empty());

  // With obstacles on: whenever a disc sits on the line of an otherwise
  // visible person, the person is not seen.
  options.dynamic_obstacles = true;
  World crowded(map, model, 8, options);
  int blocked = 0;
  for (int i = 0; i < 400; ++i) {
    const bool on_line =
        std::any_of(crowded.obstacles().discs().begin(), crowded.obstacles().discs().end(),
                    [&](const Disc& d) { return segment_hits_disc(robot.position(), crowded.person().position(), d); });
    const bool in_view_without_obstacles =
        visibility_of(robot, crowded.person().position(), {}, map, ViewMode::kCone) == Detection::kSeen;
    if (on_line && in_view_without_obstacles) {
      ++blocked;
      EXPECT_EQ(crowded.detect_person(robot, ViewMode::kCone), Detection::kBlockedByObstacle);
    }
    crowded.step();
  }
  EXPECT_GT(blocked, 0);
  EXPECT_EQ(crowded.nodes_in_view(robot, ViewMode::kCone).empty(), false);
}

}  // namespace
}  // namespace foresight::sim
