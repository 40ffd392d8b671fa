#include "foresight/runtime/follow/follow_relative_state.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::follow {
namespace {

// Tile widths: about two graph edges (1.5 m spacing on the shipped floors)
// for the metres, an eighth for the weight; past the ranges the edge tiles
// hold (a shortcut of 60 m is worth taking as surely as one of 40 m).
constexpr TileDimension kShortcut{-20.0, 40.0, 4.0};
constexpr TileDimension kLead{-30.0, 30.0, 4.0};
constexpr TileDimension kApart{0.0, 20.0, 2.5};
constexpr TileDimension kWeight{0.0, 1.0, 0.125};
// Steps out of view, banded: in view, just lost, a search's time, longer.
constexpr int kUnseenBands = 5;
int unseen_band(int steps) {
  if (steps <= 0) return 0;
  if (steps <= 2) return 1;
  if (steps <= 7) return 2;
  if (steps <= 15) return 3;
  return 4;
}
constexpr int kDiscreteFeatures = kUnseenBands * 2 * 2 * 2 * 2;

// Metres with +inf (no route) as the far end of every range, far enough past
// it that no scale (FollowFeatures) brings it back inside.
constexpr double kFar = 1e6;
double finite_or(double metres, double end_m) { return std::isfinite(metres) ? metres : kFar * end_m; }

}  // namespace

RelativeFollowState relative_follow_state(const FollowActionSpace& space, const FollowContext& c) {
  RelativeFollowState s;
  s.visible = c.person_visible && c.person_node.valid();
  s.unseen_steps = c.unseen_steps;
  s.last_seen_visited = c.last_seen_visited;
  s.destination_searched = c.predicted_destination_searched;
  const NodeId target = s.visible ? c.person_node : c.last_seen_node;
  s.target_unreachable = target.valid() && !space.robot_reachable(target);
  const NodeId destination = c.prediction.destination_node;
  if (!destination.valid() || !target.valid()) return s;
  s.destination_weight = c.prediction.destination_weight;
  const double robot_to_destination = space.robot_distance_to_m(c.robot_node, destination);
  const double robot_to_target = space.robot_distance_between_m(c.robot_node, target);
  const double target_to_destination = space.robot_distance_to_m(space.robot_proxy(target), destination);
  s.at_destination = c.robot_node == space.robot_proxy(destination);
  s.shortcut_m = finite_or(robot_to_target + c.remaining_walk_m - robot_to_destination, kShortcut.low);
  s.lead_m = finite_or(target_to_destination - robot_to_destination, kLead.low);
  s.apart_m = finite_or(robot_to_target, kApart.high);
  return s;
}

FollowFeatures::FollowFeatures(double metres_scale)
    : shortcut_({kShortcut, kWeight}, kTilings),
      lead_({kLead, kWeight}, kTilings),
      apart_({kApart, kWeight}, kTilings),
      metres_scale_(metres_scale > 0.0 ? metres_scale : 1.0) {
  // [shortcut: hidden, visible][lead: hidden, visible][apart: hidden, visible][discrete][bias]
  discrete_offset_ = 2 * shortcut_.feature_count() + 2 * lead_.feature_count() + 2 * apart_.feature_count();
  bias_ = discrete_offset_ + kDiscreteFeatures;
  count_ = bias_ + 1;
}

void FollowFeatures::active(const RelativeFollowState& s, std::vector<int>& out) const {
  out.clear();
  const int view = s.visible ? 1 : 0;
  const double shortcut[2] = {s.shortcut_m / metres_scale_, s.destination_weight};
  shortcut_.active(shortcut, view * shortcut_.feature_count(), out);
  const double lead[2] = {s.lead_m / metres_scale_, s.destination_weight};
  lead_.active(lead, 2 * shortcut_.feature_count() + view * lead_.feature_count(), out);
  const double apart[2] = {s.apart_m / metres_scale_, s.destination_weight};
  apart_.active(apart, 2 * shortcut_.feature_count() + 2 * lead_.feature_count() + view * apart_.feature_count(), out);
  int discrete = unseen_band(s.unseen_steps);
  discrete = discrete * 2 + (s.target_unreachable ? 1 : 0);
  discrete = discrete * 2 + (s.at_destination ? 1 : 0);
  discrete = discrete * 2 + (s.last_seen_visited ? 1 : 0);
  discrete = discrete * 2 + (s.destination_searched ? 1 : 0);
  out.push_back(discrete_offset_ + discrete);
  out.push_back(bias_);
}

const char* FollowFeatures::description() {
  return "follow-relative-v1: tile codings (8 tilings) of (shortcut_m, destination_weight), (lead_m, "
         "destination_weight) and (apart_m, destination_weight) per visibility, one-hot (unseen band, target "
         "unreachable, at destination, last seen "
         "visited, destination searched), bias; actions 0 rule, 1 ahead, 2 hold";
}

}  // namespace foresight::follow
