// Search-location selectors (dissertation 6.4, baselines of 6.5.2).
// The selectors' specification and interpretations: docs/finding.md, "Selector specification".
#include "foresight/runtime/search/search_selector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/route_tree.hpp"

namespace foresight::search {
namespace {

constexpr double kScoreTie = 1e-12;
constexpr double kStepSlack = 1e-4;  // fraction of a step forgiven by the ceil

// Predicted beliefs Bel_{t+τ} (τ ≥ 1), extended on demand (rotation delays
// can reach past the initial horizon), with sums over O_k and over the
// directed FOV sets. The sets are small (tens of nodes), so the sums are
// recomputed on each use: cheaper than a memo table, and the same
// additions in the same order.
class BeliefHorizon {
 public:
  // `storage`: vectors kept from earlier decisions, reused (a large floor
  // predicts hundreds of steps per decision; allocating each cost a third).
  // `fine_now` (may be null): the finer chain's belief, predicted instead of
  // `now` and lumped onto nodes; `fine_storage` its reused vectors.
  BeliefHorizon(const CompiledMap& map, const PersonHmm& hmm, const Belief& now, const FineBelief* fine_now,
                int initial_steps, std::vector<Belief>& storage, std::vector<FineBelief>& fine_storage)
      : map_(map), hmm_(hmm), now_(now), fine_now_(fine_now), beliefs_(storage), fine_(fine_storage) {
    while (steps_ < initial_steps) extend();
  }

  const Belief& at(int tau) {
    while (steps_ < tau) extend();
    return beliefs_[static_cast<std::size_t>(tau - 1)];
  }

  double sum_visible(NodeId k, int tau) { return sum(map_.visible_nodes[k.index()], at(tau)); }

  double sum_fov(EdgeId e, bool from_u, int tau) { return sum(map_.fov_set(e, from_u), at(tau)); }

 private:
  static double sum(const std::vector<NodeId>& set, const Belief& bel) {
    const double* p = bel.data();
    double s = 0.0;
    for (NodeId i : set) s += p[i.index()];
    return s;
  }

  void extend() {
    const auto t = static_cast<std::size_t>(steps_);
    if (beliefs_.size() <= t) beliefs_.emplace_back();
    if (fine_now_ != nullptr) {
      if (fine_.size() <= t) fine_.emplace_back();
      hmm_.fine_chain().predict_into(t == 0 ? *fine_now_ : fine_[t - 1], fine_[t]);
      hmm_.fine_chain().lump_into(fine_[t], beliefs_[t]);
    } else {
      hmm_.predict_into(t == 0 ? now_ : beliefs_[t - 1], beliefs_[t]);
    }
    ++steps_;
  }

