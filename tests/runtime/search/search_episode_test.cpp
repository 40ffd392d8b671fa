#include "foresight/runtime/search/search_episode.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "foresight/runtime/core/graph_route.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::search {
namespace {

using test::distance;
using test::kAllKinds;
using test::loop_map;
using test::same_belief;
using test::same_bits;

bool slit_node(NodeId n) { return n.value == test::kSlitNode; }

// True when the point is inside the human-only slit (y = 4.5, through the left block).
bool in_slit(Point2 p) { return std::abs(p.y_m - 4.5) < 0.5 && p.x_m > 2.5 && p.x_m < 5.5; }

class SearchEpisodeTest : public ::testing::Test {
 protected:
  SearchEpisodeTest() : map_(loop_map()), hmm_(search::PersonHmm::build(map_, map_.person)) {}
  CompiledMap map_;
  search::PersonHmm hmm_;
};

TEST_F(SearchEpisodeTest, SameSeedGivesIdenticalResultAndTrace) {
  for (SelectorKind kind : kAllKinds) {
    for (std::uint64_t seed : {1ull, 77ull}) {
      std::vector<EpisodeStep> ta, tb;
      const EpisodeResult a = run_search_episode(map_, hmm_, kind, seed, {}, &ta);
      const EpisodeResult b = run_search_episode(map_, hmm_, kind, seed, {}, &tb);
      EXPECT_EQ(a.found, b.found);
      EXPECT_TRUE(same_bits(a.search_time_s, b.search_time_s));
      EXPECT_TRUE(same_bits(a.robot_path_m, b.robot_path_m));
      EXPECT_EQ(a.steps, b.steps);
      ASSERT_EQ(ta.size(), tb.size()) << to_string(kind);
      for (std::size_t i = 0; i < ta.size(); ++i) {
        EXPECT_TRUE(same_bits(ta[i].robot.x_m, tb[i].robot.x_m) && same_bits(ta[i].robot.y_m, tb[i].robot.y_m));
        EXPECT_TRUE(same_bits(ta[i].person.x_m, tb[i].person.x_m) && same_bits(ta[i].person.y_m, tb[i].person.y_m));
        EXPECT_EQ(ta[i].goal, tb[i].goal);
        EXPECT_EQ(ta[i].rotating, tb[i].rotating);
        EXPECT_TRUE(same_belief(ta[i].belief, tb[i].belief)) << to_string(kind) << " step " << i;
      }
      // The trace is optional and does not change the result.
      const EpisodeResult c = run_search_episode(map_, hmm_, kind, seed);
      EXPECT_EQ(c.steps, a.steps);
      EXPECT_TRUE(same_bits(c.search_time_s, a.search_time_s));
    }
  }
}

TEST_F(SearchEpisodeTest, EveryMethodMeetsTheSamePersonForASeed) {
  for (std::uint64_t seed : {3ull, 4ull, 5ull}) {
    std::vector<std::vector<EpisodeStep>> traces;
    for (SelectorKind kind : kAllKinds) {
      traces.emplace_back();
      run_search_episode(map_, hmm_, kind, seed, {}, &traces.back());
      ASSERT_FALSE(traces.back().empty());
    }
    for (std::size_t m = 1; m < traces.size(); ++m) {
      // Same robot start, same person wherever both episodes are still running.
      EXPECT_TRUE(same_bits(traces[m][0].robot.x_m, traces[0][0].robot.x_m));
      EXPECT_TRUE(same_bits(traces[m][0].robot_heading_rad, traces[0][0].robot_heading_rad));
      const std::size_t common = std::min(traces[m].size(), traces[0].size());
      for (std::size_t i = 0; i < common; ++i) {
        ASSERT_TRUE(same_bits(traces[m][i].person.x_m, traces[0][i].person.x_m) &&
                    same_bits(traces[m][i].person.y_m, traces[0][i].person.y_m))
            << "seed " << seed << " method " << to_string(kAllKinds[m]) << " step " << i;
      }
    }
  }
  // ... and a different seed gives a different person.
  std::vector<EpisodeStep> a, b;
  run_search_episode(map_, hmm_, SelectorKind::kGreedy, sim::episode_seed(1, 0), {}, &a);
  run_search_episode(map_, hmm_, SelectorKind::kGreedy, sim::episode_seed(1, 1), {}, &b);
  EXPECT_FALSE(same_bits(a[0].person.x_m, b[0].person.x_m) && same_bits(a[0].person.y_m, b[0].person.y_m) &&
               same_bits(a[0].robot.x_m, b[0].robot.x_m) && same_bits(a[0].robot.y_m, b[0].robot.y_m));
}

TEST_F(SearchEpisodeTest, RobotStartsInTheLargestRobotComponentHeadingAlongAnEdge) {
  std::vector<int> seen(map_.node_count(), 0);
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const sim::RobotPose pose = episode_robot_start(map_, seed);
    const NodeId node = map_.node_at(pose.x_m, pose.y_m);
    ASSERT_TRUE(node.valid());
    EXPECT_FALSE(slit_node(node)) << "seed " << seed;  // only human-only edges reach the slit
    EXPECT_EQ(distance(pose.position(), map_.nodes[node.index()].position), 0.0);
    const Neighbor first = map_.adjacency[node.index()].front();  // robot edges were added first
    const Point2 q = map_.nodes[first.node.index()].position;
    EXPECT_NEAR(pose.heading_rad, std::atan2(q.y_m - pose.y_m, q.x_m - pose.x_m), 1e-12);
    ++seen[node.index()];
    // Depends on the seed only.
    const sim::RobotPose again = episode_robot_start(map_, seed);
    EXPECT_TRUE(same_bits(again.x_m, pose.x_m) && same_bits(again.heading_rad, pose.heading_rad));
  }
  // Uniform over the 23 robot-reachable nodes: each drawn in 400 draws (about 17 times).
  for (int k = 0; k < 23; ++k) {
    EXPECT_GT(seen[static_cast<std::size_t>(k)], 5) << "node " << k;
    EXPECT_LT(seen[static_cast<std::size_t>(k)], 40) << "node " << k;
  }

