#include "foresight/runtime/search/episode_replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::search {
namespace {

// The graph node under p, or the closest one: the robot's start is a node
// position, but the trace stores positions only.
NodeId nearest_node(const CompiledMap& map, Point2 p) {
  const NodeId at = map.node_at(p.x_m, p.y_m);
  if (at.valid()) return at;
  NodeId best;
  double best_d = 0.0;
  for (std::size_t i = 0; i < map.nodes.size(); ++i) {
    const double d = std::hypot(map.nodes[i].position.x_m - p.x_m, map.nodes[i].position.y_m - p.y_m);
    if (!best.valid() || d < best_d) {
      best = NodeId(static_cast<std::int32_t>(i));
      best_d = d;
    }
  }
  return best;
}

}  // namespace

EpisodeReplay replay_search_episode(const CompiledMap& map, const PersonHmm& hmm, const EpisodeReplayOptions& options) {
  if (options.method != SelectorKind::kLimited && options.method != SelectorKind::kFull) {
    throw std::invalid_argument(std::string("episode replay: '") + to_string(options.method) +
                                "' has no l_k to show (limited or full)");
  }
  if (options.step < 0) throw std::invalid_argument("episode replay: the step must be >= 0");
  // Stop the run at the replayed step: its trace then ends there.
  EpisodeOptions run = options.episode;
  run.max_time_s = static_cast<double>(options.step) * step_seconds(map.parameters);
  const std::uint64_t seed = sim::episode_seed(options.master_seed, options.episode_index);
  std::vector<EpisodeStep> trace;
  const EpisodeResult result = run_search_episode(map, hmm, options.method, seed, run, &trace);
  if (trace.empty()) throw std::runtime_error("the episode recorded no steps");

  EpisodeReplay r;
  const std::size_t shown = std::min<std::size_t>(static_cast<std::size_t>(options.step), trace.size() - 1);
  r.shown_step = static_cast<std::int64_t>(shown);
  r.found = result.found && shown + 1 == trace.size();
  // The last selection at or before the shown step.
  std::size_t sel = 1;
  for (std::size_t s = shown; s >= 1; --s) {
    if (trace[s].goal != trace[s - 1].goal) {
      sel = s;
      break;
    }
  }
  r.selection_step = static_cast<std::int64_t>(sel);
  const EpisodeStep& before = trace[sel - 1];
  const NodeId robot_node = sel == 1 ? nearest_node(map, trace[0].robot) : trace[sel - 1].goal;
  r.selection_robot_node = robot_node;
  r.after_switch = before.time_s >= options.episode.switch_to_greedy_after_s;
  const SearchContext context{map, hmm, before.belief, robot_node, before.time_s};
  const std::vector<CandidateScore> scores = score_candidates(context, options.method, options.episode.selector);

  // The goal: the episode's when it selected one, else the argmax (step 0: the coming selection).
  NodeId argmax;
  for (const CandidateScore& c : scores) {
    if (c.candidate && (!argmax.valid() || c.score > scores[argmax.index()].score + 1e-12)) argmax = c.node;
  }
  const NodeId goal = shown >= sel && trace[sel].goal.valid() ? trace[sel].goal : argmax;
  r.goal = goal;
  r.selection_matches =
      argmax.valid() && goal.valid() && scores[goal.index()].score >= scores[argmax.index()].score - 1e-12;
  r.goal_score = goal.valid() ? scores[goal.index()].score : 0.0;
  if (goal.valid()) {
    const CandidateScore& g = scores[goal.index()];
    r.route = !g.route.empty() ? g.route : robot_route(map, robot_node, goal);
    r.rotate_at = g.rotate_at;
  }

  r.state = trace[shown];
  r.node_values.assign(map.nodes.size(), std::nan(""));
  switch (options.value) {
    case ReplayedValue::kLikelihood:
      for (const CandidateScore& c : scores) {
        if (c.candidate) r.node_values[c.node.index()] = c.score;
      }
      break;
    case ReplayedValue::kPredictedBelief: {
      r.predicted_steps = goal.valid() ? std::max(1, scores[goal.index()].arrival_step) : 1;
      const Belief b = hmm.predict_steps(before.belief, r.predicted_steps).back();
      for (Eigen::Index i = 0; i < b.size(); ++i) r.node_values[static_cast<std::size_t>(i)] = b[i];
      break;
    }
    case ReplayedValue::kCurrentBelief:
      for (Eigen::Index i = 0; i < r.state.belief.size(); ++i) {
        r.node_values[static_cast<std::size_t>(i)] = r.state.belief[i];
      }
      break;
  }
  return r;
}

}  // namespace foresight::search