  const CompiledMap& map_;
  const PersonHmm& hmm_;
  const Belief& now_;
  const FineBelief* fine_now_;
  std::vector<Belief>& beliefs_;   // the first steps_ are this decision's
  std::vector<FineBelief>& fine_;  // with fine_now_: the fine beliefs behind them
  int steps_ = 0;
};

// Buffers reused from one decision to the next.
struct Scratch {
  std::vector<NodeId> route;
  std::vector<EdgeId> route_edges;
  std::vector<int> arrive;
  std::vector<std::uint32_t> seen_stamp;
  std::uint32_t stamp = 0;
  std::vector<char> intersection;
  RouteTree tree;               // maps without dense tables: the routes of every candidate
  std::vector<Belief> horizon;  // BeliefHorizon's vectors, reused
  std::vector<FineBelief> fine_horizon;
  std::vector<std::uint32_t> seen_count;  // tree walk: how often each node was observed on the way
};

void check_context(const SearchContext& c) {
  const std::size_t n = c.map.node_count();
  if (!c.robot_node.valid() || c.robot_node.index() >= n) {
    throw std::invalid_argument("search selector: robot node " + std::to_string(c.robot_node.value) +
                                " is not a node of the map (" + std::to_string(n) + " nodes)");
  }
  if (static_cast<std::size_t>(c.belief.size()) != n || c.hmm.node_count() != n) {
    throw std::invalid_argument("search selector: belief (" + std::to_string(c.belief.size()) + ") and HMM (" +
                                std::to_string(c.hmm.node_count()) + ") must have one entry per map node (" +
                                std::to_string(n) + ")");
  }
  if (c.map.adjacency.size() != n || c.map.visible_nodes.size() != n ||
      c.map.fov_nodes.size() != 2 * c.map.edges.size()) {
    throw std::invalid_argument("search selector: the map lacks adjacency or visibility sets");
  }
  if (c.fine_belief != nullptr && static_cast<std::size_t>(c.fine_belief->size()) != c.hmm.fine_chain().state_count()) {
    throw std::invalid_argument("search selector: the fine belief (" + std::to_string(c.fine_belief->size()) +
                                ") must have one entry per fine state of the HMM (" +
                                std::to_string(c.hmm.fine_chain().state_count()) + ")");
  }
}

// Junction nodes with >= 3 distinct neighbours over robot-passable edges.
std::vector<char> intersection_flags(const CompiledMap& map) {
  std::vector<char> flags(map.node_count(), 0);
  std::vector<NodeId> seen;
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    seen.clear();
    for (const Neighbor& nb : map.adjacency[k]) {
      if (!map.edges[nb.edge.index()].robot_passable) continue;
      if (std::find(seen.begin(), seen.end(), nb.node) == seen.end()) seen.push_back(nb.node);
    }
    flags[k] = map.nodes[k].kind == NodeKind::kJunction && seen.size() >= 3 ? 1 : 0;
  }
  return flags;
}

// Strict "a is a better goal than b": higher score, then nearer, then smaller id.
bool better(const CandidateScore& a, const CandidateScore& b) {
  if (a.score > b.score + kScoreTie) return true;
  if (b.score > a.score + kScoreTie) return false;
  if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
  return a.node < b.node;
}

// What the robot sees at step τ of driving `edge` away from `node`: the
// edge's FOV set, or O_node when it turns there (`may_turn`: it just arrived
// at an intersection that is not the start) because that sees more (Eq. 39).
struct StepView {
  const std::vector<NodeId>* seen;
  double mass;  // predicted belief on `seen` at τ
  bool turned;
};

StepView step_view(const CompiledMap& map, const SelectorOptions& options, BeliefHorizon& horizon,
                   const std::vector<char>& intersection, EdgeId edge, NodeId node, bool may_turn, int tau) {
  const bool from_u = map.edges[edge.index()].u == node;
  StepView v{&map.fov_set(edge, from_u), horizon.sum_fov(edge, from_u, tau), false};
  if (may_turn && intersection[node.index()]) {
    const double o = horizon.sum_visible(node, tau);
    if (o > options.rotation_gain_c * v.mass) v = {&map.visible_nodes[node.index()], o, true};
  }
  return v;
}

// The full version's terms of candidate `c`, driving scratch.route /
// scratch.route_edges (already reconstructed).
void score_full(const CompiledMap& map, const SelectorOptions& options, int rotate_steps, BeliefHorizon& horizon,
                Scratch& scratch, CandidateScore& c) {
  const std::vector<NodeId>& route = scratch.route;
  const std::vector<EdgeId>& edges = scratch.route_edges;
  const std::size_t last = route.size() - 1;
  std::vector<int>& arrive = scratch.arrive;
  arrive.resize(route.size());
  arrive[0] = 0;
  double length_m = 0.0;
  for (std::size_t i = 0; i < last; ++i) {
    length_m += map.edges[edges[i].index()].length_m;
    arrive[i + 1] = robot_steps_for(map, length_m);
  }
  const int J = std::max(1, arrive[last]);
  c.drive_steps = J;
  c.rotate_at.clear();

  if (++scratch.stamp == 0) {  // wrapped
    std::fill(scratch.seen_stamp.begin(), scratch.seen_stamp.end(), 0u);
    scratch.stamp = 1;
  }
  const std::uint32_t stamp = scratch.stamp;
  int shift = 0;
  double observed_sum = 0.0;
  long distinct = 0, total = 0;
  std::size_t i = 0;  // last route node reached by step δ
  for (int delta = 1; delta < J; ++delta) {
    while (i + 1 < last && arrive[i + 1] <= delta) ++i;
    const StepView v = step_view(map, options, horizon, scratch.intersection, edges[i], route[i],
                                 i >= 1 && arrive[i] == delta, delta + shift);
    if (v.turned) c.rotate_at.push_back(route[i]);
    observed_sum += v.mass;
    total += static_cast<long>(v.seen->size());
    for (NodeId n : *v.seen) {  // Eq. 38: β_i = 1 the first time i is observed on this path
      std::uint32_t& seen = scratch.seen_stamp[n.index()];
      if (seen != stamp) {
        seen = stamp;
        ++distinct;
      }
    }
    if (v.turned) shift += rotate_steps;
  }
  c.alpha = total > 0 ? static_cast<double>(distinct) / static_cast<double>(total) : 1.0;
  c.path_term = J > 1 ? c.alpha / static_cast<double>(J - 1) * observed_sum : 0.0;
  c.arrival_step = J + shift;
  c.goal_term = horizon.sum_visible(c.node, c.arrival_step);
  c.score = c.goal_term + c.path_term;
}

// The full version's terms of every candidate at once, along the robot's
// route tree (maps without dense tables; route_tree.hpp): a depth-first walk
// that drives each tree edge once. A candidate's terms depend only on its
// route, and the steps driven before reaching node x are the same on every
// route through x, so the walk carries score_full's running state (metres,
// rotation shift, observed sum, observed-set counts, rotations) down the
// tree and undoes it on the way back. Per route the additions are those of
// score_full, in its order, so the scores are the same numbers.
void score_full_tree(const CompiledMap& map, const SelectorOptions& options, int rotate_steps, BeliefHorizon& horizon,
                     Scratch& scratch, std::vector<CandidateScore>& out) {
  const RouteTree& tree = scratch.tree;
  const std::size_t n = map.node_count();
  scratch.seen_count.assign(n, 0u);
  std::vector<std::uint32_t>& count = scratch.seen_count;
  struct Frame {
    NodeId node;
    std::size_t next_child;  // index into tree.children
    double length_m;         // route length to node
    int arrive;              // robot_steps_for(length_m); 0 at the root
    int shift;               // rotation steps added before arriving
    double observed_sum;
    long distinct, total;
    std::size_t undo_size;  // observed sets pushed before this node's edge
    std::size_t rotations;  // rotate_at entries before this node's edge
  };
  std::vector<const std::vector<NodeId>*> undo;  // observed sets added, to take back
  std::vector<NodeId> rotate_at;
  std::vector<Frame> stack;
  stack.push_back({tree.root, tree.child_offset[tree.root.index()], 0.0, 0, 0, 0.0, 0, 0, 0, 0});
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next_child == tree.child_offset[f.node.index() + 1]) {
      while (undo.size() > f.undo_size) {  // leave: the sets observed on the edge into f.node
        for (NodeId m : *undo.back()) --count[m.index()];
        undo.pop_back();
      }
      rotate_at.resize(f.rotations);
      stack.pop_back();
      continue;
    }
    const NodeId child = tree.children[f.next_child++];
    const Frame parent = f;  // copy: push_back may move the stack
    const EdgeId edge = tree.parent_edge[child.index()];
    Frame next{child,
               tree.child_offset[child.index()],
               parent.length_m + map.edges[edge.index()].length_m,
               0,
               parent.shift,
               parent.observed_sum,
               parent.distinct,
               parent.total,
               undo.size(),
               rotate_at.size()};
    next.arrive = robot_steps_for(map, next.length_m);
    const int J = std::max(1, next.arrive);
    // Steps driven on this edge: from arriving at the parent (step 1 at the
    // root) up to the step before arriving here (score_full's loop).
    for (int delta = std::max(1, parent.arrive); delta < J; ++delta) {
      const StepView v = step_view(map, options, horizon, scratch.intersection, edge, parent.node,
                                   parent.node != tree.root && parent.arrive == delta, delta + next.shift);
      if (v.turned) rotate_at.push_back(parent.node);
      next.observed_sum += v.mass;
      next.total += static_cast<long>(v.seen->size());
      for (NodeId m : *v.seen) {  // Eq. 38: β_i = 1 the first time i is observed on this path
        if (count[m.index()]++ == 0) ++next.distinct;
      }
      undo.push_back(v.seen);
      if (v.turned) next.shift += rotate_steps;
    }
    CandidateScore& c = out[child.index()];
    if (c.candidate) {
      c.drive_steps = J;
      c.alpha = next.total > 0 ? static_cast<double>(next.distinct) / static_cast<double>(next.total) : 1.0;
      c.path_term = J > 1 ? c.alpha / static_cast<double>(J - 1) * next.observed_sum : 0.0;
      c.arrival_step = J + next.shift;
      c.goal_term = horizon.sum_visible(c.node, c.arrival_step);
      c.score = c.goal_term + c.path_term;
      c.rotate_at.assign(rotate_at.begin(), rotate_at.end());
    }
    stack.push_back(next);
  }
  for (CandidateScore& c : out) {
    if (c.candidate && !tree.reached(c.node)) c.candidate = false;  // row inconsistent with the edges
  }
}

