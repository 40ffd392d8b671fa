// One simulated search (dissertation 6.5.1); the rules are written down in
// docs/finding.md ("Episode rules"). The belief, the plan bookkeeping, the
// greedy hand-over and the motion model are shared with SearchSession
// (search_executor.hpp).
#include "foresight/runtime/search/search_episode.hpp"

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/math.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "search/search_executor.hpp"

namespace foresight::search {
namespace {

using detail::PlanExecutor;

// Stream of the episode seed the robot's start is drawn from; the world uses
// streams 1-3 (person, obstacles, sensor) of the same seed.
constexpr std::uint64_t kRobotStartStream = 0x524f424f54ull;  // "ROBOT"

void check_adjacency(const CompiledMap& map, const char* where) {
  if (map.node_count() == 0) throw std::invalid_argument(std::string(where) + ": the map has no graph nodes");
  if (map.adjacency.size() != map.node_count()) {
    throw std::invalid_argument(std::string(where) +
                                ": the map has no adjacency lists (load_artifact builds them; hand-built maps "
                                "call rebuild_adjacency())");
  }
}

constexpr int kMaxCellDraws = 100000;

sim::RobotPose pose_at_node(const CompiledMap& map, NodeId start) {
  const Point2 p = map.nodes[start.index()].position;
  sim::RobotPose pose{p.x_m, p.y_m, 0.0};
  for (const Neighbor& nb : map.adjacency[start.index()]) {
    if (!map.edges[nb.edge.index()].robot_passable) continue;
    const Point2 q = map.nodes[nb.node.index()].position;
    if (q.x_m == p.x_m && q.y_m == p.y_m) continue;
    pose.heading_rad = std::atan2(q.y_m - p.y_m, q.x_m - p.x_m);
    break;
  }
  return pose;
}

}  // namespace

sim::RobotPose episode_robot_start(const CompiledMap& map, std::uint64_t episode_seed, RobotStart how) {
  check_adjacency(map, "episode_robot_start");
  const std::vector<NodeId> component = largest_robot_component(map);
  sim::Rng rng = sim::Rng(episode_seed).split(kRobotStartStream);
  if (how == RobotStart::kPosition) {
    const OccupancyGrid& grid = map.grid;
    const std::int64_t cells = static_cast<std::int64_t>(grid.width_cells) * grid.height_cells;
    std::vector<bool> in_component(map.node_count(), false);
    for (const NodeId n : component) in_component[n.index()] = true;
    // A hand-built map without a full cell table has no cell to draw.
    const bool drawable = cells > 0 && cells == static_cast<std::int64_t>(map.cell_node_count());
    for (int draw = 0; drawable && draw < kMaxCellDraws; ++draw) {
      const std::int64_t cell = rng.uniform_int(0, cells - 1);
      const int x = static_cast<int>(cell % grid.width_cells), y = static_cast<int>(cell / grid.width_cells);
      if (!grid.is_free(x, y)) continue;
      const std::int32_t node = map.cell_node(static_cast<std::size_t>(cell));
      if (node < 0 || !in_component[static_cast<std::size_t>(node)]) continue;
      const Point2 p = map.nodes[static_cast<std::size_t>(node)].position;
      const double heading = wrap_angle_rad(rng.uniform(-kPi, kPi));
      return sim::RobotPose{p.x_m, p.y_m, heading};
    }
  }
  const NodeId start =
      component[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(component.size()) - 1))];
  return pose_at_node(map, start);
}

sim::WorldOptions episode_world_options(const CompiledMap& map, const PersonHmm& hmm, std::uint64_t episode_seed,
                                        RobotStart robot_start) {
  sim::WorldOptions options;
  const Belief& occupation = hmm.occupation_likelihood();
  options.person.node_likelihood.assign(occupation.data(), occupation.data() + occupation.size());
  options.robot_start = episode_robot_start(map, episode_seed, robot_start);
  options.robot_start_view = sim::ViewMode::kCone;
  options.dynamic_obstacles = true;
  return options;
}

