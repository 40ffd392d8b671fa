#pragma once
// The robot-side API for finding a person (dissertation ch. 6): a robot's own
// code (a ROS node, a behaviour tree leaf) creates one SearchSession per
// search and calls update() once per step with its pose and its detector's
// verdict; the session keeps the HMM belief (Eq. 32/33), asks the selector
// for the next search location when the current plan is done, and answers
// where to drive next (node and metres) and when to do a 360° observation.
//
// It runs exactly the rules of the simulated episodes (run_search_episode,
// docs/finding.md): the same belief updates, the same plan bookkeeping
// (no re-planning midway, 6.4.2), the same hand-over to greedy after
// switch_to_greedy_after_s. A robot that drives like the simulated one and
// reports what the simulator sees gets the simulator's decisions, step for
// step (tests/runtime/search/search_session_test.cpp checks this).
//
// Clock: one step lasts step_seconds() = graph.node_spacing_m /
// robot.speed_mps (1.5 s by default) — the rate the HMM was learned for.
// Call update() once per step; RobotObservation::elapsed_s tells the session
// how many steps really passed (the belief is predicted once per step).
//
// A session is a value (movable, not copyable); the map must outlive it.
// Distinct sessions may run on distinct threads.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::search {

// Map frame, metres and radians: heading 0 looks along +x, counter-clockwise positive.
using RobotPose = sim::RobotPose;

struct SessionOptions {
  // After this search time the method hands over to greedy at its next
  // selection (Table 4); use the value calibrated for the environment.
  double switch_to_greedy_after_s = 1e9;
  SelectorOptions selector;
  // A route node counts as reached within this distance of the robot (or
  // once the robot is on a later segment of the route).
  double arrival_tolerance_m = 0.5;
};

// What the robot reports once per step.
struct RobotObservation {
  RobotPose pose;
  double elapsed_s = 0.0;        // since the search started (first update: 0)
  bool rotating = false;         // this step was spent in a 360° observation
  bool person_detected = false;  // the detector confirmed the person this step
  std::optional<Point2> person_position;  // where, if known (passed back in the decision)
  // The graph nodes the robot actually looked at this step, if its
  // perception computes them (e.g. from its obstacle layer). Default: the
  // compiled visibility set O_k of the robot's node, kept within range_m and,
  // unless rotating, inside the fov_deg cone around the heading
  // (sim::nodes_in_view without obstacles).
  std::optional<std::vector<NodeId>> observed_nodes;
};

// What the robot does next.
struct SearchDecision {
  bool finished = false;  // the person was detected: the search is over
  // Spend the next step rotating in place (a 360° observation), then report
  // rotating = true. The session asks for ceil(rotate_s / dt) such steps.
  bool rotate = false;
  NodeId goal;            // the current search location (the plan's last node)
  Point2 goal_position;
  // The route nodes still ahead, next first and the goal last (robot-passable
  // edges only), and their positions: hand these to the navigation stack.
  // Empty while the robot stands at the goal (rotating or waiting).
  std::vector<NodeId> route;
  std::vector<Point2> waypoints;
  // route[stop] is where the robot must stop next: a node where the plan
  // observes with a rotation, or the goal. Meaningless while `rotate`.
  std::size_t stop = 0;
  // The way to route[stop] through free space, from the robot's position
  // along the edges' paths (the compiler's walkable polylines): follow it,
  // or hand it to the navigation stack as a guide. Empty when not driving.
  std::vector<Point2> path;
  bool new_plan = false;            // this update selected a new search location
  bool switched_to_greedy = false;  // the method has handed over to greedy
  NodeId robot_node;                // the node the session places the robot at
  std::optional<Point2> person_position;  // when finished and reported
  std::int64_t step = 0;            // steps since the start (elapsed_s / dt)

  NodeId next_node() const { return route.empty() ? goal : route.front(); }
  Point2 next_position() const { return waypoints.empty() ? goal_position : waypoints.front(); }
};

class SearchSession {
 public:
  // Builds the HMM from map.person (PersonHmm::build) and the selector.
  // Throws std::invalid_argument, naming the problem, for a map without
  // nodes, adjacency or robot distance table, a person model that does not
  // fit the map, or bad options; never returns a half-built session.
  static SearchSession create(const CompiledMap& map, SelectorKind kind, const SessionOptions& options = {});

  SearchSession(SearchSession&&) noexcept;
  SearchSession& operator=(SearchSession&&) noexcept;
  ~SearchSession();

  // One step: predicts the belief, applies the negative observation of the
  // nodes in view unless the person was detected, advances the plan (nodes
  // reached, rotation steps done) and selects a new one when it is done.
  // After a detection every call returns the finished decision. Throws
  // std::invalid_argument for a non-finite pose or an elapsed time that goes
  // backwards.
  SearchDecision update(const RobotObservation& observation);

  const Belief& belief() const;  // after the last update
  const SearchDecision& last_decision() const;
  const CompiledMap& map() const;
  const PersonHmm& hmm() const;
  SelectorKind kind() const;
  double step_seconds() const;  // the expected update period
  int rotation_steps() const;   // ceil(rotate_s / step_seconds())
  bool finished() const;

 private:
  struct State;
  explicit SearchSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// A stand-in for the robot's navigation stack, for simulations and examples:
// the pose after driving `distance_m` along decision.path (to
// waypoints[stop]; heading = direction of the last movement). Nothing moves
// while the decision says rotate or finished. Same motion model as
// run_search_episode.
RobotPose drive_toward(const RobotPose& pose, const SearchDecision& decision, double distance_m);

}  // namespace foresight::search
