#pragma once
// The simulated person of one episode (dissertation 6.2, 6.5.1): walks typical
// paths between destinations, waits at each destination, and stays at the
// last one.
//
// Rules (one step lasts dt = step_seconds(map.parameters), docs/design.md "Clock"):
// * A leg: at destination d the next destination is drawn from row d of
//   model.transition (destinations without a typical path from d are left
//   out), then one of the typical paths between them with probability
//   proportional to its weight, then a speed uniform in
//   [human.speed_min_mps, human.speed_max_mps] for the whole walk.
// * Walking: each step the position advances speed * dt along the path's
//   metric polyline (`points`). The step that reaches the end puts the person
//   exactly at the last point; the distance left over is dropped.
// * Waiting: on arrival the person waits ceil(wait_s / dt) steps, wait_s
//   uniform in [human.wait_min_s, human.wait_max_s], then leaves on the next
//   step (moving already in that step).
// * `visits` (human.visits) legs in all, a start in the middle of a path
//   counting its leg; after the last arrival the person stays for good.
// * The current node is map.node_at(position); on a cell without a node (a
//   polyline grazing a wall) the last node is kept.
//
// Replay (start.replay set; the model's transitions and paths are not used):
// * Start: a walk drawn uniformly and a moment u uniform in [0, duration +
//   wait] of it, wait uniform in [replay->wait_min_s, wait_max_s]: u
//   inside the walk starts walking there, else waiting at its end for the
//   rest of the wait. Redrawn like any start when `accept` refuses it.
// * Walking follows the recording's positions in time (linear between
//   samples); at its end the person waits a drawn wait, then walks a walk
//   drawn uniformly among those starting within replay->chain_radius_m of
//   where they stand (from its first sample). replay->visits walks in all; with
//   no walk to go on with, the person stays.
// * waiting() is true while waiting; path() and target_destination() are -1.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/sim/recorded_walks.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::sim {

// How long a person who starts at a destination stays there before the first
// leg. kFull: a whole wait drawn as on arrival. kResidual: the rest of a wait
// caught at a random moment, U(0, 1) * wait_s (a person met at a random time
// of the day). kNone: leaves in the first step (following experiments).
enum class InitialWait : std::uint8_t { kFull = 0, kResidual = 1, kNone = 2 };

// Where the person is at step 0: waiting at a destination (path < 0), or
// walking model.paths[path] with `along_m` metres of its polyline behind.
struct PersonPlacement {
  std::int32_t destination = -1;  // index into map.destinations, when waiting
  std::int32_t path = -1;         // index into model.paths, when walking
  double along_m = 0.0;
};

// The rule mapping a node drawn from the occupation likelihood to a
// placement: a destination node -> waiting there; a node on typical paths ->
// on one of them (probability proportional to transition[from][to] times the
// path's share of its pair's weight), at the arc length nearest the node;
// any other node -> waiting at the nearest destination (human graph distance,
// Euclidean when the map has no distance table).
PersonPlacement placement_at_node(const CompiledMap& map, const PersonModel& model, NodeId node, Rng& rng);

// World position of a placement.
Point2 placement_position(const CompiledMap& map, const PersonModel& model, const PersonPlacement& placement);

struct PersonStartOptions {
  // The first of these that is set decides the start:
  // Replay of recorded walks instead of the model's legs (rules: "Replay" below).
  std::shared_ptr<const RecordedWalks> replay;
  std::vector<std::int32_t> route;      // scripted legs: model.paths indices walked in order,
                                        // from paths[route[0]].from; visits = route.size()
  std::int32_t destination = -1;        // waiting at this destination
  std::vector<double> node_likelihood;  // one weight per node (the HMM's occupation
                                        // likelihood), mapped by placement_at_node
  // ... otherwise waiting at a destination drawn uniformly.
  InitialWait initial_wait = InitialWait::kResidual;
  // Constraint on the start position (e.g. outside the robot's initial view):
  // drawn starts are redrawn up to max_attempts times; then the candidates are
  // tried once each by decreasing weight; if none is accepted the first draw
  // is kept and start_accepted() is false. Empty = accept any.
  std::function<bool(Point2)> accept;
  int max_attempts = 100;
};

class PersonWalker {
 public:
  // `map` and `model` must outlive the walker (and its copies). The start
  // draws and the walk use separate streams split from `rng`.
  PersonWalker(const CompiledMap& map, const PersonModel& model, const PersonStartOptions& start, Rng rng);

  // Advances one step of dt_s().
  void step();
  // A new stream for the walk from here on (a copy otherwise continues
  // identically): a belief's particle simulated into its own future.
  void reseed(Rng rng) { rng_ = rng; }

  Point2 position() const { return position_; }
  NodeId node() const { return node_; }
  // Standing at a destination (arrived, or the start); also true once finished.
  bool waiting() const { return waiting_; }
  // All legs done: the person stays where they are.
  bool finished() const { return finished_; }
  // Destination walked to, or waited at.
  std::int32_t target_destination() const { return target_destination_; }
  // Index into model.paths of the walk, -1 while waiting.
  std::int32_t path() const { return waiting_ ? -1 : path_; }
  double along_m() const { return along_m_; }
  // Speed of the current (or last) walk, 0 before the first.
  double speed_mps() const { return speed_mps_; }
  // Steps still to wait at the destination before leaving.
  int wait_remaining_steps() const { return wait_remaining_steps_; }
  int visits_completed() const { return visits_completed_; }
  int visits_planned() const { return visits_planned_; }
  std::int64_t step_count() const { return step_count_; }
  double dt_s() const { return dt_s_; }
  const PersonPlacement& start() const { return start_; }
  // Replay: the index into replay->walks of the walk the person started on
  // (episodes replaying one walk are not independent); -1 without a replay.
  std::int32_t replay_start_walk() const { return replay_start_walk_; }
  bool start_accepted() const { return start_accepted_; }

 private:
  void place(const PersonPlacement& placement);
  void start_replay(const PersonStartOptions& start, Rng& start_rng);
  void replay_step();
  void begin_replay_walk(std::size_t walk);
  void update_replay_node();
  bool begin_next_leg();
  void begin_walk(std::int32_t path);
  void update_position();
  int wait_steps(double wait_s) const;

  const CompiledMap* map_;
  const PersonModel* model_;
  Rng rng_;
  double dt_s_ = 0.0;
  std::vector<std::int32_t> route_;

  PersonPlacement start_;
  bool start_accepted_ = true;
  Point2 position_;
  NodeId node_;
  bool waiting_ = true;
  bool finished_ = false;
  std::int32_t target_destination_ = -1;
  std::int32_t path_ = -1;
  std::vector<double> cumulative_m_;  // arc length at each point of the current path
  double along_m_ = 0.0;
  double speed_mps_ = 0.0;
  int wait_remaining_steps_ = 0;
  int legs_started_ = 0;
  int visits_completed_ = 0;
  int visits_planned_ = 0;
  std::int64_t step_count_ = 0;

  std::shared_ptr<const RecordedWalks> replay_;
  std::size_t replay_walk_ = 0;
  std::int32_t replay_start_walk_ = -1;
  double replay_t_s_ = 0.0;     // into the current walk
  double replay_wait_s_ = 0.0;  // left of the current wait
};

}  // namespace foresight::sim
