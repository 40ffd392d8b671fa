#pragma once
// Runs the built `foresight` CLI for the end-to-end tool tests: the exit
// code, stdout and stderr of one run, captured through temporary files in a
// test's own directory (removed again afterwards).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "test_paths.hpp"

namespace foresight::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

// The whole file, byte for byte (empty if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `foresight <args>` with stdin from /dev/null; stdout and stderr go through
// `dir`/stdout.txt and `dir`/stderr.txt. `args` is pasted into a shell
// command line as is, so callers quote paths themselves.
inline CliRun run_cli(const std::string& dir, const std::string& args) {
  namespace fs = std::filesystem;
  const fs::path out = fs::path(dir) / "stdout.txt", err = fs::path(dir) / "stderr.txt";
  const std::string cmd =
      "'" + foresight_binary() + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

}  // namespace foresight::test
