#pragma once
// One recorded assist run as the pictures and the viewer take it: every
// step's poses, mode and detection, and the belief at each change of mode.
// The CLI reads it from `assist-bench --episode-json` (tools/assist_episode_file.hpp).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/assist/assist_simulation.hpp"

namespace foresight::render {

struct AssistEpisode {
  std::string environment, method;
  std::size_t run = 0;
  double step_s = 0.0, duration_s = 0.0;
  std::optional<std::uint32_t> artifact_crc32;  // the artifact it ran on (artifact_checksum()); absent in older files
  std::vector<assist::AssistStepRecord> steps;
  std::vector<assist::AssistSnapshot> snapshots;
};

}  // namespace foresight::render
