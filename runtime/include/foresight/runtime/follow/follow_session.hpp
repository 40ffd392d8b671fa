#pragma once
// The robot-side API of foresighted following under occlusions (dissertation
// chapter 5), shaped like search::SearchSession: the compiled map is shared
// (the session keeps a reference, never a copy of its tables), the Q-tables
// are loaded once, start() is called when the person sets off from a known
// destination (or start_from() after a detection on their way), then step() once per step with a timestamped
// observation: the robot's pose, the person detection (or none), whether the robot spent the step rotating, and
// optionally the graph nodes its perception really saw.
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
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/observation.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::follow {

struct FollowSessionOptions {
  // 1000 particles, i = 3 by default; the Q-table's variant sets the
  // recovery rates on top (follow_variant.hpp, "recover").
  ParticleFilterOptions filter;
  std::uint64_t seed = 1;  // the filter's random streams (an episode's seed tracks as that episode)
  // The session gives up (finished, GiveUpReason::kTimeLimit) at the first
  // observation whose elapsed_s reaches this. Default: never.
  double max_duration_s = std::numeric_limits<double>::infinity();
  // It gives up with GiveUpReason::kPersonLost once the person has not been
  // detected for this long (since start() when never). Default: never; an
  // assist session searches again instead (AssistSessionOptions::lost_after_s).
  double lost_after_s = std::numeric_limits<double>::infinity();
};

// In mode kFollowing a decision (core/decision.hpp) is kMove to the
// neighbour `target_node` along `path` (from the robot's position along the
// edge's free-space path; `route` and `waypoints` hold the one neighbour),
// kWait, or kObserve for each step of a rotation; `prediction` is the
// particle filter's prediction i steps ahead.
class FollowSession {
 public:
  // `map` must outlive the session (the session keeps a reference). Throws
  // SessionError when the tables were not trained for this map, a table
  // names no destination, the variant's layout does not match, or an option
  // is out of range.
  static FollowSession create(const CompiledMap& map, QTableFile tables, const FollowSessionOptions& options = {});
  // The same with tables shared by several sessions (read only): a robot or
  // a benchmark that starts many sessions loads them once.
  static FollowSession create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables,
                              const FollowSessionOptions& options = {});
  // Without a learned policy: the "heuristic" rule of follow_variant.hpp
  // (the learned variant's own step, no Q-table), on any map.
  static FollowSession create(const CompiledMap& map, const FollowSessionOptions& options = {});
  // Loads both files (ArtifactError / QTableFileError naming the file) and
  // keeps the map inside the session. An empty `q_tables_path` means no
  // learned policy (the heuristic rule).
  static FollowSession load(const std::string& artifact_path, const std::string& q_tables_path,
                            const FollowSessionOptions& options = {});
  FollowSession(FollowSession&&) noexcept;
  FollowSession& operator=(FollowSession&&) noexcept;
  ~FollowSession();

  // The person sets off from `start_destination` (a destination name with a
  // Q-table); resets the filter and the clock. SessionError for an unknown
  // name.
  void start(const std::string& start_destination);
  // The person was just detected somewhere on their way (an assist session's
  // hand-off from search, docs/assist.md): the filter starts from these leg
  // hypotheses (GraphParticleFilter::create_from) and the policy uses the
  // Q-table of the start destination with the most weight (the
  // hypotheses' leg origins; a waiting hypothesis counts for its
  // destination; when no weighted origin has a table, that of the
  // destination nearest to where the person was found); resets the clock.
  // SessionError when no hypothesis has a positive weight or an index is out
  // of range.
  void start_from(const std::vector<LegHypothesis>& hypotheses);
  // The person was just detected at `detection`, nothing else known: starts
  // from every place of the typical paths and destinations within 3 m (the
  // nearest ones when none is that close), weighted by a Gaussian of the
  // distance (σ = 1 m; the assist hand-off's uniform guess, belief_handoff.hpp).
  void start_at(Point2 detection);
  bool started() const;

  // One update. Before start(): the first observation with a detection
  // starts the session there (start_at), and one without answers kWait
  // (nobody to follow yet). SessionError for an observation
  // check_observation refuses, or a pose off the mapped free space before
  // any graph node is known (later such poses keep the last node). After
  // giving up every call returns the finished decision.
  Decision step(const Observation& observation);
  // Back to before start(): the next start() or start_from() begins afresh.
  void reset();

  double step_seconds() const;
  int rotation_steps() const;
  const CompiledMap& map() const;
  const FollowVariant& variant() const;
  const FollowSessionOptions& options() const;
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
