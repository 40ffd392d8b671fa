#include "foresight/runtime/follow/follow_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "follow/follow_executor.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::follow {
namespace {

// Stream id split from the episode seed for the camera (the filter's is
// detail::follow_filter_rng).
constexpr std::uint64_t kSensorStream = 1;

void check_trajectory(const CompiledMap& map, const PersonTrajectory& trajectory) {
  if (trajectory.from_destination < 0 ||
      trajectory.from_destination >= static_cast<std::int32_t>(map.destinations.size()) ||
      trajectory.to_destination < 0 ||
      trajectory.to_destination >= static_cast<std::int32_t>(map.destinations.size()) || trajectory.positions.empty())
    throw std::invalid_argument("follow simulation: trajectory '" + trajectory.name +
                                "' needs a start and a final destination of the map and samples");
}

}  // namespace

FollowSimulation::FollowSimulation(const CompiledMap& map, const FollowActionSpace& space,
                                   const PersonTrajectory& trajectory, std::uint64_t seed,
                                   const FollowSimulationOptions& options)
    : map_(&map),
      space_(&space),
      trajectory_(&trajectory),
      options_(options),
      sensor_rng_(sim::Rng(seed).split(kSensorStream)) {
  check_trajectory(map, trajectory);
  tracker_ = std::make_unique<detail::FollowTracker>(
      map, space, trajectory.from_destination, detail::follow_filter_rng(seed), options.filter, options.filter_model);
  executor_ = std::make_unique<detail::FollowExecutor>(std::max(1, search::rotation_steps(map)),
                                                       options.convert_waits_to_observations);
  const NodeId start = map.destinations[static_cast<std::size_t>(trajectory.from_destination)].node;
  destination_node_ = space.robot_proxy(map.destinations[static_cast<std::size_t>(trajectory.to_destination)].node);
  const NodeId robot = space.robot_proxy(start);
  const Point2 robot_position = map.nodes[robot.index()].position;
  pose_.x_m = robot_position.x_m;
  pose_.y_m = robot_position.y_m;
  // Facing where the person walks first.
  for (const Point2& p : trajectory.positions) {
    if (distance_m(p, robot_position) > 0.05) {
      pose_.heading_rad = std::atan2(p.y_m - pose_.y_m, p.x_m - pose_.x_m);
      break;
    }
  }
  robot_node_ = robot;
  step_limit_ = follow_step_limit(trajectory, options);
  if (options_.record) records_.reserve(static_cast<std::size_t>(step_limit_) + 1);
  sense(false);
}

FollowSimulation::FollowSimulation(FollowSimulation&&) noexcept = default;
FollowSimulation& FollowSimulation::operator=(FollowSimulation&&) noexcept = default;
FollowSimulation::~FollowSimulation() = default;

const FollowContext& FollowSimulation::context() const { return tracker_->context(); }
const GraphParticleFilter& FollowSimulation::filter() const { return tracker_->filter(); }

void FollowSimulation::sense(bool rotating) {
  const sim::ViewMode mode = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
  const double noise_u = sensor_rng_.uniform01();  // one draw per step, whatever the geometry
  const std::int64_t step = tracker_->context().step + (metrics_.sensed_steps > 0 ? 1 : 0);
  const Point2 person = trajectory_->position_at(step);
  const sim::Detection detection = sim::detect_person(pose_, person, no_obstacles_, *map_, mode, noise_u);
  const bool seen = detection == sim::Detection::kSeen;
  if (!seen) view_scratch_ = sim::nodes_in_view(pose_, no_obstacles_, *map_, mode);
  const int unseen_before = tracker_->context().unseen_steps;
  tracker_->observe(robot_node_, pose_.position(), seen ? std::optional<Point2>(person) : std::nullopt,
                    seen ? no_nodes_ : view_scratch_);
  const FollowContext& c = tracker_->context();
  ++metrics_.sensed_steps;
  metrics_.visible_steps += seen ? 1 : 0;
  metrics_.longest_unseen_steps = std::max(metrics_.longest_unseen_steps, c.unseen_steps);
  if (seen && unseen_before > 0 && metrics_.sensed_steps > 1) {
    ++metrics_.reacquisitions;
    metrics_.reacquire_steps += unseen_before;
  }
  metrics_.distance_sum_m += distance_m(pose_.position(), person);
  metrics_.longest_still_unseen_steps = std::max(metrics_.longest_still_unseen_steps, c.still_unseen_steps);
  if (options_.record_particles_at_step == c.step) {
    recorded_particles_.clear();
    for (const Particle& p : tracker_->filter().particles())
      recorded_particles_.push_back(tracker_->filter().particle_position(p));
  }
  if (options_.record) record(rotating);
}