// Scores every node into `out` (resized to the node count; its vectors'
// capacity is reused).
// keep_routes = false leaves CandidateScore::route empty (select() rebuilds
// the chosen one: robot_route is deterministic, so it is the same route).
void score_all(const SearchContext& ctx, SelectorKind kind, const SelectorOptions& options, Scratch& scratch,
               std::vector<CandidateScore>& out, bool keep_routes = true) {
  if (kind != SelectorKind::kLimited && kind != SelectorKind::kFull) {
    throw std::invalid_argument(std::string("score_candidates: no l_k for selector '") + to_string(kind) + "'");
  }
  check_context(ctx);
  const CompiledMap& map = ctx.map;
  const std::size_t n = map.node_count();
  out.resize(n);
  int horizon_steps = 0;
  const DistanceRow from_robot = map.robot_distances_from(ctx.robot_node);
  for (std::size_t k = 0; k < n; ++k) {
    CandidateScore& c = out[k];
    c.node = NodeId(static_cast<std::int32_t>(k));
    c.distance_m = from_robot[c.node];
    c.candidate = c.node != ctx.robot_node && std::isfinite(c.distance_m);
    c.drive_steps = c.arrival_step = 0;
    c.goal_term = c.path_term = c.score = 0.0;
    c.alpha = 1.0;
    c.route.clear();
    c.rotate_at.clear();
    if (!c.candidate) continue;
    c.drive_steps = std::max(1, robot_steps_for(map, c.distance_m));
    horizon_steps = std::max(horizon_steps, c.drive_steps);
  }
  BeliefHorizon horizon(map, ctx.hmm, ctx.belief, ctx.fine_belief, horizon_steps, scratch.horizon,
                        scratch.fine_horizon);

  if (kind == SelectorKind::kLimited) {
    for (CandidateScore& c : out) {
      if (!c.candidate) continue;
      c.arrival_step = c.drive_steps;
      c.goal_term = horizon.sum_visible(c.node, c.arrival_step);
      c.score = c.goal_term;
    }
    return;
  }

  scratch.intersection = intersection_flags(map);
  scratch.seen_stamp.resize(n, 0u);
  const int rotate_steps = rotation_steps(map);
  if (!map.has_dense_distances()) {
    scratch.tree = robot_route_tree(map, ctx.robot_node);
    score_full_tree(map, options, rotate_steps, horizon, scratch, out);
    if (keep_routes) {
      for (CandidateScore& c : out) {
        if (c.candidate) c.route = scratch.tree.route_to(c.node);
      }
    }
    return;
  }
  for (CandidateScore& c : out) {
    if (!c.candidate) continue;
    if (!robot_route(map, ctx.robot_node, c.node, scratch.route, scratch.route_edges) || scratch.route.size() < 2) {
      c.candidate = false;  // distance table inconsistent with the edges: not drivable
      continue;
    }
    if (keep_routes) c.route.assign(scratch.route.begin(), scratch.route.end());
    score_full(map, options, rotate_steps, horizon, scratch, c);
  }
}

