#pragma once
// The state record of a robot loop (robot_loop.hpp): what the session last
// decided, how long it has run, what inputs were refused, and how long the
// loop's cycles take. The ROS node publishes to_json() on its `state` topic
// (docs/ros.md lists the keys).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/robot/loop_options.hpp"
#include "foresight/runtime/robot/rejected_input.hpp"

namespace foresight::robot {

// Time per cycle, measured by the caller around its whole cycle
// (RobotLoop::record_cycle), split into the session's step() and the rest
// (the loop and the caller's own work: transforms, messages).
struct CycleTiming {
  // The overhead's histogram: 50 µs bins up to 5 ms, then one for the rest.
  static constexpr double kBinS = 50e-6;
  static constexpr std::size_t kBins = 101;

  std::uint64_t cycles = 0;
  std::uint64_t steps = 0;  // cycles that called step()
  double overhead_sum_s = 0.0, overhead_max_s = 0.0;
  double step_sum_s = 0.0, step_max_s = 0.0;
  std::array<std::uint64_t, kBins> overhead_bins{};

  void add(double cycle_s, double step_s, bool stepped);
  double overhead_mean_s() const { return cycles ? overhead_sum_s / static_cast<double>(cycles) : 0.0; }
  double step_mean_s() const { return steps ? step_sum_s / static_cast<double>(steps) : 0.0; }
  // The upper edge of the bin holding the q-quantile of the overhead (the
  // maximum when that is the last bin); 0 before any cycle.
  double overhead_quantile_s(double q) const;
};

struct LoopState {
  SessionKind session = SessionKind::kSearch;
  // The last decision's kind, mode, end and reason (to_string spellings).
  DecisionKind kind = DecisionKind::kWait;
  SessionMode mode = SessionMode::kSearching;
  bool finished = false;
  GiveUpReason reason = GiveUpReason::kNone;
  // The session has had a detection since it started (a search that finished
  // with reason kNone found the person).
  bool found = false;
  bool person_visible = false;  // the last step had a detection
  // The time of the last tick: the stamp of the path, goal and belief that
  // tick gave, so a reader of the record can pair it with them.
  double stamp_s = 0.0;
  double elapsed_s = 0.0;          // the session's time (since its first step)
  std::int64_t step = 0;           // the session's step index
  std::uint64_t steps_taken = 0;   // step() calls since the session started
  std::uint64_t resets = 0;        // fresh sessions since the loop was made
  std::uint64_t silent_steps = 0;  // steps without any detection message (since the loop was made)
  NodeId robot_node, target_node;
  std::optional<Point2> person;  // the last detection the loop used (map frame)
  RejectedInputCounts rejected;  // since the loop was made (reset keeps them)
  CycleTiming timing;
};

// One line of JSON: {"session": "search", "mode": "searching", "kind":
// "move", "finished": false, "reason": "", "found": false, ...}.
std::string to_json(const LoopState& state);

}  // namespace foresight::robot