void FollowSimulation::record(bool rotating) {
  const FollowContext& c = tracker_->context();
  FollowStepRecord r;
  r.step = c.step;
  r.robot_node = c.robot_node;
  r.robot = pose_;
  r.person = trajectory_->position_at(c.step);
  r.person_visible = c.person_visible;
  r.rotating = rotating;
  r.predicted_node = c.prediction.node;
  r.predicted_destination_node = c.prediction.destination_node;
  records_.push_back(r);
}

void FollowSimulation::face_tracked_person() {
  // A following robot's tracker keeps a person it sees centred in the camera:
  // when the person was seen in this step, the camera stays on them through
  // the next step (they can still be lost behind a wall, out of range or to
  // the detector's false negatives).
  const FollowContext& c = tracker_->context();
  if (!c.person_visible) return;
  const Point2 next = trajectory_->position_at(c.step + 1);
  const double dx = next.x_m - pose_.x_m, dy = next.y_m - pose_.y_m;
  if (std::hypot(dx, dy) > 1e-6) pose_.heading_rad = std::atan2(dy, dx);
}

bool FollowSimulation::met() const {
  return robot_node_ == destination_node_ && context().step >= trajectory_->arrival_step();
}

void FollowSimulation::step_once(const FollowAction& action) {
  switch (action.kind) {
    case FollowActionKind::kMove: {
      if (space_->index_of(robot_node_, action) < 0)
        throw std::logic_error("follow simulation: node " + std::to_string(action.target.value) +
                               " is not a robot-passable neighbour of node " + std::to_string(robot_node_.value));
      robot_path_m_ += map_->edges[action.edge.index()].length_m;
      const Point2 to = map_->nodes[action.target.index()].position;
      // It arrives facing along the last piece of the edge's path.
      const std::vector<Point2> path = edge_polyline(*map_, action.edge, robot_node_);
      const Point2 from = path.size() >= 2 ? path[path.size() - 2] : pose_.position();
      pose_.heading_rad = std::atan2(to.y_m - from.y_m, to.x_m - from.x_m);
      pose_.x_m = to.x_m;
      pose_.y_m = to.y_m;
      robot_node_ = action.target;
      face_tracked_person();
      sense(false);
      break;
    }
    case FollowActionKind::kWait:
      face_tracked_person();
      sense(false);
      break;
    case FollowActionKind::kObserve:
      sense(true);
      break;
  }
}

FollowAction FollowSimulation::execute(const FollowAction& requested) {
  if (done()) return FollowAction::wait();
  const FollowAction action = executor_->start(requested, tracker_->context());
  tracker_->acted(action);
  if (action.kind == FollowActionKind::kObserve) ++observations_;
  if (options_.record && !records_.empty()) records_.back().action = action.kind;
  while (true) {
    step_once(executor_->current());
    executor_->spend();
    if (done() || executor_->decision_due(tracker_->context())) break;
    if (options_.record) records_.back().action = executor_->current().kind;  // the rotation goes on
  }
  return action;
}

std::int64_t follow_step_limit(const PersonTrajectory& trajectory, const FollowSimulationOptions& options) {
  return std::max<std::int64_t>(options.max_steps, trajectory.arrival_step() + options.steps_after_arrival);
}

FollowEpisodeResult run_follow_episode(const CompiledMap& map, const FollowActionSpace& space,
                                       const PersonTrajectory& trajectory, const FollowPolicy& policy,
                                       std::uint64_t seed, FollowSimulationOptions options) {
  options.convert_waits_to_observations = policy.converts_waits_to_observations();
  options.filter = policy.filter_options(options.filter);
  FollowSimulation simulation(map, space, trajectory, seed, options);
  int decisions = 0, overridden = 0;
  while (!simulation.done()) {
    const FollowChoice choice = policy.choose(simulation.context());
    ++decisions;
    overridden += choice.overrides_rule ? 1 : 0;
    simulation.execute(choice.action);
  }
  FollowEpisodeResult result;
  result.met = simulation.met();
  result.robot_path_m = simulation.robot_path_m();
  result.steps = simulation.step();
  result.observations = simulation.observation_count();
  result.metrics = simulation.metrics();
  result.metrics.decisions = decisions;
  result.metrics.overridden_decisions = overridden;
  result.records = simulation.records();
  result.particles = simulation.recorded_particles();
  return result;
}

}  // namespace foresight::follow
