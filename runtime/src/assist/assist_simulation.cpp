// A simulated assist run: the World of finding, an AssistSession as the robot.
#include "foresight/runtime/assist/assist_simulation.hpp"

#include <cmath>
#include <stdexcept>

#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/sim/world.hpp"

namespace foresight::assist {
namespace {

constexpr int kUnlimitedVisits = 1 << 30;

}  // namespace

CompiledMap keep_visiting(CompiledMap map) {
  map.person.human.visits = kUnlimitedVisits;
  return map;
}

AssistEpisodeResult run_assist_episode(const CompiledMap& map, const search::PersonHmm& hmm,
                                       std::shared_ptr<const QTableFile> tables, const AssistSessionOptions& options,
                                       std::uint64_t episode_seed, const AssistEpisodeOptions& episode) {
  if (!(std::isfinite(episode.duration_s) && episode.duration_s > 0.0)) {
    throw std::invalid_argument("assist episode: duration_s must be > 0");
  }
  if (!(episode.met_radius_m > 0.0) || !(episode.met_within_s >= 0.0)) {
    throw std::invalid_argument("assist episode: met_radius_m must be > 0 and met_within_s >= 0");
  }
  AssistSessionOptions session_options = options;
  session_options.follow.seed = sim::Rng(episode_seed).split(7).seed();  // the filter's streams: the seed's own
  AssistSession session = AssistSession::create(map, std::move(tables), hmm, session_options);
  sim::World world(map, map.person, episode_seed, search::episode_world_options(map, hmm, episode_seed));
  RobotPose pose = search::episode_robot_start(map, episode_seed);
  const double dt = world.dt_s();
  const double speed = map.parameters.robot.speed_mps;
  const auto steps = static_cast<std::int64_t>(std::floor(episode.duration_s / dt + 1e-9));

  AssistEpisodeResult r;
  r.first_found_s = episode.duration_s;
  bool rotating = false;
  bool was_waiting = world.person().waiting();
  double open_loss_s = -1.0;      // the open loss's time, or < 0
  std::vector<double> arrival_s;  // arrivals waiting for their met window
  std::vector<char> arrival_met;
  std::size_t changes_seen = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    const sim::ViewMode view = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
    Observation o;
    o.pose = pose;
    o.elapsed_s = t;
    o.rotated_last_step = rotating;
    const Point2 person = world.person().position();
    if (world.sees_person(pose, view)) o.person = person;
    o.observed_nodes = world.nodes_in_view(pose, view, sim::NodesInViewOptions{episode.report_line_of_sight});
    const Decision d = session.step(o);

    // Metrics of this step.
    ++r.steps;
    if (o.person) {
      ++r.visible_steps;
      if (!r.found) {
        r.found = true;
        r.first_found_s = t;
      }
      if (open_loss_s >= 0.0) {
        r.refind_s.push_back(t - open_loss_s);
        open_loss_s = -1.0;
      }
    }
    const std::vector<ModeChange>& changes = session.mode_changes();
    for (; changes_seen < changes.size(); ++changes_seen) {
      const ModeChange& c = changes[changes_seen];
      r.changes.push_back(c);
      if (c.from == SessionMode::kFollowing && c.to == SessionMode::kRefinding) {
        ++r.losses;
        open_loss_s = c.time_s;
      }
      if (episode.record) {
        AssistSnapshot snap;
        snap.time_s = c.time_s;
        snap.to = c.to;
        snap.robot = pose;
        snap.person = person;
        if (const follow::GraphParticleFilter* f = session.filter()) {
          snap.node_weight = f->node_histogram();
        } else if (const search::Belief* b = session.search_belief()) {
          snap.node_weight.assign(b->data(), b->data() + b->size());
        }
        r.snapshots.push_back(std::move(snap));
      }
    }
    const bool near = distance_m(pose.position(), person) <= episode.met_radius_m &&
                      grid_line_of_sight(map.grid, pose.position(), person);
    for (std::size_t a = 0; a < arrival_s.size(); ++a) {
      if (near && t <= arrival_s[a] + episode.met_within_s + 1e-9) arrival_met[a] = 1;
    }
    if (episode.record) {
      r.records.push_back({t, pose, person, d.mode, d.kind, o.person.has_value(), world.person().waiting()});
    }

    // Act, then the world moves on.
    rotating = d.kind == DecisionKind::kObserve;
    if (d.kind == DecisionKind::kMove) pose = search::drive_toward(pose, d, speed * dt);
    world.step();
    if (o.person && d.mode == SessionMode::kFollowing && d.kind != DecisionKind::kObserve) {
      const Point2 next = world.person().position();
      const double dx = next.x_m - pose.x_m, dy = next.y_m - pose.y_m;
      if (std::hypot(dx, dy) > 1e-6) pose.heading_rad = std::atan2(dy, dx);
    }
    const bool waiting = world.person().waiting();
    if (waiting && !was_waiting) {
      arrival_s.push_back(world.time_s());
      arrival_met.push_back(0);
    }
    was_waiting = waiting;
  }
  if (open_loss_s >= 0.0) {
    r.refind_s.push_back(static_cast<double>(steps) * dt - open_loss_s);
    ++r.censored_refinds;
  }
  const double end_s = static_cast<double>(steps) * dt;
  for (std::size_t a = 0; a < arrival_s.size(); ++a) {
    if (arrival_s[a] + episode.met_within_s > end_s + 1e-9) continue;  // window not inside the run
    ++r.arrivals;
    r.met_arrivals += arrival_met[a];
  }
  return r;
}

}  // namespace foresight::assist
