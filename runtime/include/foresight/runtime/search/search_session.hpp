#pragma once
// The robot-side API for finding a person (dissertation ch. 6): a robot's own
// code (a ROS node, a behaviour tree leaf) creates one SearchSession per
// search and calls step() once per step with its pose and its detector's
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
// Call step() once per step; Observation::elapsed_s tells the session how
// many steps really passed (the belief is predicted once per step).
//
// A session is a value (movable, not copyable); the map must outlive it
// (load() keeps its own). Distinct sessions may run on distinct threads.
// The contract shared by the three sessions: docs/api.md.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/observation.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::search {

struct SearchSessionOptions {
  // The search-location selector (docs/finding.md): greedy, one-step,
  // limited, full or POMCP.
  SelectorKind selector = SelectorKind::kLimited;
  SelectorOptions selector_options;
  // After this search time the method hands over to greedy at its next
  // selection (Table 4); use the value calibrated for the environment.
  double switch_to_greedy_after_s = 1e9;
  // A route node counts as reached within this distance of the robot (or
  // once the robot is on a later segment of the route).
  double arrival_tolerance_m = 0.5;
  // The session gives up (finished, GiveUpReason::kTimeLimit) at the first
  // observation whose elapsed_s reaches this. Default: never.
  double max_duration_s = std::numeric_limits<double>::infinity();
  // The belief the search starts from; default the HMM's occupation
  // likelihood. One non-negative entry per node with a positive sum
  // (normalised here): an assist session hands over what following knew.
  std::optional<Belief> initial_belief;
  // Instead: a belief over the HMM's fine states (hmm.fine_chain()), one
  // non-negative entry per state with a positive sum. The session then
  // tracks the finer chain, which keeps the leg and direction the person
  // walks (docs/assist.md, H2-legs); belief() is its lumping onto nodes.
  // At most one of the two may be given.
  std::optional<FineBelief> initial_fine_belief;
};

// In mode kSearching a decision (core/decision.hpp) is kObserve for each
// step of a 360° observation (the session asks for ceil(rotate_s / dt) of
// them), kMove while a route is ahead, kWait while the robot stands at the
// target with nothing to do this step and once the search is finished (the
// person was detected, or the session gave up). `target_node` is the current
// search location (the plan's last node); `route`, `waypoints`, `stop` and
// `path` lead there; `new_plan` and `switched_to_greedy` are set. A search
// uses Observation::person only as "detected" (the position is passed back).
class SearchSession {
 public:
  // Builds the HMM from map.person (PersonHmm::build) and the selector.
  // Throws SessionError, naming the problem, for a map without nodes,
  // adjacency or robot distance table, a person model that does not fit the
  // map, or bad options (an initial belief of the wrong size, negative,
  // non-finite or summing to 0); never returns a half-built session.
  static SearchSession create(const CompiledMap& map, const SearchSessionOptions& options = {});
  // The same with a model built before (PersonHmm::build of this map): a
  // robot that searches again and again builds it once.
  static SearchSession create(const CompiledMap& map, PersonHmm hmm, const SearchSessionOptions& options = {});
  // Loads the compiled map (ArtifactError naming the file) and keeps it
  // inside the session.
  static SearchSession load(const std::string& artifact_path, const SearchSessionOptions& options = {});

  SearchSession(SearchSession&&) noexcept;
  SearchSession& operator=(SearchSession&&) noexcept;
  ~SearchSession();

  // One step: predicts the belief, applies the negative observation of the
  // nodes in view unless the person was detected, advances the plan (nodes
  // reached, rotation steps done) and selects a new one when it is done.
  // After a detection or giving up every call returns the finished decision.
  // Throws SessionError for an observation check_observation refuses.
  Decision step(const Observation& observation);
  // Starts the search afresh: the initial belief, no plan, the clock at 0.
  void reset();

  const Belief& belief() const;  // after the last update
  // The fine belief behind belief() when the session tracks the finer
  // chain (SearchSessionOptions::initial_fine_belief), else null.
  const FineBelief* fine_belief() const;
  const Decision& last_decision() const;
  const CompiledMap& map() const;
  const PersonHmm& hmm() const;
  SelectorKind kind() const;
  const SearchSessionOptions& options() const;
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
// unless the decision is kMove. Same motion model as run_search_episode.
// path[0] counts as where the robot stands.
RobotPose drive_toward(const RobotPose& pose, const Decision& decision, double distance_m);

}  // namespace foresight::search
