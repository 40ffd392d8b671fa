#pragma once
// Shared plumbing for the subcommands: argument parsing with
// Boost.Program_options, error-to-exit-code mapping, progress on stderr.
#include <boost/program_options.hpp>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/progress.hpp"
#include "foresight/runtime/core/resource_limits.hpp"

namespace foresight::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Runs `body`, turning InputError, ArtifactError and usage errors into one
// line on `err` and exit code 2; other exceptions into exit code 1.
int guarded(const std::string& command, std::ostream& err, const std::function<int()>& body);

// Thrown for bad command-line usage (exit code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses `args` against `visible` plus one positional argument stored as
// "input" (every subcommand takes one input file first).
boost::program_options::variables_map parse_with_input(const Args& args,
                                                       const boost::program_options::options_description& visible);

// An output picture path: UsageError "<option>: '<path>' must end in .png or
// .svg" otherwise. The one check every command with an image output uses.
void check_image_path(const std::string& path, const std::string& option);

// Loads a compiled map, turning loader errors into InputError-like lines.
CompiledMap load_compiled(const std::string& path, const ResourceLimits& limits = {});

// Progress as one rewritten line on stderr (a plain line per stage when not a terminal).
class StderrProgress final : public ProgressSink {
 public:
  StderrProgress(std::ostream& err, std::string prefix, bool quiet = false)
      : err_(err), prefix_(std::move(prefix)), quiet_(quiet) {}
  void report(std::string_view stage, double fraction) override;

 private:
  std::ostream& err_;
  std::string prefix_;
  bool quiet_;
};

}  // namespace foresight::cli
