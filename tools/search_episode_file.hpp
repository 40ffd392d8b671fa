#pragma once
// One simulated search as JSON (`find-bench --episode-json`), read back by
// `view --episode`: every step's robot pose, person, rotation and selected
// goal, and the HMM belief after the step's update (search_episode.hpp,
// EpisodeStep), with the checksum of the artifact it ran on.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/search_episode.hpp"

namespace foresight::cli {

struct SearchEpisodeFile {
  std::string environment, method;
  long long run = 0;
  std::uint64_t seed = 0;
  bool found = false;
  double search_time_s = 0.0;
  std::optional<std::uint32_t> artifact_crc32;
  std::vector<search::EpisodeStep> steps;
};

nlohmann::ordered_json search_episode_json(const CompiledMap& map, const SearchEpisodeFile& episode);

// Throws InputError naming the file and field for a malformed episode or one
// that does not fit the map (goal ids out of range, beliefs of another length).
SearchEpisodeFile read_search_episode(const CompiledMap& map, const std::string& path);

}  // namespace foresight::cli
