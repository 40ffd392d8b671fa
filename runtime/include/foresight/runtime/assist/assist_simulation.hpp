#pragma once
// One simulated assist run (docs/assist.md, "Simulation"): a person who keeps
// walking between destinations with waits (sim::PersonWalker, as in
// finding), dynamic obstacles and false negatives (sim::World), and a robot
// driven by an AssistSession through the robot-side API.
//
// Every random stream comes from the episode seed only (the World's person,
// obstacles and sensor noise, the robot's start, the filter's seed), never
// from the method or the thread, so the three methods of a paired
// comparison meet the same person.
//
// Per step (dt = step_seconds(map.parameters)): the camera senses (all round
// while the last decision was kObserve, else the cone; walls, obstacles,
// range and the false-negative model), the session decides, the robot moves
// speed * dt metres along the decision's path, and the world steps. A
// following robot keeps the person it saw this step in the middle of the
// camera (the heading turns toward them after a move or a wait).
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/runtime/assist/assist_session.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/core/robot_pose.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

namespace foresight::assist {

struct AssistEpisodeOptions {
  double duration_s = 1200.0;  // 20 simulated minutes
  // An arrival counts as met when within met_within_s the robot stands
  // within met_radius_m of the person with a free line of sight.
  double met_radius_m = 2.0;
  double met_within_s = 30.0;
  bool record = false;  // keep one AssistStepRecord per step and the hand-off snapshots
  // The nodes the robot reports as seen (Observation::observed_nodes): the
  // compiled view set of the robot's node also checked by grid line of sight
  // from the robot's actual position, as the camera that detects the person
  // sees (default); false reports the compiled set unchecked, which can
  // claim a room seen through a door that the camera, a little off the
  // node, does not see (the earlier runs, kept for reproduction).
  bool report_line_of_sight = true;
};

struct AssistStepRecord {
  double time_s = 0.0;
  RobotPose robot;
  Point2 person;
  SessionMode mode = SessionMode::kSearching;
  DecisionKind kind = DecisionKind::kWait;
  bool person_visible = false;
  bool person_waiting = false;
};

// The belief at a change of mode (recorded runs): search -> follow, the
// filter's node weights just after the hand-off; follow -> re-find, the
// search belief it starts from.
struct AssistSnapshot {
  double time_s = 0.0;
  SessionMode to = SessionMode::kFollowing;
  std::vector<double> node_weight;
  RobotPose robot;
  Point2 person;
};

struct AssistEpisodeResult {
  std::int64_t steps = 0;
  std::int64_t visible_steps = 0;  // steps with the person detected
  bool found = false;
  double first_found_s = 0.0;  // duration_s when never found
  int losses = 0;              // follow -> re-find changes
  // Per loss: seconds from the loss to the next detection; a loss still open
  // at the end counts until the end (and in censored_refinds).
  std::vector<double> refind_s;
  int censored_refinds = 0;
  int arrivals = 0;  // arrivals at a destination with the met window inside the run
  int met_arrivals = 0;
  std::vector<ModeChange> changes;
  std::vector<AssistStepRecord> records;  // when options.record
  std::vector<AssistSnapshot> snapshots;  // when options.record
};

// A copy of `map` whose person keeps visiting destinations for the whole run
// (person.human.visits set to a count no run reaches).
CompiledMap keep_visiting(CompiledMap map);

// One run. `map` should come from keep_visiting(); `hmm` is
// PersonHmm::build(map, map.person); the tables are shared read only (runs
// on several threads may share them). std::invalid_argument for tables that
// do not fit the map or bad options.
AssistEpisodeResult run_assist_episode(const CompiledMap& map, const search::PersonHmm& hmm,
                                       std::shared_ptr<const QTableFile> tables, const AssistSessionOptions& options,
                                       std::uint64_t episode_seed, const AssistEpisodeOptions& episode = {});

}  // namespace foresight::assist
