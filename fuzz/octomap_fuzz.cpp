// load_octomap(): an OctoMap .bt or .ot file. The first input byte picks the
// file type (bit 0: 0 = .bt, 1 = .ot) and one of four height bands /
// resolutions (bits 1-2; the projection comes from the command line, not the
// file, so it is not fuzzed beyond these); the rest is the file, written to
// this process's scratch folder. Seeds: tests/fixtures/fuzz/octomap/seed (the
// room of tests/preprocess/map_source_test.cpp, with the selector byte).
// Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/preprocess/map_source.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string dir = foresight::fuzz::scratch_dir("octomap");
  static const foresight::OctomapProjection kBands[4] = {
      {0.0, 2.0, 0.0}, {0.0, 1.0, 0.05}, {-1.0, 3.0, 0.2}, {1.2, 2.0, 0.0}};
  const std::string path = dir + ((data[0] & 1u) ? "/map.ot" : "/map.bt");
  const foresight::OctomapProjection& band = kBands[(data[0] >> 1) & 3u];
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const foresight::LoadedMap map = foresight::load_octomap(path, band);
    const auto& g = map.grid;
    if (g.width_cells <= 0 || g.height_cells <= 0 ||
        g.cells.size() != static_cast<std::size_t>(g.width_cells) * static_cast<std::size_t>(g.height_cells)) {
      foresight::fuzz::finding("load_octomap returned an inconsistent grid");
    }
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
