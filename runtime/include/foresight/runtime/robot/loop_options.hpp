#pragma once
// What a RobotLoop (robot_loop.hpp) runs: which session, from which files,
// with which limits. The ROS node's private parameters map one to one onto
// these fields (docs/ros.md).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::robot {

// The behaviour a loop drives: a SearchSession, a FollowSession or an
// AssistSession (docs/api.md).
enum class SessionKind : std::uint8_t { kSearch = 0, kFollow = 1, kAssist = 2 };
// "search", "follow", "assist".
const char* to_string(SessionKind kind);
// The kind named `name` (as to_string spells it); false for anything else.
bool parse_session_kind(const std::string& name, SessionKind& out);
// The selector named `name` (as search::to_string spells it: "greedy",
// "one-step", "limited", "full", "pomcp"); false for anything else.
bool parse_selector_kind(const std::string& name, search::SelectorKind& out);

struct RobotLoopOptions {
  SessionKind session = SessionKind::kSearch;
  // The compiled map (.fsm) and, for follow (optional: without one the
  // heuristic rule follows) and assist (required), the Q-tables (.fsq).
  std::string artifact_path;
  std::string policy_path;
  // The search-location selector; unset: the session's default (limited
  // for a search, full for an assist session's searches).
  std::optional<search::SelectorKind> selector;
  // A search hands over to greedy after this long (SearchSessionOptions);
  // unset: never.
  std::optional<double> switch_to_greedy_after_s;
  // Follow: give up (GiveUpReason::kPersonLost) after this long without a
  // detection; assist: search again after it. Unset: never for follow, the
  // assist session's calibrated 6 s for assist.
  std::optional<double> lost_after_s;
  // Give up (GiveUpReason::kTimeLimit) once the session has run this long.
  double max_duration_s = std::numeric_limits<double>::infinity();
  // The path handed to the robot ends this far from the person's last
  // detection (following: the robot does not drive into the person).
  double standoff_m = 1.0;
  // How far the robot's detector sees (at most the map's robot.range_m).
  // The session runs on the map as if compiled for it (detection_range.hpp):
  // the selector plans with it, and only nodes within it count as looked at.
  // Unset: kDefaultDetectionRangeM (2 m), or the map's range when shorter.
  std::optional<double> detection_range_m;
  // A step in which no detection message arrived: true, "looked from the
  // step's pose and saw nobody" (a detector that publishes only when it sees
  // someone); false, "did not look" (no negative information). Without it, a
  // search that hears only positive detections learns nothing where it
  // looked, and returns to the same places.
  bool no_detections_means_nobody = true;
  // A robot pose older than this (against the cycle's time) is stale: the
  // loop does not step on it.
  double max_pose_age_s = 1.0;
  // The follow filter's random streams.
  std::uint64_t seed = 1;
};

}  // namespace foresight::robot