  // The person starts outside the robot's initial view.
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::vector<EpisodeStep> trace;
    run_search_episode(map_, hmm_, SelectorKind::kGreedy, seed, {}, &trace);
    const sim::RobotPose start{trace[0].robot.x_m, trace[0].robot.y_m, trace[0].robot_heading_rad};
    EXPECT_NE(sim::visibility_of(start, trace[0].person, {}, map_, sim::ViewMode::kCone), sim::Detection::kSeen);
    EXPECT_GT(trace.size(), 1u);
  }
}

// kPosition: a free cell, then its node; what it draws depends on the grid,
// so the node is weighted by its cells, and the heading is drawn too.
TEST_F(SearchEpisodeTest, RobotStartByPositionLandsOnARobotNodeOfTheDrawnCell) {
  const std::vector<NodeId> component = largest_robot_component(map_);
  std::vector<int> seen(map_.node_count(), 0);
  int turned = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const sim::RobotPose pose = episode_robot_start(map_, seed, RobotStart::kPosition);
    const NodeId node = map_.node_at(pose.x_m, pose.y_m);
    ASSERT_TRUE(node.valid());
    EXPECT_EQ(distance(pose.position(), map_.nodes[node.index()].position), 0.0);
    EXPECT_NE(std::find(component.begin(), component.end(), node), component.end()) << "seed " << seed;
    EXPECT_GT(pose.heading_rad, -3.14159266);
    EXPECT_LE(pose.heading_rad, 3.14159266);
    const Neighbor first = map_.adjacency[node.index()].front();
    const Point2 q = map_.nodes[first.node.index()].position;
    if (std::abs(pose.heading_rad - std::atan2(q.y_m - pose.y_m, q.x_m - pose.x_m)) > 1e-6) ++turned;
    ++seen[node.index()];
    const sim::RobotPose again = episode_robot_start(map_, seed, RobotStart::kPosition);
    EXPECT_TRUE(same_bits(again.x_m, pose.x_m) && same_bits(again.y_m, pose.y_m) &&
                same_bits(again.heading_rad, pose.heading_rad));
  }
  EXPECT_GT(turned, 300);  // not the node start's edge heading
  // Every robot node owns cells, so each is drawn; no other node is.
  for (const NodeId n : component) EXPECT_GT(seen[n.index()], 0) << "node " << n.value;
  int drawn = 0;
  for (int c : seen) drawn += c;
  EXPECT_EQ(drawn, 400);
  // The episode uses it when asked, and the person still starts out of view.
  EpisodeOptions options;
  options.robot_start = RobotStart::kPosition;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::vector<EpisodeStep> trace;
    run_search_episode(map_, hmm_, SelectorKind::kFull, seed, options, &trace);
    const sim::RobotPose start = episode_robot_start(map_, seed, RobotStart::kPosition);
    EXPECT_TRUE(same_bits(trace[0].robot.x_m, start.x_m) && same_bits(trace[0].robot.y_m, start.y_m));
    EXPECT_NE(sim::visibility_of(start, trace[0].person, {}, map_, sim::ViewMode::kCone), sim::Detection::kSeen);
  }
}

