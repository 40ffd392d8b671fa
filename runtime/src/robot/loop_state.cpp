#include "foresight/runtime/robot/loop_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace foresight::robot {

void CycleTiming::add(double cycle_s, double step_s, bool stepped) {
  const double overhead_s = std::max(0.0, cycle_s - step_s);
  ++cycles;
  overhead_sum_s += overhead_s;
  overhead_max_s = std::max(overhead_max_s, overhead_s);
  ++overhead_bins[std::min(kBins - 1, static_cast<std::size_t>(overhead_s / kBinS))];
  if (stepped) {
    ++steps;
    step_sum_s += step_s;
    step_max_s = std::max(step_max_s, step_s);
  }
}

double CycleTiming::overhead_quantile_s(double q) const {
  if (cycles == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(cycles)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i + 1 < kBins; ++i) {
    seen += overhead_bins[i];
    if (seen >= rank) return std::min(overhead_max_s, static_cast<double>(i + 1) * kBinS);
  }
  return overhead_max_s;
}

namespace {

// The strings written here are the enums' to_string spellings: plain ASCII
// without quotes or backslashes, so they need no escaping.
void key(std::string& out, const char* name) {
  if (out.size() > 1) out += ", ";
  out += '"';
  out += name;
  out += "\": ";
}

void field(std::string& out, const char* name, const char* value) {
  key(out, name);
  out += '"';
  out += value;
  out += '"';
}

void field(std::string& out, const char* name, bool value) {
  key(out, name);
  out += value ? "true" : "false";
}

void field(std::string& out, const char* name, long long value) {
  key(out, name);
  out += std::to_string(value);
}

void field(std::string& out, const char* name, double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  key(out, name);
  out += buffer;
}

long long signed_count(std::uint64_t n) { return static_cast<long long>(n); }

}  // namespace

std::string to_json(const LoopState& s) {
  std::string out = "{";
  field(out, "session", to_string(s.session));
  field(out, "mode", to_string(s.mode));
  field(out, "kind", to_string(s.kind));
  field(out, "finished", s.finished);
  field(out, "reason", to_string(s.reason));
  field(out, "found", s.found);
  field(out, "person_visible", s.person_visible);
  field(out, "stamp_s", s.stamp_s, 6);
  field(out, "elapsed_s", s.elapsed_s, 3);
  field(out, "step", static_cast<long long>(s.step));
  field(out, "steps_taken", signed_count(s.steps_taken));
  field(out, "resets", signed_count(s.resets));
  field(out, "silent_steps", signed_count(s.silent_steps));
  field(out, "robot_node", static_cast<long long>(s.robot_node.value));
  field(out, "target_node", static_cast<long long>(s.target_node.value));
  key(out, "person");
  if (s.person) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "[%.3f, %.3f]", s.person->x_m, s.person->y_m);
    out += buffer;
  } else {
    out += "null";
  }
  key(out, "rejected");
  std::string rejected = "{";
  for (std::size_t i = 0; i < kRejectedInputKinds; ++i) {
    field(rejected, to_string(static_cast<RejectedInput>(i)), signed_count(s.rejected.counts[i]));
  }
  out += rejected + "}";
  field(out, "rejected_total", signed_count(s.rejected.total()));
  key(out, "cycle");
  std::string cycle = "{";
  field(cycle, "count", signed_count(s.timing.cycles));
  field(cycle, "steps", signed_count(s.timing.steps));
  field(cycle, "overhead_mean_ms", s.timing.overhead_mean_s() * 1e3, 4);
  field(cycle, "overhead_p99_ms", s.timing.overhead_quantile_s(0.99) * 1e3, 4);
  field(cycle, "overhead_max_ms", s.timing.overhead_max_s * 1e3, 4);
  field(cycle, "step_mean_ms", s.timing.step_mean_s() * 1e3, 4);
  field(cycle, "step_max_ms", s.timing.step_max_s * 1e3, 4);
  out += cycle + "}";
  out += "}";
  return out;
}

}  // namespace foresight::robot
