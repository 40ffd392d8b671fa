#pragma once
// The robot-side API of foresighted following under occlusions (dissertation
// chapter 5): load the compiled map and the Q-tables once, start a session
// when the person sets off from a known destination, then call step() once
// per update period with the robot's pose and the person detection (or
// none). Each step updates the graph particle filter (a detection, or a
// negative observation over the nodes in the camera's view), predicts the
// person's node i steps ahead, looks up the Q-table of the start destination
// in s = (robot node, predicted node) and returns what to do next: drive to a
// neighbouring node (its metric position is the local goal for the robot's
// own navigation stack), wait, or rotate once (observe).
//
// Clock: call step() every step_seconds() (graph spacing / robot speed). An
// observation is a 360° rotation of rotation_steps() periods: the session
// keeps answering kObserve for them (pass rotating = true meanwhile, the view
// is then all round) and ends it early in the step the person is seen, as the
// training simulation does (follow_simulation.hpp).
//
// Eigen and the standard library only; no allocation per step beyond the
// filter's prediction tally.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "foresight/runtime/compiled_map.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/particle_filter.hpp"
#include "foresight/runtime/q_table.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight {

struct FollowSessionOptions {
  ParticleFilterOptions filter;  // 1000 particles, i = 3 by default
  std::uint64_t seed = 1;        // the filter's random streams
};

struct FollowDecision {
  FollowActionKind kind = FollowActionKind::kWait;
  NodeId goal_node;             // kMove: the neighbour to drive to; else the robot's node
  Point2 goal_position;         // metric position of goal_node (map frame)
  NodeId robot_node;            // where the session placed the robot on the graph
  bool person_visible = false;  // this step had a detection
  ParticlePrediction prediction;
};

class FollowSession {
 public:
  // Loads both files; throws ArtifactError / QTableFileError naming the file,
  // or std::invalid_argument when the tables were not trained for this map.
  static FollowSession load(const std::string& compiled_map_path, const std::string& q_tables_path,
                            const FollowSessionOptions& options = {});
  FollowSession(CompiledMap map, QTableFile tables, const FollowSessionOptions& options = {});
  FollowSession(FollowSession&&) noexcept;
  FollowSession& operator=(FollowSession&&) noexcept;
  ~FollowSession();

  // The person sets off from `start_destination` (a destination name with a
  // Q-table); resets the filter. std::invalid_argument for an unknown name.
  void start(const std::string& start_destination);
  bool started() const;

  // One update. `person` is the detected position, or nullopt when the person
  // is not seen; `rotating` says the robot spent this period rotating (the
  // view is all round). std::logic_error before start(); a robot pose off the
  // mapped free space keeps the last graph node (std::invalid_argument if there is none yet).
  FollowDecision step(const sim::RobotPose& robot, const std::optional<Point2>& person, bool rotating = false);

  double step_seconds() const;
  int rotation_steps() const;
  const CompiledMap& map() const;
  const GraphParticleFilter& filter() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace foresight
