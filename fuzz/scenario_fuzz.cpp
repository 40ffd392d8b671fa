// load_scenario() and is_scenario_file(): the fuzz input is the scenario
// YAML, written to <scratch>/scenarios/scenario.yaml. The maps it may refer to
// are fixed: <scratch>/maps is tests/fixtures/maps (so the seeds, the files of
// tests/fixtures/scenarios read by path, find `../maps/grey_p5.yaml`), and
// <scratch>/scenarios holds map.yaml, map.bt, two_rooms.yaml, corridor.yaml and tracks/ (all
// links into tests/fixtures). load_scenario checks that the map exists and has
// a map extension; it does not read it. Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

namespace {

std::string make_layout() {
  namespace fs = std::filesystem;
  const fs::path dir = foresight::fuzz::scratch_dir("scenario");
  const fs::path fixtures = foresight::fuzz::fixtures_dir();
  fs::create_directories(dir / "scenarios");
  const auto link = [](const fs::path& target, const fs::path& at) {
    std::error_code ec;
    fs::create_symlink(target, at, ec);
    if (ec) foresight::fuzz::finding("cannot link " + at.string() + ": " + ec.message());
  };
  link(fixtures / "maps", dir / "maps");
  link(fixtures / "scenarios" / "tracks", dir / "scenarios" / "tracks");
  link(fixtures / "maps" / "grey_p5.yaml", dir / "scenarios" / "map.yaml");
  link(fixtures / "cli" / "two_rooms.yaml", dir / "scenarios" / "two_rooms.yaml");
  link(fixtures / "fuzz" / "fixture" / "corridor.yaml", dir / "scenarios" / "corridor.yaml");
  link(fixtures / "fuzz" / "fixture" / "room.bt", dir / "scenarios" / "map.bt");
  return (dir / "scenarios" / "scenario.yaml").string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = make_layout();
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data), size);
  try {
    (void)foresight::is_scenario_file(path);
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  try {
    const foresight::Scenario s = foresight::load_scenario(path);
    if (s.map_path.empty()) foresight::fuzz::finding("load_scenario returned no map path");
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