SearchPlan stay_plan(NodeId robot, bool rotate) {
  SearchPlan plan;
  plan.route = {robot};
  plan.rotate_at_goal = rotate;
  return plan;
}

class HmmSimulationSelector final : public SearchSelector {
 public:
  HmmSimulationSelector(SelectorKind kind, const SelectorOptions& options) : kind_(kind), options_(options) {}
  SelectorKind kind() const override { return kind_; }

  SearchPlan select(const SearchContext& ctx) override {
    score_all(ctx, kind_, options_, scratch_, scores_, /*keep_routes=*/false);
    for (;;) {
      CandidateScore* best = nullptr;
      for (CandidateScore& c : scores_) {
        if (c.candidate && (!best || better(c, *best))) best = &c;
      }
      if (!best) return stay_plan(ctx.robot_node, true);
      SearchPlan plan;
      // The route the score was computed on: the tree's on maps without dense tables.
      plan.route = kind_ == SelectorKind::kFull && !ctx.map.has_dense_distances()
                       ? scratch_.tree.route_to(best->node)
                       : robot_route(ctx.map, ctx.robot_node, best->node);
      if (plan.route.size() < 2) {  // not drivable after all; take the next best
        best->candidate = false;
        continue;
      }
      plan.rotate_at = best->rotate_at;
      plan.rotate_at_goal = true;
      plan.score = best->score;
      return plan;
    }
  }