TEST_F(SearchEpisodeTest, EveryMethodFindsThePersonOnTheLoop) {
  for (SelectorKind kind : kAllKinds) {
    double total_s = 0.0;
    for (std::uint64_t k = 0; k < 30; ++k) {
      const EpisodeResult r = run_search_episode(map_, hmm_, kind, sim::episode_seed(42, k));
      EXPECT_TRUE(r.found) << to_string(kind) << " episode " << k;
      EXPECT_GT(r.search_time_s, 0.0);
      EXPECT_LT(r.search_time_s, 3600.0);
      EXPECT_DOUBLE_EQ(r.search_time_s, static_cast<double>(r.steps) * step_seconds(map_.parameters));
      EXPECT_FALSE(r.switched_to_greedy);
      total_s += r.search_time_s;
    }
    EXPECT_LT(total_s / 30.0, 600.0) << to_string(kind);
  }
}

TEST_F(SearchEpisodeTest, RobotDrivesRobotEdgesAtItsSpeedAndTheBeliefStaysNormalised) {
  const double step_m = map_.parameters.robot.speed_mps * step_seconds(map_.parameters);
  for (SelectorKind kind : kAllKinds) {
    for (std::uint64_t seed = 10; seed < 16; ++seed) {
      std::vector<EpisodeStep> trace;
      const EpisodeResult r = run_search_episode(map_, hmm_, kind, seed, {}, &trace);
      ASSERT_EQ(trace.size(), static_cast<std::size_t>(r.steps) + 1);
      double path_m = 0.0;
      for (std::size_t i = 0; i < trace.size(); ++i) {
        EXPECT_DOUBLE_EQ(trace[i].time_s, static_cast<double>(i) * step_seconds(map_.parameters));
        EXPECT_FALSE(in_slit(trace[i].robot)) << to_string(kind) << " step " << i;
        EXPECT_NEAR(trace[i].belief.sum(), 1.0, 1e-9);
        EXPECT_GE(trace[i].belief.minCoeff(), 0.0);
        if (i == 0) continue;
        const double moved = distance(trace[i].robot, trace[i - 1].robot);
        EXPECT_LE(moved, step_m + 1e-9);
        if (trace[i].rotating) {
          EXPECT_EQ(moved, 0.0);
        }
        path_m += moved;
        if (trace[i].goal.valid()) {
          EXPECT_FALSE(slit_node(trace[i].goal));
          EXPECT_TRUE(std::isfinite(map_.robot_distance(NodeId(0), trace[i].goal)));
        }
      }
      // Driving straight segments between nodes: the sum of chords is the path.
      EXPECT_NEAR(path_m, r.robot_path_m, 1e-6 * (1.0 + path_m)) << to_string(kind);
    }
  }
}

