#pragma once
// One simulated following episode (dissertation 5.5): the person walks a
// recorded trajectory, the robot acts on the graph, senses with its camera and
// keeps a particle filter of the person. Shared by SARSA(λ) training
// (planning/follow_training.hpp), the benchmark and the episode picture, so
// every method meets the same simulation.
//
// Clock: one step lasts dt = step_seconds(map.parameters). A move (one edge)
// and a wait take one step; an observation takes ceil(robot.rotate_s / dt)
// steps with an all-round view and ends early in the step the person is seen.
// In every step: the person advances one sample, the filter predicts, the
// camera senses (cone while driving or waiting, all round while rotating;
// range, walls and the linear false-negative model, one uniform draw per step
// from the sensor stream), the filter updates with the detection or with the
// nodes in view, and the context's prediction is refreshed
// (predict_ahead(i)).
//
// Heading: a move turns the robot along the edge; when the person was seen
// in the step a move or a wait starts from, the camera stays on them through
// that step (a tracker keeps a visible person centred; walls, range and
// false negatives can still lose them); rotations leave the heading.
// The robot starts at the person's start destination, facing where they walk
// first, and the person is detected there at step 0. It meets the person when
// it stands on the final destination's node (its robot proxy) while the
// person is there (from arrival_step() on). Same seed and same actions give
// the same episode: the sensor noise of step k and the filter's streams come
// from the seed only.
#include <cstdint>
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"
#include "foresight/runtime/follow/person_trajectory.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::follow {

struct FollowSimulationOptions {
  ParticleFilterOptions filter;  // particle_count, prediction_steps (i = 3), ...
  // The map's filter tables, shared by the episodes of one run (built per
  // episode when null; ParticleFilterModel::build of the same map).
  std::shared_ptr<const ParticleFilterModel> filter_model;
  // The episode ends unmet after max(max_steps, arrival + steps_after_arrival)
  // steps (arrival: the trajectory's last sample): 100 steps on the shipped
  // floors, whose walks all arrive within 60 steps, and time to get there on
  // a floor whose walks are longer.
  int max_steps = 100;
  int steps_after_arrival = 40;
  bool convert_waits_to_observations = true;
  bool record = false;                // keep one FollowStepRecord per step
  int record_particles_at_step = -1;  // also keep the particles' positions at this step
};

// What users of following benchmarks measure, per run (docs/following.md).
struct FollowRunMetrics {
  int sensed_steps = 0;          // steps 0 .. the last one
  int visible_steps = 0;         // steps with the person detected
  int longest_unseen_steps = 0;  // longest run of steps without a detection
  int reacquisitions = 0;        // unseen runs that ended with a detection
  int reacquire_steps = 0;       // their steps, summed
  double distance_sum_m = 0.0;   // robot-person distance, summed over the steps
  // Longest run of steps standing still with the person unseen and the
  // prediction unchanged (FollowContext::still_unseen_steps).
  int longest_still_unseen_steps = 0;
  // Policy decisions (run_follow_episode), and those in which learned values
  // changed the rule's choice (FollowPolicy::choose).
  int decisions = 0;
  int overridden_decisions = 0;
};

struct FollowStepRecord {
  std::int64_t step = 0;
  NodeId robot_node;
  sim::RobotPose robot;
  Point2 person;
  bool person_visible = false;
  bool rotating = false;
  NodeId predicted_node;
  NodeId predicted_destination_node;
  FollowActionKind action = FollowActionKind::kWait;  // executed from this step on
};

namespace detail {
class FollowTracker;
class FollowExecutor;
}  // namespace detail

class FollowSimulation {
 public:
  // `map`, `space` and `trajectory` must outlive the simulation. Throws
  // std::invalid_argument for a trajectory without a start/final destination.
  FollowSimulation(const CompiledMap& map, const FollowActionSpace& space, const PersonTrajectory& trajectory,
                   std::uint64_t seed, const FollowSimulationOptions& options = {});
  // The simulation keeps a pointer to the trajectory: no temporaries.
  FollowSimulation(const CompiledMap&, const FollowActionSpace&, PersonTrajectory&&, std::uint64_t,
                   const FollowSimulationOptions& = {}) = delete;
  FollowSimulation(FollowSimulation&&) noexcept;
  FollowSimulation& operator=(FollowSimulation&&) noexcept;
  ~FollowSimulation();

  const FollowContext& context() const;
  // Executes `requested` (through effective_action() when the options say
  // so) until the next decision is due: one step for a move or a wait, the
  // observation's steps (fewer when the person comes into view). Returns the
  // action executed. No-op once done().
  FollowAction execute(const FollowAction& requested);

  bool met() const;
  bool done() const { return met() || context().step >= step_limit_; }
  // The step the episode ends at unmet (see FollowSimulationOptions::max_steps).
  std::int64_t step_limit() const { return step_limit_; }
  double robot_path_m() const { return robot_path_m_; }
  std::int64_t step() const { return context().step; }
  int observation_count() const { return observations_; }
  NodeId destination_node() const { return destination_node_; }
  const PersonTrajectory& trajectory() const { return *trajectory_; }
  const GraphParticleFilter& filter() const;
  const sim::RobotPose& robot_pose() const { return pose_; }
  const std::vector<FollowStepRecord>& records() const { return records_; }
  const std::vector<Point2>& recorded_particles() const { return recorded_particles_; }
  const FollowRunMetrics& metrics() const { return metrics_; }

 private:
  void step_once(const FollowAction& action);
  void sense(bool rotating);
  void record(bool rotating);
  void face_tracked_person();

  const CompiledMap* map_;
  const FollowActionSpace* space_;
  const PersonTrajectory* trajectory_;
  FollowSimulationOptions options_;
  sim::Rng sensor_rng_;
  std::unique_ptr<detail::FollowTracker> tracker_;
  std::unique_ptr<detail::FollowExecutor> executor_;
  FollowRunMetrics metrics_;
  sim::RobotPose pose_;
  NodeId robot_node_;
  NodeId destination_node_;
  std::int64_t step_limit_ = 0;
  double robot_path_m_ = 0.0;
  int observations_ = 0;
  std::vector<NodeId> view_scratch_;
  std::vector<NodeId> no_nodes_;
  std::vector<sim::Disc> no_obstacles_;  // section 5.5 has no dynamic obstacles
  std::vector<FollowStepRecord> records_;
  std::vector<Point2> recorded_particles_;
};

struct FollowEpisodeResult {
  bool met = false;
  double robot_path_m = 0.0;
  std::int64_t steps = 0;
  int observations = 0;
  FollowRunMetrics metrics;
  std::vector<FollowStepRecord> records;  // when options.record
  std::vector<Point2> particles;          // when options.record_particles_at_step >= 0
};

class FollowPolicy;
// The step an episode on `trajectory` ends at unmet.
std::int64_t follow_step_limit(const PersonTrajectory& trajectory, const FollowSimulationOptions& options);

// Runs `policy` until met or the step limit. The policy's
// converts_waits_to_observations() overrides the option of the same name.
FollowEpisodeResult run_follow_episode(const CompiledMap& map, const FollowActionSpace& space,
                                       const PersonTrajectory& trajectory, const FollowPolicy& policy,
                                       std::uint64_t seed, FollowSimulationOptions options = {});

}  // namespace foresight::follow
