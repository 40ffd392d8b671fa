#pragma once
// Context every foresight benchmark records in its JSON (compiler,
// assertions), read by scripts/benchmarks_to_markdown.py.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace foresight::bench {

inline std::string compiler_version() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

inline void add_build_context() {
  benchmark::AddCustomContext("foresight_compiler", compiler_version());
#ifdef NDEBUG
  benchmark::AddCustomContext("foresight_assertions", "off (NDEBUG)");
#else
  benchmark::AddCustomContext("foresight_assertions", "on");
#endif
}

// The main() of every benchmark program: Google Benchmark's flags, the build
// context, then `setup` (extra context, RegisterBenchmark calls), then the run.
inline int benchmark_main(int argc, char** argv, const std::function<void()>& setup = {}) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  add_build_context();
  if (setup) setup();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace foresight::bench
