// cli::read_assist_episode(): the run JSON of `assist-bench --episode-json`
// that `foresight render --assist-episode` reads (steps, modes, poses and the
// belief at each hand-off; tools/assist_episode_file.hpp), against the fixed
// corridor map (fixture_map.hpp). The input is the file, written to this
// process's scratch folder. Seeds: tests/fixtures/fuzz/assist_episode/seed
// (fuzz/make_seeds.py: assist-bench --episode-json on the corridor
// scenario). Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "assist_episode_file.hpp"
#include "fixture_map.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const foresight::CompiledMap& map = foresight::fuzz::fixture_map();
  static const std::string path = foresight::fuzz::scratch_dir("assist_episode") + "/episode.json";
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data), size);
  try {
    const foresight::cli::AssistEpisodeFile e = foresight::cli::read_assist_episode(map, path);
    if (e.steps.empty()) foresight::fuzz::finding("an episode without steps was accepted");
    for (const auto& s : e.snapshots)
      if (s.node_weight.size() != map.node_count()) foresight::fuzz::finding("a snapshot has the wrong node count");
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
