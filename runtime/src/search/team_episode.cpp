// The team's simulator loop: the robots do what the TeamSession says, the
// world reports what each of them sees (docs/team-search.md).
#include "foresight/runtime/search/team_episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::search {

std::vector<sim::RobotPose> team_robot_starts(const CompiledMap& map, std::uint64_t episode_seed, int robots,
                                              RobotStart how) {
  std::vector<sim::RobotPose> starts;
  for (int r = 0; r < robots; ++r) {
    const std::uint64_t seed = r == 0 ? episode_seed : sim::episode_seed(episode_seed, static_cast<std::uint64_t>(r));
    starts.push_back(episode_robot_start(map, seed, how));
  }
  return starts;
}

TeamEpisodeResult run_team_episode(const CompiledMap& map, const PersonHmm& hmm, TeamMethod method,
                                   SelectorKind selector, int robots, std::uint64_t episode_seed,
                                   const EpisodeOptions& options, std::vector<TeamEpisodeStep>* trace) {
  if (robots < 1) throw std::invalid_argument("run_team_episode: robots must be >= 1, not " + std::to_string(robots));
  if (!(options.max_time_s >= 0.0) || !std::isfinite(options.max_time_s)) {
    throw std::invalid_argument("run_team_episode: max_time_s must be finite and >= 0");
  }
  TeamSessionOptions session_options;
  session_options.method = method;
  session_options.selector = selector;
  session_options.selector_options = options.selector;
  session_options.switch_to_greedy_after_s = options.switch_to_greedy_after_s;
  session_options.arrival_tolerance_m = 1e-6;  // the simulated robots stop exactly on nodes
  session_options.robots = robots;
  TeamSession session = [&] {
    try {
      return TeamSession::create(map, hmm, session_options);
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("run_team_episode: ") + e.what());
    }
  }();

  sim::WorldOptions world_options = episode_world_options(map, hmm, episode_seed, options.robot_start);
  world_options.person.replay = options.replay;
  sim::World world(map, map.person, episode_seed, world_options);
  std::vector<sim::RobotPose> poses = team_robot_starts(map, episode_seed, robots, options.robot_start);
  const double step_m = map.parameters.robot.speed_mps * session.step_seconds();
  const auto max_steps = static_cast<std::int64_t>(std::floor(options.max_time_s / session.step_seconds() + 1e-9));
  const auto k = static_cast<std::size_t>(robots);

  TeamEpisodeResult result;
  result.robot_path_m.assign(k, 0.0);
  std::vector<Decision> decisions(k);
  std::vector<Observation> observations(k);
  for (std::int64_t step = 0;; ++step) {
    if (step > 0) {
      world.step();
      for (std::size_t r = 0; r < k; ++r) {
        const sim::RobotPose before = poses[r];
        poses[r] = drive_toward(poses[r], decisions[r], step_m);
        result.robot_path_m[r] += std::hypot(poses[r].x_m - before.x_m, poses[r].y_m - before.y_m);
      }
    }
    for (std::size_t r = 0; r < k; ++r) {
      const bool rotating = step > 0 && decisions[r].rotating();
      const sim::ViewMode mode = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
      Observation& o = observations[r];
      o.pose = poses[r];
      o.elapsed_s = world.time_s();
      o.rotated_last_step = rotating;
      o.person.reset();
      if (world.detect_person(poses[r], mode) == sim::Detection::kSeen) {
        o.person = world.person().position();
        if (result.found_by < 0) result.found_by = static_cast<int>(r);
      }
      o.observed_nodes = world.nodes_in_view(poses[r], mode);
    }
    decisions = session.step(observations);
    if (trace) {
      TeamEpisodeStep s;
      s.time_s = world.time_s();
      for (std::size_t r = 0; r < k; ++r) {
        s.robots.push_back(poses[r].position());
        s.robot_headings_rad.push_back(poses[r].heading_rad);
        s.goals.push_back(decisions[r].target_node);
      }
      s.person = world.person().position();
      s.belief = session.belief();
      trace->push_back(std::move(s));
    }
    for (const Decision& d : decisions) result.switched_to_greedy = result.switched_to_greedy || d.switched_to_greedy;
    if (result.found_by >= 0 || step >= max_steps) {
      result.found = result.found_by >= 0;
      result.steps = step;
      result.search_time_s = result.found ? world.time_s() : options.max_time_s;
      return result;
    }
  }
}

}  // namespace foresight::search