 private:
  SelectorKind kind_;
  SelectorOptions options_;
  Scratch scratch_;  // reused buffers (one selector per episode)
  std::vector<CandidateScore> scores_;
};

class GreedySelector final : public SearchSelector {
 public:
  SelectorKind kind() const override { return SelectorKind::kGreedy; }

  SearchPlan select(const SearchContext& ctx) override {
    check_context(ctx);
    const CompiledMap& map = ctx.map;
    if (visited_.size() != map.node_count()) visited_.assign(map.node_count(), 0);
    std::vector<NodeId> targets;  // reachable destination nodes, deduplicated
    for (const Destination& d : map.destinations) {
      if (!d.node.valid() || d.node.index() >= map.node_count()) continue;
      if (!std::isfinite(map.robot_distance(ctx.robot_node, d.node))) continue;
      if (std::find(targets.begin(), targets.end(), d.node) == targets.end()) targets.push_back(d.node);
    }
    if (targets.empty()) return stay_plan(ctx.robot_node, true);

    auto nearest_unvisited = [&]() {
      NodeId best;
      for (NodeId t : targets) {
        if (visited_[t.index()]) continue;
        if (!best.valid()) {
          best = t;
          continue;
        }
        const float dt = map.robot_distance(ctx.robot_node, t), db = map.robot_distance(ctx.robot_node, best);
        if (dt < db || (dt == db && t < best)) best = t;
      }
      return best;
    };
    NodeId goal = nearest_unvisited();
    if (!goal.valid()) {  // every destination visited: start over
      std::fill(visited_.begin(), visited_.end(), 0);
      if (last_goal_ == ctx.robot_node) visited_[ctx.robot_node.index()] = 1;
      goal = nearest_unvisited();
      if (!goal.valid()) goal = ctx.robot_node;  // the only destination is here: look again
    }
    visited_[goal.index()] = 1;
    last_goal_ = goal;

    SearchPlan plan;
    plan.route = robot_route(map, ctx.robot_node, goal);
    if (plan.route.empty()) plan.route = {ctx.robot_node};  // table inconsistent; stay rather than fail
    plan.rotate_at_goal = true;
    return plan;
  }

 private:
  std::vector<char> visited_;  // by node, this cycle
  NodeId last_goal_;
};

class OneStepSelector final : public SearchSelector {
 public:
  OneStepSelector(OneStepTarget target, OneStepMove move) : target_(target), move_(move) {}
  SelectorKind kind() const override { return SelectorKind::kOneStep; }

