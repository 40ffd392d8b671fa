#pragma once
// An episode as the viewer page plays it back (`foresight view --episode`):
// one timeline for the three kinds the benches write (follow-bench, assist-bench
// and find-bench --episode-json). Every step has the robot's pose, the true
// person, what the robot decided and, where the episode recorded one, the belief
// over the graph's nodes; events (seen, lost, hand-off, found) and decisions
// are marked on the time slider. The CLI builds it from the episode files
// (tools/view_episode_file.hpp); the page builder only reads it.
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/core/robot_pose.hpp"

namespace foresight::render {

enum class ViewEpisodeKind : std::uint8_t { kFollow = 0, kAssist = 1, kSearch = 2 };
const char* to_string(ViewEpisodeKind kind);

struct ViewStep {
  double time_s = 0.0;
  RobotPose robot;
  Point2 person;
  bool person_visible = false;
  bool rotating = false;     // a 360° observation: the camera sees all round
  std::string mode;          // "searching", "following" or "refinding"
  std::string action;        // the decision executed from this step: "move", "observe", "wait"
  NodeId robot_node;         // invalid: not recorded
  NodeId goal;               // search: the selected location; follow: the predicted node (invalid: none)
  std::int32_t belief = -1;  // index into ViewEpisode::beliefs of the belief shown at this step; -1: none
};

// A belief over the graph's nodes (node_count() weights summing to 1),
// recorded at step `step` of the episode.
struct ViewBelief {
  std::int64_t step = 0;
  std::vector<float> node_weight;
};

enum class ViewEventKind : std::uint8_t { kSeen = 0, kLost = 1, kHandoff = 2, kFound = 3, kDecision = 4 };
const char* to_string(ViewEventKind kind);

struct ViewEvent {
  std::size_t step = 0;  // index into ViewEpisode::steps
  ViewEventKind kind = ViewEventKind::kDecision;
  Point2 at;  // where it is marked on the map
  std::string label;
  NodeId target;  // a decision's goal or next node (invalid: none)
};

struct ViewEpisode {
  ViewEpisodeKind kind = ViewEpisodeKind::kFollow;
  std::string title;         // one line: method, run, trajectory or environment
  std::string belief_label;  // what the belief is, for the legend ("particle filter's node weights ...")
  std::string goal_label;    // what ViewStep::goal is ("selected search location", "predicted node ...")
  std::string start;         // follow: the start destination (which table of a policy applies); else empty
  std::vector<ViewStep> steps;
  std::vector<ViewBelief> beliefs;
  // A particle cloud at one step (follow episodes: the step --particles-step chose).
  std::vector<Point2> particles;
  std::int64_t particles_step = -1;  // index into steps; -1: none
  std::vector<ViewEvent> events;     // by step
};

// std::invalid_argument naming the problem when the episode does not fit a
// map of `node_count` nodes (a node id out of range, a belief of another
// length, a step index out of range) or has no step.
void check_view_episode(const ViewEpisode& episode, std::size_t node_count);

}  // namespace foresight::render
