#include "foresight/runtime/follow/follow_simulation.hpp"

#include <cmath>
#include <stdexcept>

#include "foresight/runtime/edge_path.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight {
namespace {

// Stream ids split from the episode seed.
constexpr std::uint64_t kSensorStream = 1;
constexpr std::uint64_t kFilterStream = 2;

GraphParticleFilter make_filter(const CompiledMap& map, const PersonTrajectory& trajectory, std::uint64_t seed,
                                const ParticleFilterOptions& options) {
  if (trajectory.from_destination < 0 || trajectory.from_destination >= static_cast<std::int32_t>(map.destinations.size()) ||
      trajectory.to_destination < 0 || trajectory.to_destination >= static_cast<std::int32_t>(map.destinations.size()) ||
      trajectory.positions.empty())
    throw std::invalid_argument("follow simulation: trajectory '" + trajectory.name +
                                "' needs a start and a final destination of the map and samples");
  return GraphParticleFilter::create(map, trajectory.from_destination, sim::Rng(seed).split(kFilterStream), options);
}

}  // namespace

FollowSimulation::FollowSimulation(const CompiledMap& map, const FollowActionSpace& space,
                                   const PersonTrajectory& trajectory, std::uint64_t seed,
                                   const FollowSimulationOptions& options)
    : map_(&map),
      space_(&space),
      trajectory_(&trajectory),
      options_(options),
      sensor_rng_(sim::Rng(seed).split(kSensorStream)),
      filter_(make_filter(map, trajectory, seed, options.filter)) {
  const NodeId start = map.destinations[static_cast<std::size_t>(trajectory.from_destination)].node;
  destination_node_ = space.robot_proxy(map.destinations[static_cast<std::size_t>(trajectory.to_destination)].node);
  context_.robot_node = space.robot_proxy(start);
  context_.robot_position = map.nodes[context_.robot_node.index()].position;
  context_.last_seen_node = start;
  pose_.x_m = context_.robot_position.x_m;
  pose_.y_m = context_.robot_position.y_m;
  // Facing where the person walks first.
  for (const Point2& p : trajectory.positions) {
    if (distance_m(p, context_.robot_position) > 0.05) {
      pose_.heading_rad = std::atan2(p.y_m - pose_.y_m, p.x_m - pose_.x_m);
      break;
    }
  }
  rotation_steps_ = std::max(1, search::rotation_steps(map));
  if (options_.record) records_.reserve(static_cast<std::size_t>(options_.max_steps) + 1);
  sense(false);
}

void FollowSimulation::sense(bool rotating) {
  const sim::ViewMode mode = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
  const double noise_u = sensor_rng_.uniform01();  // one draw per step, whatever the geometry
  const Point2 person = trajectory_->position_at(context_.step);
  const sim::Detection detection = sim::detect_person(pose_, person, no_obstacles_, *map_, mode, noise_u);
  context_.person_visible = detection == sim::Detection::kSeen;
  context_.person_node = NodeId();
  if (context_.person_visible) {
    context_.person_node = map_->node_at(person.x_m, person.y_m);
    if (context_.person_node.valid()) context_.last_seen_node = context_.person_node;
    filter_.update_detection(person);
  } else {
    view_scratch_ = sim::nodes_in_view(pose_, no_obstacles_, *map_, mode);
    filter_.update_no_detection(view_scratch_, pose_.position());
  }
  context_.prediction = filter_.predict_ahead();
  if (options_.record_particles_at_step == context_.step) {
    recorded_particles_.clear();
    for (const Particle& p : filter_.particles()) recorded_particles_.push_back(filter_.particle_position(p));
  }
  if (options_.record) record(rotating);
}

void FollowSimulation::record(bool rotating) {
  FollowStepRecord r;
  r.step = context_.step;
  r.robot_node = context_.robot_node;
  r.robot = pose_;
  r.person = trajectory_->position_at(context_.step);
  r.person_visible = context_.person_visible;
  r.rotating = rotating;
  r.predicted_node = context_.prediction.node;
  r.predicted_destination_node = context_.prediction.destination_node;
  records_.push_back(r);
}

void FollowSimulation::advance(bool rotating) {
  ++context_.step;
  filter_.predict();
  sense(rotating);
}

void FollowSimulation::face_tracked_person() {
  // A following robot's tracker keeps a person it sees centred in the camera:
  // when the person was seen in this step, the camera stays on them through
  // the next step (they can still be lost behind a wall, out of range or to
  // the detector's false negatives).
  if (!context_.person_visible) return;
  const Point2 next = trajectory_->position_at(context_.step + 1);
  const double dx = next.x_m - pose_.x_m, dy = next.y_m - pose_.y_m;
  if (std::hypot(dx, dy) > 1e-6) pose_.heading_rad = std::atan2(dy, dx);
}

bool FollowSimulation::met() const {
  return context_.robot_node == destination_node_ && context_.step >= trajectory_->arrival_step();
}

FollowAction FollowSimulation::execute(const FollowAction& requested) {
  if (done()) return FollowAction::wait();
  const FollowAction action = options_.convert_waits_to_observations
                                  ? effective_action(requested, context_.previous, context_.person_visible)
                                  : requested;
  if (options_.record && !records_.empty()) records_.back().action = action.kind;
  switch (action.kind) {
    case FollowActionKind::kMove: {
      if (space_->index_of(context_.robot_node, action) < 0)
        throw std::logic_error("follow simulation: node " + std::to_string(action.target.value) +
                               " is not a robot-passable neighbour of node " +
                               std::to_string(context_.robot_node.value));
      const GraphEdge& edge = map_->edges[action.edge.index()];
      robot_path_m_ += edge.length_m;
      const Point2 to = map_->nodes[action.target.index()].position;
      // It arrives facing along the last piece of the edge's path.
      const std::vector<Point2> path = edge_polyline(*map_, action.edge, context_.robot_node);
      const Point2 from = path.size() >= 2 ? path[path.size() - 2] : pose_.position();
      pose_.heading_rad = std::atan2(to.y_m - from.y_m, to.x_m - from.x_m);
      pose_.x_m = to.x_m;
      pose_.y_m = to.y_m;
      context_.robot_node = action.target;
      context_.robot_position = to;
      face_tracked_person();
      advance(false);
      break;
    }
    case FollowActionKind::kWait:
      face_tracked_person();
      advance(false);
      break;
    case FollowActionKind::kObserve:
      ++observations_;
      for (int j = 0; j < rotation_steps_ && !done(); ++j) {
        advance(true);
        if (context_.person_visible) break;
      }
      break;
  }
  context_.previous = action;
  return action;
}

FollowEpisodeResult run_follow_episode(const CompiledMap& map, const FollowActionSpace& space,
                                       const PersonTrajectory& trajectory, const FollowPolicy& policy,
                                       std::uint64_t seed, FollowSimulationOptions options) {
  options.convert_waits_to_observations = policy.converts_waits_to_observations();
  FollowSimulation simulation(map, space, trajectory, seed, options);
  while (!simulation.done()) simulation.execute(policy.decide(simulation.context()));
  FollowEpisodeResult result;
  result.met = simulation.met();
  result.robot_path_m = simulation.robot_path_m();
  result.steps = simulation.step();
  result.observations = simulation.observation_count();
  result.records = simulation.records();
  result.particles = simulation.recorded_particles();
  return result;
}

}  // namespace foresight
