// cli::load_trajectories(): the person-trajectory JSON of follow-train /
// follow-bench --trajectories (tools/follow_trajectory_file.hpp), read
// against the fixed corridor map (fixture_map.hpp). The input is the file,
// written to this process's scratch folder. Seeds:
// tests/fixtures/fuzz/trajectories/seed (fuzz/make_seeds.py: follow-trajectories
// on the corridor scenario). Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fixture_map.hpp"
#include "follow_trajectory_file.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const foresight::CompiledMap& map = foresight::fuzz::fixture_map();
  static const std::string path = foresight::fuzz::scratch_dir("trajectories") + "/trajectories.json";
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& t : foresight::cli::load_trajectories(path, map)) {
      if (t.positions.size() < 2) foresight::fuzz::finding("load_trajectories returned a trajectory of < 2 samples");
    }
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
