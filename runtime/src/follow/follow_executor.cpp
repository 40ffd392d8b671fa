#include "follow/follow_executor.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::follow::detail {
namespace {

// How long the robot waits, out of view, on the predicted destination for a
// person the filter has not placed there yet, while the prediction comes no
// nearer the destination, before the destination counts as searched.
constexpr double kAwaitSeconds = 18.0;

// The node of destination `d`; invalid when out of range (create() then throws).
NodeId destination_node(const CompiledMap& map, std::int32_t d) {
  return d >= 0 && static_cast<std::size_t>(d) < map.destinations.size()
             ? map.destinations[static_cast<std::size_t>(d)].node
             : NodeId();
}

}  // namespace

FollowTracker::FollowTracker(const CompiledMap& map, const FollowActionSpace& space, std::int32_t start, sim::Rng rng,
                             const ParticleFilterOptions& options, std::shared_ptr<const ParticleFilterModel> model)
    : FollowTracker(map, space, GraphParticleFilter::create(map, start, rng, options, std::move(model)),
                    destination_node(map, start)) {}

FollowTracker::FollowTracker(const CompiledMap& map, const FollowActionSpace& space, GraphParticleFilter filter,
                             NodeId found_node)
    : map_(&map), space_(&space), filter_(std::move(filter)) {
  context_.last_seen_node = found_node;
  searched_.assign(map.destinations.size(), false);
  const double dt_s = filter_.dt_s();
  auto steps = [dt_s](double seconds) {
    return dt_s > 0.0 ? std::max(1, static_cast<int>(std::floor(seconds / dt_s))) : 1;
  };
  await_steps_ = steps(kAwaitSeconds);
}

// Distances to a destination are asked with the destination first: on a map
// without dense tables its row is computed once and cached, not one row per
// place the person is seen at (distance_rows.hpp).
void FollowTracker::update_search(NodeId robot_node) {
  if (context_.person_visible) std::fill(searched_.begin(), searched_.end(), false);
  // The wait's patience restarts whenever the prediction comes nearer the
  // predicted destination than it has been during this wait.
  const bool waiting = !context_.person_visible && robot_node == waited_at_;
  const NodeId awaited_node = context_.prediction.destination_node;
  const float remaining_m = context_.prediction.node.valid() && awaited_node.valid()
                                ? map_->human_distance(awaited_node, context_.prediction.node)
                                : 0.0f;
  if (waiting && remaining_m < waited_nearest_m_) {
    waited_steps_ = 0;
    waited_nearest_m_ = remaining_m;
  } else {
    waited_steps_ = waiting ? waited_steps_ + 1 : 0;
    if (!waiting) waited_nearest_m_ = remaining_m;
  }
  waited_at_ = robot_node;
  // Standing on the predicted destination before the filter has the person
  // there is waiting for them, not searching; for a while.
  const std::int32_t predicted_destination = context_.prediction.destination;
  for (std::size_t d = 0; d < searched_.size(); ++d) {
    const NodeId proxy = space_->robot_proxy(map_->destinations[d].node);
    const bool awaited = static_cast<std::int32_t>(d) == predicted_destination && waited_steps_ < await_steps_ &&
                         (!context_.prediction.node.valid() || space_->robot_proxy(context_.prediction.node) != proxy);
    if (!context_.person_visible && robot_node == proxy && !awaited) searched_[d] = true;
  }
  // Every destination searched: start another round.
  if (std::all_of(searched_.begin(), searched_.end(), [](bool s) { return s; }))
    std::fill(searched_.begin(), searched_.end(), false);
  const std::int32_t predicted = context_.prediction.destination;
  context_.predicted_destination_searched = predicted >= 0 && static_cast<std::size_t>(predicted) < searched_.size() &&
                                            searched_[static_cast<std::size_t>(predicted)];
  context_.searched_destinations.assign(searched_.begin(), searched_.end());
  context_.next_unsearched_destination = NodeId();
  float best_m = 0.0f;
  for (std::size_t d = 0; d < searched_.size(); ++d) {
    if (searched_[d]) continue;
    const NodeId node = map_->destinations[d].node;
    const float distance_m = map_->human_distance(node, context_.last_seen_node);
    if (!context_.next_unsearched_destination.valid() || distance_m < best_m) {
      context_.next_unsearched_destination = node;
      best_m = distance_m;
    }
  }
}

void FollowTracker::observe(NodeId robot_node, Point2 robot_position, const std::optional<Point2>& person,
                            const std::vector<NodeId>& view_nodes) {
  if (started_) {
    filter_.predict();
    ++context_.step;
  }
  const ParticlePrediction before = context_.prediction;
  const bool moved = context_.previous.kind == FollowActionKind::kMove;
  context_.robot_node = robot_node;
  context_.robot_position = robot_position;
  context_.person_visible = person.has_value();
  context_.previous_person_node = context_.person_node;
  context_.person_node = NodeId();
  if (person) {
    context_.person_node = map_->node_at(person->x_m, person->y_m);
    if (context_.person_node.valid()) context_.last_seen_node = context_.person_node;
    filter_.update_detection(*person);
  } else {
    filter_.update_no_detection(view_nodes, robot_position);
  }
  context_.prediction = filter_.predict_ahead();
  context_.remaining_walk_m = filter_.remaining_walk_m(context_.prediction.destination);
  context_.unseen_steps = context_.person_visible ? 0 : context_.unseen_steps + 1;
  const bool on_last_seen = robot_node == space_->robot_proxy(context_.last_seen_node);
  context_.last_seen_visited = context_.person_visible ? on_last_seen : context_.last_seen_visited || on_last_seen;
  const bool same_belief = started_ && context_.prediction.node == before.node &&
                           context_.prediction.destination_node == before.destination_node;
  context_.still_steps = !moved && same_belief ? context_.still_steps + 1 : 0;
  context_.still_unseen_steps = !moved && !context_.person_visible && same_belief ? context_.still_unseen_steps + 1 : 0;
  update_search(robot_node);
  context_.filter = &filter_;
  started_ = true;
}

void FollowTracker::skip(int steps) {
  for (int i = 0; i < steps && started_; ++i) {
    filter_.predict();
    ++context_.step;
  }
}

FollowAction FollowExecutor::start(const FollowAction& requested, const FollowContext& context) {
  current_ = convert_waits_ ? effective_action(requested, context.previous, context.person_visible) : requested;
  left_ = current_.kind == FollowActionKind::kObserve ? std::max(1, rotation_steps_) : 1;
  return current_;
}

}  // namespace foresight::follow::detail
