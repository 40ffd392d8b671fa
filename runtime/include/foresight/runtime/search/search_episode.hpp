#pragma once
// One simulated search (6.5.1): the world simulator moves the person and the
// obstacles; the robot follows a selector's plans, drives each chosen route
// to its end without re-planning, observes with its FOV while driving (HMM
// negative updates, Eq. 33, on the nodes in view), rotates 360° where the
// plan says (ceil(rotate_s / dt) steps), and selects again. After
// `switch_to_greedy_after_s` any method hands over to greedy (Table 4). The
// search ends when the person is detected, or at `max_time_s` (not found).
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"
#include "foresight/runtime/sim/world.hpp"

namespace foresight::search {

// How an episode's robot start is drawn (episode_robot_start).
enum class RobotStart {
  kNode,      // a node of the graph, uniformly
  kPosition,  // a free cell of the map, uniformly, then its node: the same place on any graph of the map
};

struct EpisodeOptions {
  double switch_to_greedy_after_s = 1e9;  // per environment, from the calibration command
  double max_time_s = 3600.0;
  SelectorOptions selector;
  // When set, the person replays these recorded walks (sim::PersonWalker,
  // "Replay") instead of walking the map's person model; the HMM still uses
  // the model. Picked and shifted in time by the episode seed.
  std::shared_ptr<const sim::RecordedWalks> replay;
  // kPosition when two scenarios with different graphs on one map are
  // compared episode by episode (find-bench --against): a node index means
  // another place on another graph, a cell the same place.
  RobotStart robot_start = RobotStart::kNode;
};

struct EpisodeResult {
  bool found = false;
  double search_time_s = 0.0;  // until detection (max_time_s when not found)
  bool switched_to_greedy = false;
  std::int64_t steps = 0;
  double robot_path_m = 0.0;
  // The selections made and the wall time they took (steady clock): machine
  // dependent, so reported only when asked (find-bench --time-decisions).
  std::int64_t decisions = 0;
  double decision_s = 0.0;
  // With a replay: the recorded walk the person started on (the cluster of
  // find-bench --against's clustered test); -1 otherwise.
  std::int32_t replay_start_walk = -1;
};

// What happened at every step, for pictures (render --belief) and debugging.
// Step 0 is the start (the robot's first look, before anything moves); step
// k > 0 the state after the k-th step. On the step that finds the person the
// belief is the one before that step (no update is made).
struct EpisodeStep {
  double time_s = 0.0;
  Point2 robot;
  double robot_heading_rad = 0.0;
  Point2 person;
  bool rotating = false;
  NodeId goal;
  Belief belief;  // after this step's update
};

// The robot's start of episode `episode_seed`, from its own stream of the seed:
// * kNode: a node drawn uniformly among the nodes of the largest component
//   of robot-passable edges, heading along its first robot-passable edge
//   (0 rad for an isolated node);
// * kPosition: a cell drawn uniformly from the grid until it is free and its
//   node (the cell -> node table) lies in that component; the robot stands
//   at that node, heading drawn uniformly in (-pi, pi]. The cell and the
//   heading depend on the grid and the seed only, so scenarios whose graphs
//   differ start the robot at the same place. After 100000 draws without
//   such a cell (a map almost without free space), as kNode.
// Depends on the map and the seed only. Throws std::invalid_argument for a
// map without nodes or without adjacency lists.
sim::RobotPose episode_robot_start(const CompiledMap& map, std::uint64_t episode_seed,
                                   RobotStart how = RobotStart::kNode);

// The world of episode `episode_seed`: the person starts from the HMM's
// occupation likelihood, outside the robot's initial view (its fov cone at
// episode_robot_start), dynamic obstacles on. Nothing here depends on the
// method, so every method meets the same person, obstacles and sensor noise.
sim::WorldOptions episode_world_options(const CompiledMap& map, const PersonHmm& hmm, std::uint64_t episode_seed,
                                        RobotStart robot_start = RobotStart::kNode);

// Same `episode_seed` => same person trajectory, obstacles and sensor noise
// for every method (paired evaluation). Thread-safe for distinct calls.
EpisodeResult run_search_episode(const CompiledMap& map, const PersonHmm& hmm, SelectorKind kind,
                                 std::uint64_t episode_seed, const EpisodeOptions& options = {},
                                 std::vector<EpisodeStep>* trace = nullptr);

}  // namespace foresight::search
