#pragma once
// Following policies behind one interface (dissertation 5.4, 5.5.2):
// * learned: the Q-table's greedy action in s = (robot node, predicted node
//   [, person in view]) (ε = 0 at run time); its waits become observations
//   (follow_actions.hpp); the variant's guards may override it
//   (follow_variant.hpp);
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

#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_states.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"

namespace foresight::follow {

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
  // The particle filter this policy decides on: `base` as given, or changed
  // by the policy (a learned variant's recovery).
  virtual ParticleFilterOptions filter_options(const ParticleFilterOptions& base) const { return base; }
};

class LearnedFollowPolicy final : public FollowPolicy {
 public:
  // `space`, `table` and `visits` (when given) must outlive the policy; the
  // variant says how the table's states are laid out and which guards run
  // (follow_variant.hpp). `visits` holds, per state-action pair, how often
  // training tried it (needed when variant.min_visits > 0). Throws
  // std::invalid_argument when the layouts do not match the action space.
  LearnedFollowPolicy(const FollowActionSpace& space, const QTable& table, const FollowVariant& variant = {},
                      const QTable* visits = nullptr);
  // The rule without a table: `variant` must be heuristic_only ("heuristic",
  // follow_variant.hpp); std::invalid_argument otherwise.
  LearnedFollowPolicy(const FollowActionSpace& space, const FollowVariant& variant);
  FollowMethod method() const override { return FollowMethod::kLearned; }
  FollowAction decide(const FollowContext& context) const override;
  // The same rule with another table of this layout: training calls it with
  // the learner's live Q-table, so a variant with a heuristic prior exploits
  // exactly the rule the robot runs (without the visit counts, which are
  // still being collected).
  FollowAction decide_with(const FollowContext& context, const QTable& table, const QTable* visits) const;
  bool converts_waits_to_observations() const override { return true; }
  ParticleFilterOptions filter_options(const ParticleFilterOptions& base) const override {
    return variant_.filter_options(base);
  }
  const FollowVariant& variant() const { return variant_; }

 private:
  // The variant's heuristic (follow_heuristic.hpp): the step the guards take.
  FollowAction heuristic_step(const FollowContext& context) const;

  const FollowActionSpace* space_;
  const QTable* table_;
  FollowVariant variant_;
  FollowStates states_;
  const QTable* visits_;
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

// The policy for `method`; kLearned needs `table` (std::invalid_argument if
// null), trained as `variant` (with `visits` when the variant falls back).
std::unique_ptr<FollowPolicy> make_follow_policy(FollowMethod method, const FollowActionSpace& space,
                                                 const QTable* table = nullptr, const FollowVariant& variant = {},
                                                 const QTable* visits = nullptr);

// The learned policy's tables in a Q-table file: the values of `start`, and
// (when the file has them) how often training tried each pair.
const QTable* find_visits_table(const QTableFile& file, const std::string& start);
std::string visits_table_name(const std::string& start);

}  // namespace foresight::follow
