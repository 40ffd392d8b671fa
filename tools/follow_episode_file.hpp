#pragma once
// One recorded following episode as JSON (`follow-bench --episode-json`),
// read back by `render --follow-episode` and `view --episode`: every step's
// poses, detection and action, the particles at one step, the filter's
// node weights at every decision (format version 2), and the checksum of
// the artifact it ran on (docs/viewer.md).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/render/view_episode.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_simulation.hpp"

namespace foresight::cli {

// run_follow_episode's episode, and the belief the policy decided on at every
// decision: the filter's weight per node (GraphParticleFilter::node_histogram)
// when the episode starts and after every executed action. Same seed and
// options give the same episode as run_follow_episode (the benchmark's).
struct RecordedFollowEpisode {
  follow::FollowEpisodeResult result;
  std::vector<render::ViewBelief> beliefs;
};
RecordedFollowEpisode record_follow_episode(const CompiledMap& map, const follow::FollowActionSpace& space,
                                            const follow::PersonTrajectory& trajectory,
                                            const follow::FollowPolicy& policy, std::uint64_t seed,
                                            follow::FollowSimulationOptions options);

nlohmann::ordered_json follow_episode_json(const CompiledMap& map, const follow::PersonTrajectory& trajectory,
                                           follow::FollowMethod method, std::size_t run,
                                           const RecordedFollowEpisode& episode, int particles_step);

struct FollowEpisodeFile {
  std::string method, trajectory, from, to;
  long long run = 0;
  bool met = false;
  long long particles_step = 0;
  std::optional<std::uint32_t> artifact_crc32;  // absent in version 1 files
  std::vector<follow::FollowStepRecord> steps;
  std::vector<Point2> particles;
  std::vector<render::ViewBelief> beliefs;  // empty in version 1 files
};

// Throws InputError naming the file and field for a malformed episode or one
// that does not fit the map (node ids out of range, beliefs of another length).
FollowEpisodeFile read_follow_episode(const CompiledMap& map, const std::string& path);

}  // namespace foresight::cli
