#pragma once
// Several robots searching for one person together (docs/team-search.md).
// One TeamSession per search; each step every robot of the team reports one
// Observation (the type every session takes) and gets one Decision back,
// with the same meaning as SearchSession's. Robots may join (add_robot) and
// drop out (remove_robot) between steps.
//
// The belief is the chapter 6 HMM (Eq. 32 once per step, Eq. 33 for every
// robot's view in which the person was not seen). Three methods:
//  * coordinated: one shared belief; a robot that needs a new search
//    location chooses it with the selector on the shared belief discounted
//    by what the other robots' current plans will observe (Eq. 33 applied
//    in advance at their goals and planned rotations), so that it maximises
//    its marginal gain in the team's chance of detection (derivation:
//    docs/team-search.md);
//  * shared: one shared belief, every robot picks with the selector alone;
//  * independent: every robot keeps its own belief from its own views only.
// A detection by any robot ends the search for all of them.
//
// With one robot every method makes SearchSession's decisions, step for step
// (tests/runtime/search/team_session_test.cpp).
#include <cstdint>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/observation.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::search {

enum class TeamMethod : std::uint8_t { kCoordinated = 0, kShared = 1, kIndependent = 2 };
const char* to_string(TeamMethod method);  // "coordinated", "shared", "independent"
// Parses those names; throws std::invalid_argument naming the bad one.
TeamMethod team_method_from_string(std::string_view name);
// The three, in that order.
std::vector<TeamMethod> all_team_methods();

struct TeamSessionOptions {
  TeamMethod method = TeamMethod::kCoordinated;
  // Every robot's selector (SearchSessionOptions::selector) and its options.
  SelectorKind selector = SelectorKind::kLimited;
  SelectorOptions selector_options;
  // As SearchSessionOptions: the hand-over to greedy, arrival and time limit.
  double switch_to_greedy_after_s = 1e9;
  double arrival_tolerance_m = 0.5;
  double max_duration_s = std::numeric_limits<double>::infinity();
  // Robots in the team at the start (ids 0 .. robots - 1); >= 0.
  int robots = 1;
};

using TeamRobotId = int;

class TeamSession {
 public:
  // Builds the HMM from map.person. Throws SessionError naming
  // "TeamSession", the field and the value for a map without nodes,
  // adjacency or step time, a person model that does not fit, or bad options.
  static TeamSession create(const CompiledMap& map, const TeamSessionOptions& options = {});
  static TeamSession create(const CompiledMap& map, PersonHmm hmm, const TeamSessionOptions& options = {});

  TeamSession(TeamSession&&) noexcept;
  TeamSession& operator=(TeamSession&&) noexcept;
  ~TeamSession();

  // A robot joins; it reports from the next step on and plans at once. An
  // independent robot starts from the HMM's initial belief. Returns its id
  // (ids are never reused).
  TeamRobotId add_robot();
  // The robot leaves; its plan no longer counts for the others. SessionError
  // for an id not in the team.
  void remove_robot(TeamRobotId id);
  // The robots in the team, in the order step() takes and returns them.
  const std::vector<TeamRobotId>& robots() const;

  // One step: observations[i] is robots()[i]'s report, all of the same step
  // (elapsed_s / step_seconds() rounds to the same integer). Returns one
  // decision per robot, in the same order. Throws SessionError for the
  // wrong number of observations, an observation check_observation refuses,
  // or observations of different steps. After a detection (or the time
  // limit) every robot's decision is finished. Without robots (all left)
  // the belief is predicted one step per call.
  std::vector<Decision> step(const std::vector<Observation>& observations);

  // The shared belief (coordinated, shared); independent: the first robot's
  // (the initial belief without robots).
  const Belief& belief() const;
  // The belief robot `id` plans on. SessionError for an unknown id.
  const Belief& belief(TeamRobotId id) const;
  const Decision& last_decision(TeamRobotId id) const;
  TeamMethod method() const;
  const TeamSessionOptions& options() const;
  const CompiledMap& map() const;
  const PersonHmm& hmm() const;
  double step_seconds() const;
  bool finished() const;

 private:
  struct State;
  explicit TeamSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// What the robots other than the one choosing are about to observe, for the
// coordinated method: `belief` after Eq. 33 applied for each plan's goal
// (when it rotates there) and its planned rotations still ahead (the nodes
// visible from there, map.visible_nodes, with the false-negative
// probability at their distance), renormalised. Not renormalised when the
// plans would leave no mass (the belief is returned as it is).
struct PlannedLooks {
  std::vector<NodeId> rotation_nodes;  // route nodes with a 360° observation still ahead
};
Belief discount_planned_looks(const PersonHmm& hmm, const CompiledMap& map, const Belief& belief,
                              const std::vector<PlannedLooks>& plans);

}  // namespace foresight::search