TEST_F(SearchEpisodeTest, RotationTakesCeilRotateOverDtSteps) {
  for (double rotate_s : {6.0, 5.0, 3.0, 1.0}) {
    CompiledMap map = map_;
    map.parameters.robot.rotate_s = rotate_s;
    const search::PersonHmm hmm = search::PersonHmm::build(map, map.person);
    const int expected = static_cast<int>(std::ceil(rotate_s / step_seconds(map.parameters)));
    EXPECT_EQ(rotation_steps(map), expected);
    int complete_runs = 0;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      std::vector<EpisodeStep> trace;
      const EpisodeResult r = run_search_episode(map, hmm, SelectorKind::kGreedy, seed, {}, &trace);
      int run = 0;
      for (std::size_t i = 1; i < trace.size(); ++i) {
        if (trace[i].rotating) {
          ++run;
          EXPECT_EQ(distance(trace[i].robot, trace[i - 1].robot), 0.0);
          continue;
        }
        if (run > 0) {
          EXPECT_EQ(run, expected) << "rotate_s " << rotate_s << " seed " << seed << " step " << i;
          ++complete_runs;
        }
        run = 0;
      }
      // A run cut short by the detection may be shorter, never longer.
      EXPECT_LE(run, expected);
      if (run > 0) {
        EXPECT_TRUE(r.found);
      }
    }
    EXPECT_GT(complete_runs, 0) << "rotate_s " << rotate_s;
  }
}

TEST_F(SearchEpisodeTest, NoRotationWhenRotateSecondsIsZero) {
  CompiledMap map = map_;
  map.parameters.robot.rotate_s = 0.0;
  const search::PersonHmm hmm = search::PersonHmm::build(map, map.person);
  for (SelectorKind kind : kAllKinds) {
    std::vector<EpisodeStep> trace;
    const EpisodeResult r = run_search_episode(map, hmm, kind, 8, {}, &trace);
    EXPECT_TRUE(r.found);
    EXPECT_TRUE(std::none_of(trace.begin(), trace.end(), [](const EpisodeStep& s) { return s.rotating; }));
  }
}

TEST_F(SearchEpisodeTest, SwitchesToGreedyAfterTheTimeLimit) {
  EpisodeOptions now;
  now.switch_to_greedy_after_s = 0.0;  // at the first selection
  for (std::uint64_t seed : {2ull, 9ull, 31ull}) {
    std::vector<EpisodeStep> greedy_trace;
    const EpisodeResult greedy = run_search_episode(map_, hmm_, SelectorKind::kGreedy, seed, now, &greedy_trace);
    EXPECT_FALSE(greedy.switched_to_greedy);  // greedy never "switches"
    for (SelectorKind kind : {SelectorKind::kOneStep, SelectorKind::kLimited, SelectorKind::kFull}) {
      std::vector<EpisodeStep> trace;
      const EpisodeResult r = run_search_episode(map_, hmm_, kind, seed, now, &trace);
      EXPECT_TRUE(r.switched_to_greedy) << to_string(kind);
      // Handed over before the first plan: the episode is greedy's, step for step.
      EXPECT_EQ(r.steps, greedy.steps) << to_string(kind);
      ASSERT_EQ(trace.size(), greedy_trace.size());
      for (std::size_t i = 0; i < trace.size(); ++i) {
        EXPECT_EQ(trace[i].goal, greedy_trace[i].goal);
        EXPECT_TRUE(same_belief(trace[i].belief, greedy_trace[i].belief));
      }
    }
  }
  // A limit the search never reaches leaves the method alone; one it reaches
  // switches at the next selection, after which the goals are destinations.
  EpisodeOptions late;
  late.switch_to_greedy_after_s = 30.0;
  int switched = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::vector<EpisodeStep> trace;
    const EpisodeResult never = run_search_episode(map_, hmm_, SelectorKind::kOneStep, seed);
    const EpisodeResult r = run_search_episode(map_, hmm_, SelectorKind::kOneStep, seed, late, &trace);
    EXPECT_FALSE(never.switched_to_greedy);
    EXPECT_EQ(r.switched_to_greedy, never.search_time_s > late.switch_to_greedy_after_s) << "seed " << seed;
    if (!r.switched_to_greedy) {
      EXPECT_EQ(r.steps, never.steps);
      continue;
    }
    ++switched;
    // One-step re-selects every step, so from t = 30 s + one step on every goal is a destination.
    for (const EpisodeStep& s : trace) {
      if (s.time_s < late.switch_to_greedy_after_s + 2 * step_seconds(map_.parameters) || !s.goal.valid()) continue;
      const bool destination = std::any_of(map_.destinations.begin(), map_.destinations.end(),
                                           [&](const Destination& d) { return d.node == s.goal; });
      EXPECT_TRUE(destination) << "seed " << seed << " t " << s.time_s << " goal " << s.goal.value;
    }
  }
  EXPECT_GT(switched, 0);
}

