#pragma once
// Following policies behind one interface (dissertation 5.4, 5.5.2):
// * learned: the Q-table's greedy action in s = (robot node, predicted node)
//   (ε = 0 at run time); its waits become observations (follow_actions.hpp);
// * direct following: each step one node toward the person's node, or toward
//   the node where they were last seen, over robot-passable edges; when that
//   node cannot be reached (a human-only passage) or the robot is already
//   there, it waits, so it gets stuck as in the dissertation;
// * three-steps-ahead heuristic: one node toward the predicted node
//   (prediction i = 3 steps ahead), its robot proxy when unreachable;
// * final-destination heuristic: one node toward the predicted final
//   destination (robot proxy when unreachable).
// Only the learned policy turns waits into observations: the heuristics and
// direct following have no observation action (5.5.1: "the heuristic ...
// does not consider observation actions").
#include <memory>
#include <string>
#include <vector>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/q_table.hpp"

namespace foresight {

enum class FollowMethod : std::uint8_t { kLearned = 0, kDirect = 1, kThreeStepsAhead = 2, kFinalDestination = 3 };
// "learned", "direct", "three-steps-ahead", "final-destination".
const char* to_string(FollowMethod method);
// Throws std::invalid_argument for an unknown name.
FollowMethod parse_follow_method(const std::string& name);
std::vector<FollowMethod> all_follow_methods();

class FollowPolicy {
 public:
  virtual ~FollowPolicy() = default;
  virtual FollowMethod method() const = 0;
  // The action to take; never a move over a robot-impassable edge.
  virtual FollowAction decide(const FollowContext& context) const = 0;
  // Whether successive waits out of view are executed as observations.
  virtual bool converts_waits_to_observations() const { return false; }
};

class LearnedFollowPolicy final : public FollowPolicy {
 public:
  // `space` and `table` must outlive the policy; throws std::invalid_argument
  // when the table's layout does not match the action space.
  LearnedFollowPolicy(const FollowActionSpace& space, const QTable& table);
  FollowMethod method() const override { return FollowMethod::kLearned; }
  FollowAction decide(const FollowContext& context) const override;
  bool converts_waits_to_observations() const override { return true; }

 private:
  const FollowActionSpace* space_;
  const QTable* table_;
};

class DirectFollowingPolicy final : public FollowPolicy {
 public:
  explicit DirectFollowingPolicy(const FollowActionSpace& space) : space_(&space) {}
  FollowMethod method() const override { return FollowMethod::kDirect; }
  FollowAction decide(const FollowContext& context) const override;

 private:
  const FollowActionSpace* space_;
};

class PredictionHeuristicPolicy final : public FollowPolicy {
 public:
  // kThreeStepsAhead or kFinalDestination (std::invalid_argument otherwise).
  PredictionHeuristicPolicy(const FollowActionSpace& space, FollowMethod method);
  FollowMethod method() const override { return method_; }
  FollowAction decide(const FollowContext& context) const override;

 private:
  const FollowActionSpace* space_;
  FollowMethod method_;
};

// The policy for `method`; kLearned needs `table` (std::invalid_argument if null).
std::unique_ptr<FollowPolicy> make_follow_policy(FollowMethod method, const FollowActionSpace& space,
                                                 const QTable* table = nullptr);

}  // namespace foresight
