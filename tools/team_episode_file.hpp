#pragma once
// One simulated team search as JSON (`find-bench --robots K --episode-json`),
// read back by `render --team-episode`: every step's robot poses, their
// current search locations, the person and the shared belief after the
// step's update (team_episode.hpp, TeamEpisodeStep), with the checksum of
// the artifact it ran on.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/team_episode.hpp"

namespace foresight::cli {

struct TeamEpisodeFile {
  std::string environment, method, selector;
  int robots = 0;
  long long run = 0;
  std::uint64_t seed = 0;
  bool found = false;
  int found_by = -1;
  double search_time_s = 0.0;
  std::vector<double> robot_path_m;  // per robot
  std::vector<search::TeamEpisodeStep> steps;
};

nlohmann::ordered_json team_episode_json(const CompiledMap& map, const TeamEpisodeFile& episode);

// Throws InputError naming the file and field for a malformed episode, one
// without robots, or one that does not fit the map (recorded on another
// artifact, goal ids out of range, beliefs of another length).
TeamEpisodeFile read_team_episode(const CompiledMap& map, const std::string& path);

}  // namespace foresight::cli