EpisodeResult run_search_episode(const CompiledMap& map, const PersonHmm& hmm, SelectorKind kind,
                                 std::uint64_t episode_seed, const EpisodeOptions& options,
                                 std::vector<EpisodeStep>* trace) {
  check_adjacency(map, "run_search_episode");
  if (hmm.node_count() != map.node_count()) {
    throw std::invalid_argument("run_search_episode: the HMM has " + std::to_string(hmm.node_count()) +
                                " states but the map " + std::to_string(map.node_count()) + " nodes");
  }
  if (!(options.max_time_s >= 0.0) || !std::isfinite(options.max_time_s)) {
    throw std::invalid_argument("run_search_episode: max_time_s must be finite and >= 0");
  }
  if (std::isnan(options.switch_to_greedy_after_s)) {
    throw std::invalid_argument("run_search_episode: switch_to_greedy_after_s is NaN");
  }

  const double dt = step_seconds(map.parameters);
  const double step_m = map.parameters.robot.speed_mps * dt;
  const int rotate_steps = rotation_steps(map);
  sim::WorldOptions world_options = episode_world_options(map, hmm, episode_seed, options.robot_start);
  world_options.person.replay = options.replay;
  sim::World world(map, map.person, episode_seed, world_options);
  sim::RobotPose pose = *world_options.robot_start;
  const NodeId start_node = detail::robot_node_at(map, pose.position(), NodeId());

  detail::BeliefTracker tracker(hmm);
  detail::PlanSource source(kind, options.switch_to_greedy_after_s, options.selector);
  PlanExecutor executor;
  bool have_plan = false;
  EpisodeResult result;
  result.replay_start_walk = world.person().replay_start_walk();
  if (trace) trace->clear();

  auto record = [&](double heading_rad, bool rotating) {
    if (!trace) return;
    EpisodeStep s;
    s.time_s = world.time_s();
    s.robot = pose.position();
    s.robot_heading_rad = heading_rad;
    s.person = world.person().position();
    s.rotating = rotating;
    s.goal = have_plan ? executor.goal() : NodeId();
    s.belief = tracker.belief();
    trace->push_back(std::move(s));
  };
  auto finish = [&](bool found) {
    result.found = found;
    result.steps = world.step_count();
    result.search_time_s = found ? world.time_s() : options.max_time_s;
    result.switched_to_greedy = source.switched_to_greedy();
    return result;
  };

  // Step 0: the robot's first look, before anything moves.
  if (world.detect_person(pose, sim::ViewMode::kCone) == sim::Detection::kSeen) {
    record(pose.heading_rad, false);
    return finish(true);
  }
  tracker.observe_negative(hmm, world.nodes_in_view(pose, sim::ViewMode::kCone), pose.position());
  record(pose.heading_rad, false);

  const auto max_steps = static_cast<std::int64_t>(std::floor(options.max_time_s / dt + 1e-9));
  for (std::int64_t step = 1; step <= max_steps; ++step) {
    if (!have_plan || executor.done()) {
      const NodeId from = detail::robot_node_at(map, pose.position(), have_plan ? executor.last_reached() : start_node);
      const auto t0 = std::chrono::steady_clock::now();
      SearchPlan plan = source.select(map, hmm, tracker.belief(), from, world.time_s());
      result.decision_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++result.decisions;
      executor = PlanExecutor(std::move(plan), rotate_steps);
      have_plan = true;
    }
    world.step();

    sim::ViewMode mode = sim::ViewMode::kCone;
    double shown_heading = pose.heading_rad;
    switch (executor.action()) {
      case PlanExecutor::Action::kRotate: {
        mode = sim::ViewMode::kFullRotation;
        const int done_steps = rotate_steps - executor.rotation_steps_left() + 1;
        shown_heading = wrap_angle_rad(pose.heading_rad + kTwoPi * done_steps / rotate_steps);
        executor.spend_step();
        break;
      }
      case PlanExecutor::Action::kWait:
        executor.spend_step();
        break;
      case PlanExecutor::Action::kDrive: {
        const detail::RoutePath way =
            detail::route_path(map, executor.plan(), executor.reached_index(), executor.stop_index(), pose.position());
        const std::vector<Point2> ahead(way.points.begin() + 1, way.points.end());
        double driven_m = 0.0;
        detail::drive_along(pose, ahead, ahead.size() - 1, step_m, &driven_m);
        for (double arc_m : way.node_arc_m) {
          if (arc_m <= driven_m + 1e-9) executor.arrive();
        }
        executor.spend_drive_step();
        result.robot_path_m += driven_m;
        shown_heading = pose.heading_rad;
        break;
      }
      case PlanExecutor::Action::kDone:
        break;  // a fresh plan always has an action; nothing to do
    }

    if (world.detect_person(pose, mode) == sim::Detection::kSeen) {
      record(shown_heading, mode == sim::ViewMode::kFullRotation);
      return finish(true);
    }
    tracker.predict(hmm, 1);
    tracker.observe_negative(hmm, world.nodes_in_view(pose, mode), pose.position());
    record(shown_heading, mode == sim::ViewMode::kFullRotation);
  }
  return finish(false);
}

}  // namespace foresight::search
