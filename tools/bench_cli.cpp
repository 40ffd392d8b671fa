#include "bench_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <thread>

#include "foresight/preprocess/compile_map.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

long long parse_integer(const std::string& option, const std::string& text, long long min, long long max) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < min || v > max) {
    throw UsageError("--" + option + ": '" + text + "' must be an integer in " + std::to_string(min) + ".." +
                     std::to_string(max));
  }
  return v;
}

std::uint64_t parse_seed(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE) {
    throw UsageError("--seed: '" + text + "' must be a non-negative integer below 2^64");
  }
  return static_cast<std::uint64_t>(v);
}

double parse_seconds(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !(v > 0.0)) {
    throw UsageError("--" + option + ": '" + text + "' must be a positive number of seconds");
  }
  return v;
}

double parse_fraction(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= 0.0 && v <= 1.0))
    throw UsageError("--" + option + ": '" + text + "' must be a number in [0, 1]");
  return v;
}

double parse_non_negative(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || !(v >= 0.0))
    throw UsageError("--" + option + ": '" + text + "' must be a finite number >= 0");
  return v;
}

std::pair<double, double> parse_seconds_range(const std::string& option, const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw UsageError("--" + option + ": '" + text + "' must be MIN,MAX");
  const double lo = parse_non_negative(option, text.substr(0, comma));
  const double hi = parse_non_negative(option, text.substr(comma + 1));
  if (lo > hi) throw UsageError("--" + option + ": MIN " + text.substr(0, comma) + " is above MAX");
  return {lo, hi};
}

int default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

bool is_scenario_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".yaml" || ext == ".yml";
}

// data/find1/scenario.yaml -> "find1"; maps/find1.fsm -> "find1".
std::string environment_name(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string stem = p.stem().string();
  if ((stem == "scenario" || stem == "map") && is_scenario_path(path)) {
    const std::string parent = std::filesystem::absolute(p).parent_path().filename().string();
    if (!parent.empty()) return parent;
  }
  return stem;
}

CompiledMap load_map_input(const std::string& input, std::ostream& err, bool quiet) {
  if (!is_scenario_path(input)) return load_compiled(input);
  StderrProgress progress(err, "compile", quiet);
  return compile_file(input, CompileOptions{}, progress);
}

ProgressBar::ProgressBar(std::ostream& err, std::string prefix, bool quiet)
    : err_(err), prefix_(std::move(prefix)), quiet_(quiet), tty_(&err == &std::cerr && isatty(STDERR_FILENO)) {}

void ProgressBar::report(std::string_view stage, double fraction) {
  if (quiet_) return;
  const int pct = static_cast<int>(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0));
  if (tty_) {
    if (pct == last_ && fraction < 1.0) return;
    last_ = pct;
    constexpr int kWidth = 40;
    const int filled = pct * kWidth / 100;
    err_ << "\r[" << prefix_ << "] " << stage << " [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << std::setw(3) << pct << "%";
    if (fraction >= 1.0) err_ << "\n";
    err_ << std::flush;
  } else {
    const int decile = pct / 10;
    if (decile == last_) return;
    last_ = decile;
    err_ << "[" << prefix_ << "] " << stage << " " << decile * 10 << "%\n" << std::flush;
  }
}

json fixed_number(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

json p_value(double p) {
  if (!std::isfinite(p)) return nullptr;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", p);
  return std::strtod(buf, nullptr);
}

json paired_t_test_json(const std::string& a, const std::string& b, const PairedTTest& test) {
  json t;
  t["a"] = a;
  t["b"] = b;
  t["p"] = p_value(test.p_two_tailed);
  t["t"] = fixed_number(test.t);
  t["mean_difference_s"] = fixed_number(test.mean_difference);
  t["ci95_difference_s"] = fixed_number(test.ci95_half_width);
  return t;
}

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string fmt_p(double p) {
  if (!std::isfinite(p)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", p);
  return buf;
}

}  // namespace foresight::cli
