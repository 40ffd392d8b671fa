#pragma once
// Private: the pieces of a search that the simulated episode loop
// (search_episode.cpp) and the robot-side SearchSession (search_session.cpp)
// share, so that the two cannot drift apart:
//
//  * BeliefTracker: the HMM belief, one prediction (Eq. 32) per step and the
//    negative observation (Eq. 33) of the nodes in view;
//  * PlanSource: the method's selector until the time limit, then greedy
//    (Table 4);
//  * PlanExecutor: where the robot is within the current SearchPlan (route
//    nodes reached, rotation steps left), without re-planning midway (6.4.2);
//  * route_path + drive_along: the motion model of a step (speed * dt metres
//    along the edges' paths, stopping where a rotation is due or at the goal).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::search::detail {

// The node the selector plans from: map.node_at(position) when it is a
// valid node from which `fallback` (the last route node reached) is
// robot-reachable (or when there is no fallback); otherwise `fallback`; and
// when both are missing the nearest node by Euclidean distance. Without a
// fallback, a node with no robot-passable edge (a node of a passage only
// people fit through, which the robot's cell can lie nearest to) gives way
// to the nearest node that has one: planning from it would find nothing
// reachable, and the search would turn in place for good.
NodeId robot_node_at(const CompiledMap& map, Point2 position, NodeId fallback);

// The search's belief. Holds no reference to the model (the session owns its
// HMM by value and may be moved).
class BeliefTracker {
 public:
  explicit BeliefTracker(const PersonHmm& hmm) : belief_(hmm.initial_belief()) {}
  explicit BeliefTracker(Belief initial) : belief_(std::move(initial)) {}
  // Tracks the finer chain (hmm.fine_chain()) from `fine`; belief() is its
  // lumping onto nodes.
  BeliefTracker(const PersonHmm& hmm, FineBelief fine);

  // Eq. 32, `steps` times.
  void predict(const PersonHmm& hmm, std::int64_t steps);
  // Eq. 33 for the nodes in view while the person was not detected.
  void observe_negative(const PersonHmm& hmm, const std::vector<NodeId>& observed_nodes, Point2 robot_position);

  const Belief& belief() const { return belief_; }
  // The fine belief when the tracker follows the finer chain, else null.
  const FineBelief* fine() const { return tracks_fine_ ? &fine_ : nullptr; }

 private:
  Belief belief_;
  bool tracks_fine_ = false;
  FineBelief fine_, fine_next_;
};

// Plans from the method's selector; from the first selection at or after
// `switch_to_greedy_after_s` on, from a greedy selector (a method that is
// greedy already never switches).
class PlanSource {
 public:
  PlanSource(SelectorKind kind, double switch_to_greedy_after_s, const SelectorOptions& options);

  SearchPlan select(const CompiledMap& map, const PersonHmm& hmm, const Belief& belief, NodeId robot_node,
                    double time_s, const FineBelief* fine_belief = nullptr);

  SelectorKind kind() const { return kind_; }
  bool switched_to_greedy() const { return switched_; }

 private:
  SelectorKind kind_;
  double switch_after_s_;
  SelectorOptions options_;
  std::unique_ptr<SearchSelector> selector_;
  bool switched_ = false;
};

// Progress through one plan. Starting at route[0], the robot drives to each
// route node in turn; at route nodes listed in plan.rotate_at and at the goal
// when plan.rotate_at_goal it spends rotation_steps steps rotating. A plan
// that asks for nothing at all (a one-node route without a rotation, or an
// empty route) costs one waiting step, so that selecting again happens one
// step later rather than at once.
class PlanExecutor {
 public:
  enum class Action { kDrive, kRotate, kWait, kDone };

  PlanExecutor() = default;  // no plan: done
  PlanExecutor(SearchPlan plan, int rotation_steps);

  Action action() const;
  bool done() const { return action() == Action::kDone; }
  const SearchPlan& plan() const { return plan_; }
  NodeId goal() const { return plan_.goal(); }
  // Index into plan().route of the last node reached (0 at the start).
  std::size_t reached_index() const { return reached_; }
  NodeId last_reached() const;
  // Index of the node the robot must stop at next (the next rotation node
  // after the last reached one, or the goal); reached_index() while rotating.
  std::size_t stop_index() const;
  int rotation_steps_left() const { return rotation_left_; }
  bool rotates_at(std::size_t route_index) const;