TEST_F(SearchEpisodeTest, NotFoundAtTheMaximumTime) {
  EpisodeOptions tiny;
  tiny.max_time_s = 1.0;  // less than one step
  for (SelectorKind kind : kAllKinds) {
    std::vector<EpisodeStep> trace;
    const EpisodeResult r = run_search_episode(map_, hmm_, kind, 5, tiny, &trace);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.search_time_s, 1.0);
    EXPECT_EQ(r.steps, 0);
    EXPECT_EQ(trace.size(), 1u);
  }
  // One step before a found episode's detection, the same episode is not found.
  const EpisodeResult full = run_search_episode(map_, hmm_, SelectorKind::kLimited, 5);
  ASSERT_TRUE(full.found);
  ASSERT_GT(full.steps, 1);
  EpisodeOptions cut;
  cut.max_time_s = full.search_time_s - step_seconds(map_.parameters);
  const EpisodeResult r = run_search_episode(map_, hmm_, SelectorKind::kLimited, 5, cut);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.search_time_s, cut.max_time_s);
  EXPECT_EQ(r.steps, full.steps - 1);
  cut.max_time_s = full.search_time_s;  // just enough
  EXPECT_TRUE(run_search_episode(map_, hmm_, SelectorKind::kLimited, 5, cut).found);
}

TEST_F(SearchEpisodeTest, EpisodesDoNotDependOnTheThread) {
  const int episodes = 8;
  std::vector<EpisodeResult> sequential(episodes), threaded(episodes);
  for (int k = 0; k < episodes; ++k) {
    sequential[k] = run_search_episode(map_, hmm_, SelectorKind::kFull, sim::episode_seed(7, k));
  }
  auto run = [&](int parity) {
    for (int k = episodes - 1; k >= 0; --k) {
      if (k % 2 == parity) threaded[k] = run_search_episode(map_, hmm_, SelectorKind::kFull, sim::episode_seed(7, k));
    }
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  for (int k = 0; k < episodes; ++k) {
    EXPECT_EQ(threaded[k].steps, sequential[k].steps);
    EXPECT_TRUE(same_bits(threaded[k].robot_path_m, sequential[k].robot_path_m));
  }
}

TEST_F(SearchEpisodeTest, RejectsInconsistentInput) {
  CompiledMap other = map_;  // one node more than the HMM has states
  other.nodes.push_back(GraphNode{{11.0, 8.0}, NodeKind::kRoom, 0.5, ""});
  other.rebuild_adjacency();
  EXPECT_THROW(run_search_episode(other, hmm_, SelectorKind::kGreedy, 1), std::invalid_argument);
  CompiledMap no_adjacency = map_;
  no_adjacency.adjacency.clear();
  EXPECT_THROW(run_search_episode(no_adjacency, hmm_, SelectorKind::kGreedy, 1), std::invalid_argument);
  EpisodeOptions bad;
  bad.max_time_s = std::nan("");
  EXPECT_THROW(run_search_episode(map_, hmm_, SelectorKind::kGreedy, 1, bad), std::invalid_argument);
  EXPECT_THROW(episode_robot_start(CompiledMap{}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::search
