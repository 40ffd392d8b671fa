#pragma once
// Replaying one benchmark search episode up to a step, to see what the
// selector saw there (the dissertation's Fig. 20; `foresight render
// --belief` draws it): where the robot, the person and the plan are, and a
// value per node — the observability likelihood l_k the last selection
// maximised, the belief predicted for the goal's arrival, or the belief now.
// It re-runs run_search_episode with a trace, so the replay meets the same
// person, obstacles and sensor noise as the benchmark's episode.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::search {

// What the per-node values of a replay are.
enum class ReplayedValue {
  kLikelihood,       // l_k of the last selection (Eq. 34 limited, Eq. 36 full): what the selector maximised
  kPredictedBelief,  // Bel_{t+J}: the belief predicted for the goal's arrival time index
  kCurrentBelief,    // the belief at the replayed step
};

struct EpisodeReplayOptions {
  SelectorKind method = SelectorKind::kFull;  // kLimited or kFull: the selectors that have an l_k
  std::uint64_t master_seed = 1;              // the benchmark's seed ...
  std::uint64_t episode_index = 0;            // ... and episode k: the world of sim::episode_seed(master_seed, k)
  std::int64_t step = 0;                      // the step to replay up to (>= 0)
  ReplayedValue value = ReplayedValue::kLikelihood;
  EpisodeOptions episode;  // as in the benchmark; max_time_s is replaced so the run stops at `step`
};

struct EpisodeReplay {
  std::int64_t shown_step = 0;  // `step`, or the step the person was found at if earlier
  bool found = false;           // the person was detected at shown_step
  EpisodeStep state;            // the trace's step shown_step: robot, person, belief

  // The selection whose plan is being driven at shown_step.
  std::int64_t selection_step = 0;  // selected with the belief of selection_step - 1
  NodeId selection_robot_node;      // n_r of that selection
  bool after_switch = false;        // the plan came from greedy (after switch_to_greedy_after_s)
  NodeId goal;                      // its goal (invalid: no candidate)
  double goal_score = 0.0;          // l_k of the goal
  bool selection_matches = true;    // the recomputed argmax l_k scores as high as the episode's goal
  std::vector<NodeId> route;        // the route to the goal, n_r first
  std::vector<NodeId> rotate_at;    // the plan's intermediate 360° observations (full)

  std::vector<double> node_values;  // one per node (options.value); NaN: no value (not an l_k candidate)
  int predicted_steps = 0;          // kPredictedBelief: how far ahead the belief is predicted (>= 1)
};

// Runs the episode (with a trace) up to `step` and rebuilds the last
// selection: the last step s <= step whose goal differs from step s-1's
// (limited and full never re-select the node they stand on, so every
// selection changes the goal); n_r = the previous goal (the graph node at
// the robot's start for the first selection), belief = that of step s-1; the
// l_k are score_candidates of that context. Before the first selection
// (step 0) the selection the robot is about to make is shown.
// Throws std::invalid_argument for another method, a negative step, or a map
// and HMM that do not match; std::runtime_error when the episode records no step.
EpisodeReplay replay_search_episode(const CompiledMap& map, const PersonHmm& hmm, const EpisodeReplayOptions& options);

}  // namespace foresight::search
