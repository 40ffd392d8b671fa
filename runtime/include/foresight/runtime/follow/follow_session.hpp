#pragma once
// The robot-side API of foresighted following under occlusions (dissertation
// chapter 5), shaped like search::SearchSession: the compiled map is shared
// (the session keeps a reference, never a copy of its tables), the Q-tables
// are loaded once, start() is called when the person sets off from a known
// destination, then update() once per step with a timestamped observation:
// the robot's pose, the person detection (or none), whether the robot spent
// the step rotating, and optionally the graph nodes its perception really saw.
//
// Each update runs the same tracker and executor as the simulated episode
// (follow_simulation.hpp, runtime/src/follow/follow_executor.hpp): the particle
// filter predicts once per step that passed, takes the detection or the
// nodes in view, predicts the person's node i steps ahead, and when a new
// action is due the learned policy (with its variant's guards) chooses one:
// drive to a neighbouring node (its metric position and the edge's
// free-space path are the local goal for the robot's navigation stack),
// wait, or rotate once (observe: the session keeps answering kObserve for
// rotation_steps() steps, and ends it in the step the person is seen).
//
// Eigen and the standard library only.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::follow {

struct FollowSessionOptions {
  // 1000 particles, i = 3 by default; the Q-table's variant sets the
  // recovery rates on top (follow_variant.hpp, "recover").
  ParticleFilterOptions filter;
  std::uint64_t seed = 1;        // the filter's random streams (an episode's seed tracks as that episode)
};

// What the robot reports once per step.
struct FollowObservation {
  sim::RobotPose pose;           // map frame
  double elapsed_s = 0.0;        // since start(); must not go backwards
  bool rotating = false;         // this step was spent turning 360° (the view was all round)
  std::optional<Point2> person;  // the confirmed detection, if any
  // The graph nodes the robot's perception really saw (from its obstacle
  // layer). Default: the compiled visibility set of the robot's node within
  // range and, unless rotating, inside the camera cone (sim::nodes_in_view
  // without obstacles).
  std::optional<std::vector<NodeId>> observed_nodes;
};

struct FollowDecision {
  FollowActionKind kind = FollowActionKind::kWait;
  NodeId goal_node;             // kMove: the neighbour to drive to; else the robot's node
  Point2 goal_position;         // metric position of goal_node (map frame)
  // kMove: the edge's free-space path from the robot's node to goal_node
  // (the compiler's walkable polyline); empty otherwise.
  std::vector<Point2> path;
  NodeId robot_node;            // where the session placed the robot on the graph
  bool person_visible = false;  // this step had a detection
  ParticlePrediction prediction;
  std::int64_t step = 0;        // steps since start() (elapsed_s / dt)
};

class FollowSession {
 public:
  // `map` must outlive the session (the session keeps a reference). Throws
  // std::invalid_argument when the tables were not trained for this map, a
  // table names no destination, or the variant's layout does not match.
  static FollowSession create(const CompiledMap& map, QTableFile tables, const FollowSessionOptions& options = {});
  // Convenience: loads both files (ArtifactError / QTableFileError naming the
  // file) and keeps the map alive inside the session.
  static FollowSession load(const std::string& compiled_map_path, const std::string& q_tables_path,
                            const FollowSessionOptions& options = {});
  FollowSession(FollowSession&&) noexcept;
  FollowSession& operator=(FollowSession&&) noexcept;
  ~FollowSession();

  // The person sets off from `start_destination` (a destination name with a
  // Q-table); resets the filter and the clock. std::invalid_argument for an
  // unknown name.
  void start(const std::string& start_destination);
  bool started() const;

  // One update. std::logic_error before start(); std::invalid_argument for a
  // non-finite pose, an elapsed time that goes backwards, or a pose off the
  // mapped free space before any graph node is known (later such poses keep
  // the last node).
  FollowDecision update(const FollowObservation& observation);

  double step_seconds() const;
  int rotation_steps() const;
  const CompiledMap& map() const;
  const FollowVariant& variant() const;
  const GraphParticleFilter& filter() const;
  // What the policy knew at the last update (for logging and display).
  // std::logic_error before start().
  const FollowContext& context() const;

 private:
  struct State;
  explicit FollowSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace foresight::follow