  SearchPlan select(const SearchContext& ctx) override {
    check_context(ctx);
    const CompiledMap& map = ctx.map;
    // The value each candidate node is ranked by, per reading.
    score_.assign(map.node_count(), 0.0);
    is_destination_.assign(map.node_count(), 0);
    for (const Destination& d : map.destinations) is_destination_[d.node.index()] = 1;
    for (std::size_t k = 0; k < map.node_count(); ++k) {
      double v = ctx.belief[static_cast<Eigen::Index>(k)];
      if (target_ == OneStepTarget::kNeighbourhood) {
        // Neighbours the robot sees from k (O_k): standing there and looking
        // round clears the whole score, so the target cannot hold the robot.
        const std::vector<NodeId>& seen = map.visible_nodes[k];
        for (const Neighbor& nb : map.adjacency[k]) {
          if (map.edges[nb.edge.index()].human_passable && std::binary_search(seen.begin(), seen.end(), nb.node)) {
            v += ctx.belief[static_cast<Eigen::Index>(nb.node.index())];
          }
        }
      }
      score_[k] = v;
    }
    auto eligible = [&](NodeId a) { return target_ != OneStepTarget::kOffDestinations || !is_destination_[a.index()]; };
    // Most likely node overall, and most likely robot-reachable node.
    NodeId best, best_reachable;
    auto beats = [&](NodeId a, NodeId b) {
      if (!b.valid()) return true;
      const double pa = score_[a.index()];
      const double pb = score_[b.index()];
      if (pa != pb) return pa > pb;
      const float da = map.robot_distance(ctx.robot_node, a), db = map.robot_distance(ctx.robot_node, b);
      if (da != db) return da < db;
      return a < b;
    };
    for (std::size_t k = 0; k < map.node_count(); ++k) {
      const NodeId id(static_cast<std::int32_t>(k));
      if (!eligible(id)) continue;
      if (beats(id, best)) best = id;
      if (std::isfinite(map.robot_distance(ctx.robot_node, id)) && beats(id, best_reachable)) best_reachable = id;
    }
    if (!best.valid()) best = ctx.robot_node;  // every node a destination: stay
    const NodeId target =
        std::isfinite(map.robot_distance(ctx.robot_node, best)) || !best_reachable.valid() ? best : best_reachable;
    std::vector<NodeId> route = robot_route(map, ctx.robot_node, target);
    SearchPlan plan;
    plan.rotate_at_goal = false;
    if (route.size() >= 2 && move_ == OneStepMove::kTimeStep) {
      plan.route = std::move(route);
      plan.drive_steps = 1;
    } else if (route.size() >= 2) {
      plan.route = {route[0], route[1]};
    } else {
      plan.route = {ctx.robot_node};
      // Standing at the target: look around there, except in the edge reading
      // (before issue 15), which always stands on node positions. Between
      // nodes, or with a pooled target, the target can be the robot's own
      // node while its belief lies behind the robot, outside the cone: without
      // a turn the robot would wait there for good (seen on intel_lab).
      plan.rotate_at_goal = move_ != OneStepMove::kEdge || target_ != OneStepTarget::kNode;
    }
    return plan;
  }

 private:
  OneStepTarget target_;
  OneStepMove move_;
  std::vector<double> score_;         // per node, this selection
  std::vector<char> is_destination_;  // per node
};

// POMCP as a selector: one action per selection (an edge, or a turn where
// the robot stands). Between selections it tells the planner what the robot
// did and for how many steps; the person was not found meanwhile, or the
// search would have ended.
class PomcpSelector final : public SearchSelector {
 public:
  explicit PomcpSelector(const PomcpOptions& options) : options_(options) { check(options_); }
  SelectorKind kind() const override { return SelectorKind::kPomcp; }

  SearchPlan select(const SearchContext& ctx) override {
    check_context(ctx);
    if (!planner_ || map_ != &ctx.map) {
      map_ = &ctx.map;
      planner_ = std::make_unique<PomcpPlanner>(ctx.map, ctx.map.person, options_);
      planner_->reset(ctx.belief);
    } else {
      const double dt = step_seconds(ctx.map.parameters);
      const int steps = std::max(1, static_cast<int>(std::lround((ctx.time_s - last_time_s_) / dt)));
      planner_->update(last_from_, last_action_, steps, ctx.belief);
    }
    const PomcpAction action = planner_->decide(ctx.robot_node);
    last_from_ = ctx.robot_node;
    last_action_ = action;
    last_time_s_ = ctx.time_s;
    SearchPlan plan;
    if (action.observe) {
      plan.route = {ctx.robot_node};
      plan.rotate_at_goal = true;
    } else {
      plan.route = {ctx.robot_node, action.to};
      plan.rotate_at_goal = false;
    }
    return plan;
  }

 private:
  PomcpOptions options_;
  const CompiledMap* map_ = nullptr;
  std::unique_ptr<PomcpPlanner> planner_;
  NodeId last_from_;
  PomcpAction last_action_;
  double last_time_s_ = 0.0;
};

}  // namespace

const char* to_string(OneStepTarget target) {
  switch (target) {
    case OneStepTarget::kNode:
      return "node";
    case OneStepTarget::kNeighbourhood:
      return "neighbourhood";
    case OneStepTarget::kOffDestinations:
      return "off-destinations";
  }
  return "?";
}

