#pragma once
// What a session tells the robot to do next. One type for every session
// (search::SearchSession, follow::FollowSession, assist::AssistSession):
// the kind says what to do, the mode which behaviour decided it, `path` the
// way from where the robot stands (docs/api.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/person_prediction.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

enum class DecisionKind : std::uint8_t {
  kMove = 0,     // drive along `path` (hand `waypoints` / `path` to the navigation stack)
  kObserve = 1,  // spend the next step rotating in place (a 360° observation), then report rotated_last_step
  kWait = 2,     // stand still this step
};
const char* to_string(DecisionKind kind);

enum class SessionMode : std::uint8_t {
  kSearching = 0,  // finding a person not seen yet (dissertation ch. 6)
  kFollowing = 1,  // following a person seen recently (ch. 5)
  kRefinding = 2,  // searching again for a person lost while following
};
const char* to_string(SessionMode mode);

// Why a session stopped without what it was for. A session that gives up
// answers finished = true and kWait from then on.
enum class GiveUpReason : std::uint8_t {
  kNone = 0,        // it has not given up (going on, or finished: the person was found)
  kTimeLimit = 1,   // the observation's elapsed_s reached the options' max_duration_s
  kPersonLost = 2,  // following: no detection for the options' lost_after_s
};
// "", "time_limit", "person_lost".
const char* to_string(GiveUpReason reason);

struct Decision {
  DecisionKind kind = DecisionKind::kWait;
  SessionMode mode = SessionMode::kSearching;
  // The session is over: a search found the person (an assist session goes
  // on following instead), or the session gave up (`reason`).
  bool finished = false;
  GiveUpReason reason = GiveUpReason::kNone;
  NodeId target_node;      // search: the current search location; follow: the neighbour driven to (kMove)
                           // or the robot's node
  Point2 target_position;  // metric position of target_node
  // The route nodes still ahead, next first and the goal last (robot-passable
  // edges only), and their positions. Following: the one neighbour while
  // moving. Empty while the robot stands (rotating or waiting).
  std::vector<NodeId> route;
  std::vector<Point2> waypoints;
  // route[stop] is where the robot must stop next (a node where the plan
  // observes, or the goal). Meaningful while kMove.
  std::size_t stop = 0;
  // kMove: the way to route[stop] through free space along the edges' paths
  // (the compiler's walkable polylines). path[0] is the robot's position
  // (the observation's pose); path.back() is waypoints[stop]. Empty otherwise.
  std::vector<Point2> path;
  NodeId robot_node;                      // where the session places the robot on the graph
  bool person_visible = false;            // this step had a detection
  std::optional<Point2> person_position;  // the detection, when there was one
  std::int64_t step = 0;                  // steps since the start (elapsed_s / dt)
  // Searching and re-finding:
  bool new_plan = false;            // this step selected a new search location
  bool switched_to_greedy = false;  // the method has handed over to greedy
  // Following: the tracker's prediction i steps ahead (invalid nodes otherwise).
  PersonPrediction prediction;

  bool moving() const { return kind == DecisionKind::kMove; }
  bool rotating() const { return kind == DecisionKind::kObserve; }
  NodeId next_node() const { return route.empty() ? target_node : route.front(); }
  Point2 next_position() const { return waypoints.empty() ? target_position : waypoints.front(); }
};

}  // namespace foresight
