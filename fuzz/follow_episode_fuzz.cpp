// cli::follow_episode_overlay(): the episode JSON of `follow-bench
// --episode-json` that `foresight render --follow-episode` reads (the
// person's recorded walk and the robot's poses; tools/follow_episode_overlay.hpp),
// against the fixed corridor map (fixture_map.hpp). The input is the file,
// written to this process's scratch folder. Seeds:
// tests/fixtures/fuzz/follow_episode/seed (fuzz/make_seeds.py: follow-bench
// --episode-json on the corridor scenario). Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fixture_map.hpp"
#include "follow_episode_overlay.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const foresight::CompiledMap& map = foresight::fuzz::fixture_map();
  static const std::string path = foresight::fuzz::scratch_dir("follow_episode") + "/episode.json";
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data), size);
  try {
    const foresight::BeliefOverlay o = foresight::cli::follow_episode_overlay(map, path);
    if (o.node_values.size() != map.node_count()) foresight::fuzz::finding("episode overlay has the wrong node count");
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
