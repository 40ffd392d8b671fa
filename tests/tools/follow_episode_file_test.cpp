// One following episode as follow-bench --episode-json records it
// (tools/follow_episode_file.hpp): the same episode as the benchmark's
// run_follow_episode, with the filter's belief at every decision, and the
// file read back as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>
#include <string>

#include "follow_episode_file.hpp"
#include "follow_trajectory_file.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight::cli {
namespace {

class FollowEpisodeFileTest : public test::CliFixture {
 protected:
  FollowEpisodeFileTest() : CliFixture("follow_episode_file") {}
};

TEST_F(FollowEpisodeFileTest, RecordsTheBenchmarksEpisodeAndABeliefPerDecision) {
  ASSERT_EQ(run("compile " + data_arg("follow/scenario.yaml") + " -o '" + path("follow.fsm") + "' -q").exit_code, 0);
  const CompiledMap map = load_artifact(path("follow.fsm"));
  const std::vector<follow::PersonTrajectory> walks =
      load_trajectories(test::source_dir() + "/data/follow/trajectories.json", map);
  ASSERT_FALSE(walks.empty());
  const follow::FollowActionSpace space(map);
  const auto policy = follow::make_follow_policy(follow::FollowMethod::kThreeStepsAhead, space);
  follow::FollowSimulationOptions options;
  options.filter.particle_count = 200;
  options.record = true;
  options.record_particles_at_step = 4;
  const follow::FollowEpisodeResult want = follow::run_follow_episode(map, space, walks[0], *policy, 7, options);
  const RecordedFollowEpisode got = record_follow_episode(map, space, walks[0], *policy, 7, options);
  EXPECT_EQ(got.result.met, want.met);
  EXPECT_EQ(got.result.steps, want.steps);
  EXPECT_EQ(got.result.robot_path_m, want.robot_path_m);
  ASSERT_EQ(got.result.records.size(), want.records.size());
  for (std::size_t i = 0; i < want.records.size(); ++i) {
    EXPECT_EQ(got.result.records[i].robot_node, want.records[i].robot_node) << i;
    EXPECT_EQ(got.result.records[i].action, want.records[i].action) << i;
    EXPECT_EQ(got.result.records[i].predicted_node, want.records[i].predicted_node) << i;
  }
  ASSERT_EQ(got.result.particles.size(), want.particles.size());
  // A belief when it starts and after every action: steps rise, weights sum to 1.
  ASSERT_GE(got.beliefs.size(), 2u);
  EXPECT_EQ(got.beliefs.front().step, 0);
  EXPECT_EQ(got.beliefs.back().step, want.steps);
  for (std::size_t b = 0; b < got.beliefs.size(); ++b) {
    ASSERT_EQ(got.beliefs[b].node_weight.size(), map.node_count());
    const double sum = std::accumulate(got.beliefs[b].node_weight.begin(), got.beliefs[b].node_weight.end(), 0.0);
    EXPECT_NEAR(sum, 1.0, 1e-5) << b;
    if (b > 0) {
      EXPECT_GT(got.beliefs[b].step, got.beliefs[b - 1].step) << b;
    }
  }
  // Written and read back.
  write_file_atomically(path("ep.json"),
                        follow_episode_json(map, walks[0], follow::FollowMethod::kThreeStepsAhead, 0, got, 4).dump());
  const FollowEpisodeFile f = read_follow_episode(map, path("ep.json"));
  EXPECT_EQ(f.artifact_crc32, artifact_checksum(map));
  EXPECT_EQ(f.steps.size(), want.records.size());
  EXPECT_EQ(f.particles_step, 4);
  ASSERT_EQ(f.beliefs.size(), got.beliefs.size());
  EXPECT_EQ(f.beliefs.back().node_weight, got.beliefs.back().node_weight);
  EXPECT_EQ(f.steps.back().robot_node, want.records.back().robot_node);
}

}  // namespace
}  // namespace foresight::cli