  // The robot reached route[reached_index() + 1] (action() == kDrive).
  void arrive();
  // One step spent rotating (kRotate) or waiting (kWait); nothing otherwise.
  void spend_step();
  // One step spent driving: a plan with drive_steps > 0 is done after that many.
  void spend_drive_step();

 private:
  void enter(std::size_t route_index);

  SearchPlan plan_;
  int rotation_steps_ = 0;
  std::size_t reached_ = 0;
  int rotation_left_ = 0;
  int wait_left_ = 0;
  int drive_steps_left_ = 0;  // plan_.drive_steps counting down; unused when that is 0
};

// Moves `pose` up to `distance_m` along `waypoints` (driven in order, the
// first from the pose itself), stopping at waypoints[stop]; the heading
// becomes the direction of the last movement. Returns how many waypoints
// were reached (passed or stood on); `driven_m` receives the distance moved.
std::size_t drive_along(sim::RobotPose& pose, const std::vector<Point2>& waypoints, std::size_t stop, double distance_m,
                        double* driven_m = nullptr);

// Positions of plan.route[first .. last], inclusive.
std::vector<Point2> route_positions(const CompiledMap& map, const SearchPlan& plan, std::size_t first,
                                    std::size_t last);

// The way ahead along the edges' paths: from `robot` (projected onto the
// path of the edge route[reached] -> route[reached + 1]) to route[last].
struct RoutePath {
  std::vector<Point2> points;      // points[0] = robot
  std::vector<double> node_arc_m;  // arc length along `points` of route[reached + 1 .. last]
};
RoutePath route_path(const CompiledMap& map, const SearchPlan& plan, std::size_t reached, std::size_t last,
                     Point2 robot);

// One robot's side of a robot-driven search (SearchSession, TeamSession):
// its method (PlanSource), its current plan (PlanExecutor) and how the
// robot's reports advance that plan. The belief is the caller's.
class RobotPlanState {
 public:
  RobotPlanState(SelectorKind kind, double switch_to_greedy_after_s, const SelectorOptions& options,
                 double arrival_tolerance_m)
      : source_(kind, switch_to_greedy_after_s, options), tolerance_m_(arrival_tolerance_m) {}

  // `steps` steps passed (rotation and waiting steps done when the robot
  // reports them), then the route nodes the robot at `robot` has reached.
  void progress(const CompiledMap& map, Point2 robot, std::int64_t steps, bool rotated_last_step);
  // No plan yet, or the current one is done.
  bool needs_plan() const { return !have_plan_ || executor_.done(); }
  // The node a new plan starts from (robot_node_at with the last node reached).
  NodeId plan_from(const CompiledMap& map, Point2 robot) const;
  // Selects with the method (or greedy after the time limit) on `belief`.
  SearchPlan select(const CompiledMap& map, const PersonHmm& hmm, const Belief& belief, NodeId from, double time_s,
                    const FineBelief* fine_belief = nullptr) {
    return source_.select(map, hmm, belief, from, time_s, fine_belief);
  }
  // Starts `plan` and marks the nodes the robot already reached.
  void start(const CompiledMap& map, SearchPlan plan, int rotation_steps, Point2 robot);
  bool has_plan() const { return have_plan_; }
  const PlanExecutor& executor() const { return executor_; }
  bool switched_to_greedy() const { return source_.switched_to_greedy(); }
  // The searching decision for the robot at `robot` (kWait without a plan).
  Decision decision(const CompiledMap& map, Point2 robot, bool new_plan, std::int64_t step) const;
  // The same once the search is over: finished, kWait, no route.
  Decision finished_decision(const CompiledMap& map, Point2 robot, std::int64_t step) const;

 private:
  PlanSource source_;
  double tolerance_m_;
  PlanExecutor executor_;
  bool have_plan_ = false;
};

// The checks SearchSession and TeamSession share; SessionError naming
// `session`, the field and the problem. The map: nodes, adjacency lists and
// a positive step time.
void check_search_map(const CompiledMap& map, const char* session);
// PersonHmm::build of map.person ("map.person" when it does not fit).
PersonHmm build_search_hmm(const CompiledMap& map, const char* session);
// The map, the HMM's size and the options both sessions have.
void check_search_setup(const CompiledMap& map, const PersonHmm& hmm, double arrival_tolerance_m,
                        double switch_to_greedy_after_s, double max_duration_s, const char* session);

}  // namespace foresight::search::detail
