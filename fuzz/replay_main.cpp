// A main for a fuzz target without libFuzzer: runs LLVMFuzzerTestOneInput
// once on every file named on the command line (folders: every regular file
// below them, in path order). The regular build links each target with this
// and ctest replays the seed corpus and the crash fixtures
// (fuzz/CMakeLists.txt); scripts/fuzz.sh uses it with --time to find the
// slowest input of a fuzzed corpus.
//
//   <target>_fuzz_replay [--time] PATH...
//
// Exit 0 when every input ran; 1 when an exception escaped the target (the
// target catches only its reader's documented "bad input" exception) or a
// path is missing. A crash or an abort ends the process, which also fails.
// --time prints "slowest <microseconds> <path>" and "inputs <count>" last.
// Without AddressSanitizer the address space is capped (FORESIGHT_REPLAY_MEMORY_MB,
// default 4096), so a huge allocation throws std::bad_alloc (a finding)
// instead of swapping.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FORESIGHT_REPLAY_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define FORESIGHT_REPLAY_ASAN 1
#endif

namespace {

namespace fs = std::filesystem;

void cap_address_space() {
#ifndef FORESIGHT_REPLAY_ASAN
  const char* env = std::getenv("FORESIGHT_REPLAY_MEMORY_MB");
  const unsigned long long mb = env && *env ? std::strtoull(env, nullptr, 10) : 4096ull;
  if (mb == 0) return;
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(mb) << 20;
  setrlimit(RLIMIT_AS, &limit);
#endif
}

bool collect(const std::string& arg, std::vector<fs::path>& out) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) {
    out.emplace_back(arg);
    return true;
  }
  if (!fs::is_directory(arg, ec)) {
    std::fprintf(stderr, "replay: %s: no such file or folder\n", arg.c_str());
    return false;
  }
  std::vector<fs::path> found;
  for (const auto& e : fs::recursive_directory_iterator(arg, ec)) {
    if (e.is_regular_file()) found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
  return true;
}

bool run(const std::uint8_t* data, std::size_t size, const std::string& name) {
  try {
    LLVMFuzzerTestOneInput(data, size);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay: %s: uncaught exception: %s\n", name.c_str(), e.what());
  } catch (...) {
    std::fprintf(stderr, "replay: %s: uncaught exception of an unknown type\n", name.c_str());
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  bool timing = false;
  std::vector<fs::path> files;
  bool ok = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--time") == 0) {
      timing = true;
    } else {
      ok = collect(argv[i], files) && ok;
    }
  }
  cap_address_space();
  // One empty input first: the targets' one-time setup (scratch folder,
  // fixture map) is not charged to the first file's time.
  ok = run(reinterpret_cast<const std::uint8_t*>(""), 0, "<empty input>") && ok;
  long long slowest_us = -1;
  std::string slowest;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto start = std::chrono::steady_clock::now();
    ok = run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), f.string()) && ok;
    const auto us =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();
    if (us > slowest_us) {
      slowest_us = us;
      slowest = f.string();
    }
  }
  if (timing) {
    std::printf("slowest %lld %s\n", slowest_us, slowest.c_str());
    std::printf("inputs %zu\n", files.size());
  }
  std::fprintf(stderr, "replay: %zu input(s), %s\n", files.size(), ok ? "all ran" : "FAILURES above");
  return ok ? 0 : 1;
}
