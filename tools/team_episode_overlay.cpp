#include "team_episode_overlay.hpp"

#include "cli_common.hpp"
#include "foresight/render/text.hpp"

namespace foresight::cli {

BeliefOverlay team_episode_overlay(const CompiledMap& map, const TeamEpisodeFile& e, std::optional<long long> step) {
  using render::fixed;
  const auto last = static_cast<long long>(e.steps.size()) - 1;
  const long long shown = step.value_or(last);
  if (shown > last) {
    throw UsageError("--episode-step: " + std::to_string(shown) + " is past the episode's last step (" +
                     std::to_string(last) + ")");
  }
  const search::TeamEpisodeStep& at = e.steps[static_cast<std::size_t>(shown)];
  BeliefOverlay o;
  o.node_values.assign(at.belief.data(), at.belief.data() + at.belief.size());
  o.value_label = "shared belief at step " + std::to_string(shown);
  if (e.method == "independent") o.value_label = "robot 0's own belief at step " + std::to_string(shown);
  o.person = at.person;
  o.robot = at.robots.front();
  const auto robots = static_cast<std::size_t>(e.robots);
  o.team.resize(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    render::TeamRobotTrack& t = o.team[r];
    double driven_m = 0.0;
    for (long long i = 0; i <= shown; ++i) {
      const Point2 p = e.steps[static_cast<std::size_t>(i)].robots[r];
      if (!t.path.empty()) driven_m += distance_m(t.path.back(), p);
      t.path.push_back(p);
    }
    t.heading_rad = at.robot_headings_rad[r];
    t.goal = at.goals[r];
    t.label = "robot " + std::to_string(r) + ": path " + fixed(driven_m, 1) + " m, ring: its search location" +
              (e.found_by == static_cast<int>(r) && shown == last ? " (found the person)" : "");
  }
  o.subtitle = e.method + " team of " + std::to_string(e.robots) + " (" + e.selector + ") \u00b7 seed " +
               std::to_string(e.seed) + " run " + std::to_string(e.run) + " \u00b7 step " + std::to_string(shown) +
               " (" + fixed(at.time_s, 1) + " s)" +
               (e.found && shown == last ? ", person found by robot " + std::to_string(e.found_by) : "");
  return o;
}

}  // namespace foresight::cli
