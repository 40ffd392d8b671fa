#pragma once
// The compiled map the trajectory and episode targets read against:
// tests/fixtures/fuzz/fixture/corridor_scenario.yaml, compiled once per
// process (well under a second), so the fixture follows any change of the
// compiler or the artifact format without a committed .fsm.
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "fuzz_support.hpp"

namespace foresight::fuzz {

inline const CompiledMap& fixture_map() {
  static const CompiledMap map = [] {
    NullProgress quiet;
    CompileOptions options;
    options.threads = 1;
    return compile_file(fixtures_dir() + "/fuzz/fixture/corridor_scenario.yaml", options, quiet);
  }();
  return map;
}

}  // namespace foresight::fuzz
