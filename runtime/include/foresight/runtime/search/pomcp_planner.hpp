#pragma once
// POMCP over the search graph (Silver & Veness 2010): Monte-Carlo tree search
// over action-observation histories with a particle belief, the baseline of
// `find-bench --methods pomcp` (docs/finding.md, "POMCP").
//
// * Actions at robot node n: drive the edge to a robot-passable neighbour
//   (robot_steps_for(its length) steps, seeing its FOV set), or observe (a
//   360° turn, rotation_steps(map) steps, seeing O_n).
// * Observation: found or not. A person at node p is in view when p is in
//   the set the robot sees this step; then missed with the false-negative
//   probability at their distance (Eq. 33's model). Found ends the search.
// * Generative model: the evaluation's person walker (sim::PersonWalker on
//   the map's person model) and sensor; not the true trajectory, and not the
//   dynamic obstacles, which the HMM selectors do not know either.
// * Reward: -1 per step until found, discount `discount`, `horizon_steps`
//   steps per simulation. UCB1 on the discounted return with constant ucb_c.
// * Belief: `particles` walkers, first placed from the HMM's belief by
//   sim::placement_at_node. After each real action they advance by the steps
//   it took and survive only if the simulated sensor missed them on the
//   robot's real views (rejection, as POMCP's belief update). When fewer
//   than reinvigorate_share x particles survive, the rest are drawn again
//   from the HMM belief of that moment (particle reinvigoration).
// * Tree reuse: the subtree of the action taken and the observation "not
//   found" becomes the new root.
// * Rollout policy: drive to the destination most particles head for (or
//   wait at), turn there, then the nearest destination not yet turned at,
//   and so on: it does not double back.
// * Randomness: every decision draws from Rng(seed).split(decision index),
//   so a seed gives the same decisions at any thread count. A wall-time
//   budget (time_budget_ms > 0) makes the simulation count depend on the
//   machine, and so the decisions too.
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/sim/person_walker.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::search {

struct PomcpOptions {
  int simulations = 1000;           // per decision, >= 1 (ignored when time_budget_ms > 0)
  double time_budget_ms = 0.0;      // > 0: simulate until this much wall time has passed
  int particles = 1000;             // >= 1
  int horizon_steps = 40;           // >= 1; 40 steps of 1.5 s = 60 s
  double discount = 0.95;           // in (0, 1]
  double ucb_c = 10.0;              // >= 0; returns lie in [-1 / (1 - discount), 0]
  double reinvigorate_share = 0.1;  // in [0, 1]
  std::uint64_t seed = 1;
};

// Throws std::invalid_argument naming the bad option.
void check(const PomcpOptions& options);

struct PomcpAction {
  bool observe = false;  // turn 360° at the robot's node
  NodeId to;             // else: drive the edge to this neighbour
  bool operator==(const PomcpAction& o) const { return observe == o.observe && (observe || to == o.to); }
};

class PomcpPlanner {
 public:
  PomcpPlanner(const CompiledMap& map, const PersonModel& model, const PomcpOptions& options);
  ~PomcpPlanner();
  PomcpPlanner(PomcpPlanner&&) noexcept;
  PomcpPlanner& operator=(PomcpPlanner&&) noexcept;

  // A fresh belief: `options.particles` walkers placed from `belief` (one
  // weight per node); the tree is cleared.
  void reset(const Belief& belief);
  // The robot did `action` from `from` for `steps` steps and did not see the
  // person: every particle advances `steps` steps and survives a simulated
  // miss on each; then reinvigoration from `belief` if too few survived.
  void update(NodeId from, const PomcpAction& action, int steps, const Belief& belief);
  // Runs the simulations from the robot at `robot` and returns the action
  // with the best mean return (ties: observe first, then the smaller node id).
  PomcpAction decide(NodeId robot);

  const std::vector<sim::PersonWalker>& particles() const;
  int last_simulations() const;  // simulations of the last decide()
  int reinvigorations() const;   // updates that drew new particles so far
  std::int64_t decisions() const;

  // The sets the robot sees on each step of `action` from `from`, and its
  // position there (shared by simulation, update and tests).
  int action_steps(NodeId from, const PomcpAction& action) const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace foresight::search
