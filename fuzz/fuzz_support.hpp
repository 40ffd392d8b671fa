#pragma once
// Shared by the fuzz targets (fuzz/README.md): a scratch folder per process
// for readers that take a path, and the one rule of every target: the
// reader's documented "bad input" exception is caught, anything else (another
// exception, a crash, a sanitizer report, a hang, a huge allocation) escapes
// and is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace foresight::fuzz {

// The source tree's tests/fixtures, baked in at build time (fuzz/CMakeLists.txt).
inline std::string fixtures_dir() { return FORESIGHT_FUZZ_FIXTURES_DIR; }

// /tmp/foresight-fuzz-<name>-<pid>/ (under $TMPDIR if set), created on first
// use and removed when the process exits normally.
inline const std::string& scratch_dir(const char* name) {
  static const std::string dir = [name] {
    namespace fs = std::filesystem;
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = tmp && *tmp ? fs::path(tmp) : fs::temp_directory_path();
    const fs::path d = base / ("foresight-fuzz-" + std::string(name) + "-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d.string();
  }();
  static const bool registered = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return true;
  }();
  (void)registered;
  return dir;
}

// Writes bytes to path (truncating); aborts if the scratch folder is unusable,
// because then no input would reach the reader.
inline void write_file(const std::string& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}
inline void write_file(const std::string& path, const std::string& bytes) {
  write_file(path, bytes.data(), bytes.size());
}

// Little-endian u32/u64 into a byte string at `at` (the file formats are LE).
inline void put_le(std::string& bytes, std::size_t at, std::uint64_t value, int width) {
  for (int i = 0; i < width; ++i)
    bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xffu);
}

// Called with every documented "bad input" error the target catches: silent,
// unless FORESIGHT_FUZZ_VERBOSE is set (then one line on stderr, to see why a
// seed is rejected: FORESIGHT_FUZZ_VERBOSE=1 <target>_fuzz_replay FILE).
inline void rejected(const std::exception& e) {
  static const bool verbose = std::getenv("FORESIGHT_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "rejected: %s\n", e.what());
}

// A finding the harness itself detects (e.g. an error code the reader
// documents it never throws): message on stderr, then abort.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

}  // namespace foresight::fuzz
