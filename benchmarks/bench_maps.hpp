#pragma once
// The shipped environments the benchmarks run on, compiled once per program.
#include <string>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/progress.hpp"

namespace foresight::bench {

// data/<name>/scenario.yaml compiled with the default options, quietly.
inline CompiledMap compile_shipped_scenario(const std::string& name) {
  NullProgress quiet;
  return compile_file(std::string(FORESIGHT_SOURCE_DIR) + "/data/" + name + "/scenario.yaml", CompileOptions{}, quiet);
}

// data/find1, compiled on first use (the map most benchmarks share).
inline const CompiledMap& find1_map() {
  static const CompiledMap map = compile_shipped_scenario("find1");
  return map;
}

}  // namespace foresight::bench
