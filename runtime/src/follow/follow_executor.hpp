#pragma once
// Private: the pieces of following that the simulated episode
// (follow_simulation.cpp) and the robot-side FollowSession
// (follow_session.cpp) share, so that the two cannot drift apart:
//
//  * FollowTracker: the particle filter and the decision context, one update
//    per step (prediction, then the detection or the nodes in view, then the
//    prediction i steps ahead and the still / unseen counters);
//  * FollowExecutor: from a chosen action to steps. A move and a wait take
//    one step; an observation takes rotation_steps steps and ends early in
//    the step the person is seen; a wait out of view after a wait or an
//    observation becomes an observation (5.4.2) when the policy converts.
#include <cstdint>
#include <optional>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::follow::detail {

// The filter's random stream for an episode or session seed (one derivation
// for both, so a session given an episode's seed tracks identically).
inline sim::Rng follow_filter_rng(std::uint64_t seed) { return sim::Rng(seed).split(2); }

class FollowTracker {
 public:
  // The person sets off from destination `start` (index into map.destinations).
  FollowTracker(const CompiledMap& map, const FollowActionSpace& space, std::int32_t start, sim::Rng rng,
                const ParticleFilterOptions& options, std::shared_ptr<const ParticleFilterModel> model = nullptr);
  // The person was found at `found_node`; `filter` holds the hypotheses.
  FollowTracker(const CompiledMap& map, const FollowActionSpace& space, GraphParticleFilter filter, NodeId found_node);

  // One step: from the second call on the filter first predicts one step;
  // then the detection (`person`) or, without one, the nodes in view update
  // it. `robot_node` is where the robot stands on the graph.
  void observe(NodeId robot_node, Point2 robot_position, const std::optional<Point2>& person,
               const std::vector<NodeId>& view_nodes);
  // Steps that passed without an observation (a late update): the filter
  // only predicts.
  void skip(int steps);
  // The executor's action for the coming step (kept as context.previous).
  void acted(const FollowAction& action) { context_.previous = action; }

  const FollowContext& context() const { return context_; }
  const GraphParticleFilter& filter() const { return filter_; }
  GraphParticleFilter& filter() { return filter_; }

 private:
  // Marks the destination the robot stands on as searched (all cleared on a
  // detection) and fills the context's search fields.
  void update_search(NodeId robot_node);

  const CompiledMap* map_;
  const FollowActionSpace* space_;
  GraphParticleFilter filter_;
  FollowContext context_;
  // Per destination: stood on (its robot proxy) since the last detection.
  std::vector<bool> searched_;
  // Steps in a row the robot has stood on `waited_at_` with the person out of view.
  NodeId waited_at_;
  int waited_steps_ = 0;
  int await_steps_ = 1;
  float waited_nearest_m_ = 0.0f;  // nearest the prediction came to the predicted destination meanwhile
  bool started_ = false;
};

class FollowExecutor {
 public:
  FollowExecutor(int rotation_steps, bool convert_waits)
      : rotation_steps_(rotation_steps), convert_waits_(convert_waits) {}

  // A new action is due: none is running, the observation has run its
  // course, or the person came into view during it.
  bool decision_due(const FollowContext& context) const { return left_ == 0 || context.person_visible; }
  // Starts `requested` (turned into an observation per 5.4.2 when converting);
  // returns the action that runs.
  FollowAction start(const FollowAction& requested, const FollowContext& context);
  // The action running in the coming step.
  const FollowAction& current() const { return current_; }
  // One step of it is spent.
  void spend() { left_ = left_ > 0 ? left_ - 1 : 0; }
  int rotation_steps() const { return rotation_steps_; }

 private:
  int rotation_steps_;
  bool convert_waits_;
  FollowAction current_;
  int left_ = 0;  // steps of the current action still to run
};

}  // namespace foresight::follow::detail
