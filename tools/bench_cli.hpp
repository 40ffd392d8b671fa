#pragma once
// Shared by the benchmark and training subcommands (find-*, follow-*,
// known-bench): option parsing with one-line usage errors, a progress bar,
// environment naming, and the fixed-precision numbers that make their JSON
// identical at any thread count.
#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "cli_common.hpp"
#include "foresight/planning/evaluation/paired_statistics.hpp"
#include "foresight/runtime/core/progress.hpp"

namespace foresight::cli {

// --option values; UsageError (exit code 2) naming the option otherwise.
long long parse_integer(const std::string& option, const std::string& text, long long min, long long max);
std::uint64_t parse_seed(const std::string& text);
double parse_seconds(const std::string& option, const std::string& text);
double parse_fraction(const std::string& option, const std::string& text);      // in [0, 1]
double parse_non_negative(const std::string& option, const std::string& text);  // finite, >= 0
// "MIN,MAX" seconds: MIN, MAX finite and >= 0, MIN <= MAX.
std::pair<double, double> parse_seconds_range(const std::string& option, const std::string& text);
// std::thread::hardware_concurrency(), at least 1.
int default_threads();

// *.yaml / *.yml (case-insensitive).
bool is_scenario_path(const std::string& path);
// data/find1/scenario.yaml -> "find1"; maps/find1.fsm -> "find1".
std::string environment_name(const std::string& path);

// A scenario (compiled here, progress on `err`) or a compiled map (loaded).
CompiledMap load_map_input(const std::string& input, std::ostream& err, bool quiet);

// Progress bar on stderr: rewritten in place on a terminal, a line every 10 % otherwise.
class ProgressBar final : public ProgressSink {
 public:
  ProgressBar(std::ostream& err, std::string prefix, bool quiet);
  void report(std::string_view stage, double fraction) override;

 private:
  std::ostream& err_;
  std::string prefix_;
  bool quiet_;
  bool tty_;
  int last_ = -1;
};

// Fixed precision: values rounded to `decimals` places, NaN and infinity as
// null, no "-0.0"; p-values to 6 significant digits.
nlohmann::ordered_json fixed_number(double v, int decimals = 4);
nlohmann::ordered_json p_value(double p);
// One entry of a bench's paired_t_tests: {a, b, p, t, mean_difference_s, ci95_difference_s}.
nlohmann::ordered_json paired_t_test_json(const std::string& a, const std::string& b, const PairedTTest& test);
// Text tables: "-" for NaN / infinity.
std::string fmt(double v, int decimals);
std::string fmt_p(double p);

}  // namespace foresight::cli