OneStepTarget one_step_target_from_string(const std::string& name) {
  for (OneStepTarget t : {OneStepTarget::kNode, OneStepTarget::kNeighbourhood, OneStepTarget::kOffDestinations}) {
    if (name == to_string(t)) return t;
  }
  throw std::invalid_argument("unknown one-step target '" + name +
                              "' (expected node, neighbourhood or off-destinations)");
}

const char* to_string(OneStepMove move) {
  switch (move) {
    case OneStepMove::kTimeStep:
      return "time-step";
    case OneStepMove::kEdge:
      return "edge";
  }
  return "?";
}

OneStepMove one_step_move_from_string(const std::string& name) {
  for (OneStepMove m : {OneStepMove::kTimeStep, OneStepMove::kEdge}) {
    if (name == to_string(m)) return m;
  }
  throw std::invalid_argument("unknown one-step move '" + name + "' (expected time-step or edge)");
}

const char* to_string(SelectorKind kind) {
  switch (kind) {
    case SelectorKind::kGreedy:
      return "greedy";
    case SelectorKind::kOneStep:
      return "one-step";
    case SelectorKind::kLimited:
      return "limited";
    case SelectorKind::kFull:
      return "full";
    case SelectorKind::kPomcp:
      return "pomcp";
  }
  return "unknown";
}

SelectorKind selector_from_string(std::string_view name) {
  for (SelectorKind k : {SelectorKind::kGreedy, SelectorKind::kOneStep, SelectorKind::kLimited, SelectorKind::kFull,
                         SelectorKind::kPomcp}) {
    if (name == to_string(k)) return k;
  }
  throw std::invalid_argument("unknown search method '" + std::string(name) +
                              "' (expected greedy, one-step, limited, full or pomcp)");
}

std::unique_ptr<SearchSelector> make_selector(SelectorKind kind, const SelectorOptions& options) {
  switch (kind) {
    case SelectorKind::kGreedy:
      return std::make_unique<GreedySelector>();
    case SelectorKind::kOneStep:
      return std::make_unique<OneStepSelector>(options.one_step_target, options.one_step_move);
    case SelectorKind::kPomcp:
      return std::make_unique<PomcpSelector>(options.pomcp);
    case SelectorKind::kLimited:
    case SelectorKind::kFull:
      return std::make_unique<HmmSimulationSelector>(kind, options);
  }
  throw std::invalid_argument("make_selector: unknown selector kind");
}

int robot_steps_for(const CompiledMap& map, double distance_m) {
  if (!(distance_m > 0.0)) return 0;
  if (!std::isfinite(distance_m)) return std::numeric_limits<int>::max();
  const double steps = std::ceil(distance_m / map.parameters.graph.node_spacing_m - kStepSlack);
  return std::max(1, static_cast<int>(steps));
}

int rotation_steps(const CompiledMap& map) {
  const double rotate_s = map.parameters.robot.rotate_s;
  if (!(rotate_s > 0.0)) return 0;
  return std::max(1, static_cast<int>(std::ceil(rotate_s / step_seconds(map.parameters) - kStepSlack)));
}

std::vector<int> route_arrival_steps(const CompiledMap& map, const std::vector<NodeId>& route) {
  std::vector<int> steps;
  steps.reserve(route.size());
  double length_m = 0.0;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (i > 0) {
      const EdgeId e = robot_edge_between(map, route[i - 1], route[i]);
      // NOLINTNEXTLINE(bugprone-narrowing-conversions): clang-tidy 14 misreads infinity() in a conditional
      length_m += e.valid() ? map.edges[e.index()].length_m : std::numeric_limits<double>::infinity();
    }
    steps.push_back(robot_steps_for(map, length_m));
  }
  return steps;
}

double repetition_factor(const std::vector<std::vector<NodeId>>& observed_per_step) {
  std::vector<NodeId> seen;
  std::size_t total = 0;
  for (const auto& q : observed_per_step) {
    for (NodeId i : q) {
      ++total;
      if (std::find(seen.begin(), seen.end(), i) == seen.end()) seen.push_back(i);
    }
  }
  return total == 0 ? 1.0 : static_cast<double>(seen.size()) / static_cast<double>(total);
}

std::vector<CandidateScore> score_candidates(const SearchContext& context, SelectorKind kind,
                                             const SelectorOptions& options) {
  Scratch scratch;
  std::vector<CandidateScore> out;
  score_all(context, kind, options, scratch, out);
  return out;
}

}  // namespace foresight::search
