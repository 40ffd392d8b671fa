#pragma once
// The learned follower's relative state (variant "relative",
// follow_variant.hpp; docs/following.md): where the robot stands relative to
// the person and to their predicted destination, in metres and weights, not
// which graph node it stands on. Its features do not grow with the map (the
// state of Eq. 30 has N² values), so one table serves a floor of any size.
//
// State (from the decision context and the robot's shortest paths d_r):
//   visible             the person is in view this step;
//   unseen_steps        steps since they were last in view;
//   destination_weight  the filter's weight of the predicted destination D;
//   shortcut_m          d_r(robot, P) + walk_left - d_r(robot, D): how much
//                       shorter driving to D now is than trailing the person
//                       (P = their node in view, else where last seen;
//                       walk_left = their remaining walk to D by the filter);
//   lead_m              d_r(P, D) - d_r(robot, D): the robot is this much
//                       nearer D than the person (negative: behind them);
//   apart_m             d_r(robot, P): how far behind the person the robot is
//                       (a person far ahead is soon out of view);
//   target_unreachable  P lies off the robot's graph (a human-only passage);
//   at_destination      the robot stands on D (its robot proxy);
//   last_seen_visited, destination_searched   the context's search flags.
// Features (FollowFeatures): tile codings of (shortcut_m, destination_weight),
// (lead_m, destination_weight) and (apart_m, destination_weight), each once
// per visibility, one one-hot feature of the discrete part, and a bias:
// kActiveFeatures binary features are on in every state.
#include <vector>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/tile_coding.hpp"

namespace foresight::follow {

struct RelativeFollowState {
  bool visible = false;
  int unseen_steps = 0;
  double destination_weight = 0.0;
  double shortcut_m = 0.0;
  double lead_m = 0.0;
  double apart_m = 0.0;
  bool target_unreachable = false;
  bool at_destination = false;
  bool last_seen_visited = false;
  bool destination_searched = false;
};

// The relative state of a decision context (no prediction yet: weight 0, metres 0).
RelativeFollowState relative_follow_state(const FollowActionSpace& space, const FollowContext& context);

class FollowFeatures {
 public:
  // The mean walk the metre tiles were sized on: data/follow's 63 training
  // trajectories (27.24 m).
  static constexpr double kReferenceWalkM = 27.2;
  static constexpr int kTilings = 8;
  static constexpr int kActiveFeatures = 3 * kTilings + 2;

  // `metres_scale` divides every distance before tiling: 1 keeps the tiles
  // in metres (sized for walks of kReferenceWalkM), a floor whose walks are
  // twice as long tiles them twice as wide (FollowVariant::feature_scale).
  explicit FollowFeatures(double metres_scale = 1.0);
  int count() const { return count_; }
  // The kActiveFeatures active features of `state`, ascending groups.
  void active(const RelativeFollowState& state, std::vector<int>& out) const;
  // A description for the Q-table manifest ("state_space").
  static const char* description();

 private:
  TileCoding shortcut_;  // (shortcut_m, destination_weight)
  TileCoding lead_;      // (lead_m, destination_weight)
  TileCoding apart_;     // (apart_m, destination_weight)
  double metres_scale_ = 1.0;
  int discrete_offset_ = 0;
  int bias_ = 0;
  int count_ = 0;
};

}  // namespace foresight::follow
