#pragma once
// One simulated team search: K robots driven by a TeamSession in the world
// of episode `episode_seed` (the person walk, obstacles and sensor noise of
// search_episode.hpp's episodes, so one-robot and team runs of a seed meet
// the same person). Each step every robot does what its decision says
// (drive_toward speed x dt, or a 360° observation), reports its pose, view
// and detection, and the search ends at the first detection by any robot or
// at max_time_s.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/team_session.hpp"
#include "foresight/runtime/sim/world.hpp"

namespace foresight::search {

// The robots' starts: robot 0 at episode_robot_start(map, episode_seed)
// (where a one-robot episode of the seed starts), robot r > 0 at
// episode_robot_start(map, sim::episode_seed(episode_seed, r)).
std::vector<sim::RobotPose> team_robot_starts(const CompiledMap& map, std::uint64_t episode_seed, int robots,
                                              RobotStart how = RobotStart::kNode);

struct TeamEpisodeResult {
  bool found = false;
  double search_time_s = 0.0;  // until detection (max_time_s when not found)
  std::int64_t steps = 0;
  int found_by = -1;                 // the robot that saw the person first (-1: not found)
  std::vector<double> robot_path_m;  // metres driven, per robot
  bool switched_to_greedy = false;   // any robot handed over to greedy
};

// What happened at every step, for pictures and debugging (step 0: the first look).
struct TeamEpisodeStep {
  double time_s = 0.0;
  std::vector<Point2> robots;
  std::vector<double> robot_headings_rad;  // world frame, counter-clockwise from +x
  std::vector<NodeId> goals;               // each robot's current search location
  Point2 person;
  Belief belief;  // the session's belief() after this step
};

// Throws std::invalid_argument for robots < 1, a map without adjacency or
// visibility, or a non-finite / negative max_time_s.
TeamEpisodeResult run_team_episode(const CompiledMap& map, const PersonHmm& hmm, TeamMethod method,
                                   SelectorKind selector, int robots, std::uint64_t episode_seed,
                                   const EpisodeOptions& options = {}, std::vector<TeamEpisodeStep>* trace = nullptr);

}  // namespace foresight::search
