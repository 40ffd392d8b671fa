// Search-location selectors (dissertation 6.4, baselines of 6.5.2).
// The selectors' specification and interpretations: docs/finding.md, "Selector specification";
// how `limited` and `full` reach the same numbers with less work: docs/finding.md, "Performance".
#include "foresight/runtime/search/search_selector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/route_tree.hpp"
#include "search/belief_horizon.hpp"

namespace foresight::search {
namespace {

using detail::BeliefHorizon;
using detail::SetTable;
using detail::SupportTables;

constexpr double kScoreTie = 1e-12;
constexpr double kStepSlack = 1e-4;  // fraction of a step forgiven by the ceil
// `limited` keeps every predicted step up to this size (L2-resident), and
// sweeps with two steps kept above it (building floors: megabytes).
constexpr double kWholeHorizonBytes = 256.0 * 1024.0;

// robot_steps_for's arithmetic, here so that the scoring loops inline it.
int steps_for(double distance_m, double spacing_m) {
  if (!(distance_m > 0.0)) return 0;
  if (!std::isfinite(distance_m)) return std::numeric_limits<int>::max();
  const double steps = std::ceil(distance_m / spacing_m - kStepSlack);
  return std::max(1, static_cast<int>(steps));
}

// Set bits of v; inline (the build targets plain x86-64, where
// __builtin_popcountll is a libgcc call).
int count_bits(std::uint64_t v) {
  v = v - ((v >> 1) & 0x5555555555555555ULL);
  v = (v & 0x3333333333333333ULL) + ((v >> 2) & 0x3333333333333333ULL);
  v = (v + (v >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<int>((v * 0x0101010101010101ULL) >> 56);
}

// l_k and its terms for every node of one decision, one array per field
// (index = node): CandidateScore without the routes, which only the chosen
// goal needs.
struct Scores {
  std::vector<char> candidate;
  std::vector<double> distance_m;
  std::vector<int> drive_steps, arrival_step;
  std::vector<double> goal_term, path_term, alpha, score;

  void resize(std::size_t n) {
    candidate.resize(n);
    distance_m.resize(n);
    drive_steps.resize(n);
    arrival_step.resize(n);
    goal_term.resize(n);
    path_term.resize(n);
    alpha.resize(n);
    score.resize(n);
  }
};

// A node of the depth-first walk along the route tree (score_tree): the
// running state of score_route() on arriving there.
struct Frame {
  NodeId node;
  std::size_t next_child;  // index into tree.children
  double length_m;         // route length to node
  int arrive;              // robot_steps_for(length_m); 0 at the root
  int shift;               // rotation steps added before arriving
  double observed_sum;
  long distinct, total;
  std::size_t undo_size;  // changed words pushed before this node's edge
  bool sole;              // one way in all along the route (route_tree.hpp)
};

// Buffers and tables reused from one decision to the next (one selector per
// episode: the same map and model each time).
struct Scratch {
  BeliefHorizon horizon;
  Scores scores;
  RouteTree tree;                          // built for this decision, unless the tables keep every node's
  const RouteTree* tree_in_use = nullptr;  // &tree, or the tables' tree of the robot node
  const char* plan_is_tree = nullptr;      // with the tables' tree: their verdicts (route_tree.hpp)
  std::vector<char> on_tree;               // full: scored by the tree walk
  std::vector<char> rotated;               // tree walk: the first step into the node rotated at its parent
  // Tree walk: the nodes observed on the way, a bit per spatial rank (all
  // clear between walks), and the words changed on the way with their
  // values before, to take back.
  std::vector<std::uint64_t> seen_bits;
  std::vector<Frame> stack;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> undo;
  std::vector<NodeId> route;  // one candidate's own route
  std::vector<EdgeId> route_edges;
  std::vector<int> arrive;
  std::vector<NodeId> rotate_at;
  std::vector<std::uint32_t> seen_stamp;
  std::uint32_t stamp = 0;
  std::vector<int> arrive_step;               // limited: J per node (0 for non-candidates)
  std::vector<std::uint32_t> by_steps_start;  // limited: candidates by J, counting sort
  std::vector<std::uint32_t> by_steps;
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

// Strict "a is a better goal than b": higher score, then nearer, then smaller id.
bool better(const Scores& s, std::size_t a, std::size_t b) {
  if (s.score[a] > s.score[b] + kScoreTie) return true;
  if (s.score[b] > s.score[a] + kScoreTie) return false;
  if (s.distance_m[a] != s.distance_m[b]) return s.distance_m[a] < s.distance_m[b];
  return a < b;
}

// What the robot sees at step τ of driving `edge` away from `node`: the
// edge's FOV set, or O_node when it turns there (`may_turn`: it just arrived
// at an intersection that is not the start) because that sees more (Eq. 39).
struct StepView {
  const SetTable* sets;  // the set seen: (*sets).range[set] (spatial ranks, support_tables.hpp)
  std::size_t set;
  double mass;  // predicted belief on it at τ
  bool turned;
  const SetTable::Range& range() const { return sets->range[set]; }
};

StepView step_view(const SupportTables& t, const SelectorOptions& options, BeliefHorizon& horizon, EdgeId edge,
                   NodeId node, bool may_turn, int tau) {
  const bool from_u = t.edge_u[edge.index()] == node.index();
  const std::size_t set = 2 * edge.index() + (from_u ? 0 : 1);
  StepView v{&t.fov, set, horizon.sum_fov(edge, from_u, tau), false};
  if (may_turn && t.intersection[node.index()]) {
    const double o = horizon.sum_visible(node, tau);
    if (o > options.rotation_gain_c * v.mass) v = {&t.visible, node.index(), o, true};
  }
  return v;
}

// The full version's terms of candidate k along its own route s.route /
// s.route_edges (already reconstructed); its rotations go to s.rotate_at.
void score_route(const CompiledMap& map, const SelectorOptions& options, int rotate_steps, BeliefHorizon& horizon,
                 Scratch& s, std::size_t k) {
  const SupportTables& t = horizon.tables();
  const std::vector<NodeId>& route = s.route;
  const std::vector<EdgeId>& edges = s.route_edges;
  const std::size_t last = route.size() - 1;
  std::vector<int>& arrive = s.arrive;
  arrive.resize(route.size());
  arrive[0] = 0;
  double length_m = 0.0;
  for (std::size_t i = 0; i < last; ++i) {
    length_m += t.edge_length_m[edges[i].index()];
    arrive[i + 1] = steps_for(length_m, map.parameters.graph.node_spacing_m);
  }
  const int J = std::max(1, arrive[last]);
  s.rotate_at.clear();

  if (++s.stamp == 0) {  // wrapped
    std::fill(s.seen_stamp.begin(), s.seen_stamp.end(), 0u);
    s.stamp = 1;
  }
  const std::uint32_t stamp = s.stamp;
  int shift = 0;
  double observed_sum = 0.0;
  long distinct = 0, total = 0;
  std::size_t i = 0;  // last route node reached by step δ
  for (int delta = 1; delta < J; ++delta) {
    while (i + 1 < last && arrive[i + 1] <= delta) ++i;
    const StepView v = step_view(t, options, horizon, edges[i], route[i], i >= 1 && arrive[i] == delta, delta + shift);
    if (v.turned) s.rotate_at.push_back(route[i]);
    observed_sum += v.mass;
    const SetTable::Range& r = v.range();
    total += r.all_end - r.all_begin;
    const std::uint32_t* all = v.sets->all.data();
    for (const std::uint32_t* n = all + r.all_begin; n != all + r.all_end;
         ++n) {  // Eq. 38: β_i = 1 the first time i is observed on this path
      std::uint32_t& seen = s.seen_stamp[*n];
      if (seen != stamp) {
        seen = stamp;
        ++distinct;
      }
    }
    if (v.turned) shift += rotate_steps;
  }
  Scores& out = s.scores;
  out.drive_steps[k] = J;
  out.alpha[k] = total > 0 ? static_cast<double>(distinct) / static_cast<double>(total) : 1.0;
  out.path_term[k] = J > 1 ? out.alpha[k] / static_cast<double>(J - 1) * observed_sum : 0.0;
  out.arrival_step[k] = J + shift;
  out.goal_term[k] = horizon.sum_visible(NodeId(static_cast<std::int32_t>(k)), out.arrival_step[k]);
  out.score[k] = out.goal_term[k] + out.path_term[k];
}

// The full version's terms of every candidate at once, along the robot's
// route tree (route_tree.hpp): a depth-first walk that drives each tree edge
// once. A candidate's terms depend only on its route, and the steps driven
// before reaching node x are the same on every route through x, so the walk
// carries score_route's running state (metres, rotation shift, observed sum,
// observed-set counts) down the tree and undoes it on the way back. Per route
// the additions are those of score_route, in its order, so the scores are the
// same numbers. Every candidate the tree reaches gets the tree route's
// terms; on_tree marks those whose plan route is the tree's for sure: all of
// them; with the tables' tree of the robot node, those their verdicts name;
// or with `sole_routes_only` (maps with dense tables, whose routes are
// robot_route()'s) those with one way in all along, the others being checked
// against robot_route() (or its tabled steps) afterwards.
void score_tree(const CompiledMap& map, const SelectorOptions& options, int rotate_steps, BeliefHorizon& horizon,
                bool sole_routes_only, bool all_terms, Scratch& s) {
  const SupportTables& t = horizon.tables();
  const RouteTree& tree = *s.tree_in_use;
  const std::size_t n = map.node_count();
  std::vector<std::uint64_t>& seen = s.seen_bits;
  if (seen.size() != n / 64 + 1) seen.assign(n / 64 + 1, 0);  // each walk takes its bits back
  s.on_tree.assign(n, 0);
  s.rotated.resize(n);
  Scores& out = s.scores;
  s.stack.clear();
  s.undo.clear();
  s.stack.push_back({tree.root, tree.child_offset[tree.root.index()], 0.0, 0, 0, 0.0, 0, 0, 0, true});
  while (!s.stack.empty()) {
    Frame& f = s.stack.back();
    if (f.next_child == tree.child_offset[f.node.index() + 1]) {
      while (s.undo.size() > f.undo_size) {  // leave: what the edge into f.node observed first
        seen[s.undo.back().first] = s.undo.back().second;
        s.undo.pop_back();
      }
      s.stack.pop_back();
      continue;
    }
    const NodeId child = tree.children[f.next_child++];
    const Frame parent = f;  // copy: push_back may move the stack
    const EdgeId edge = tree.parent_edge[child.index()];
    Frame next{child,
               tree.child_offset[child.index()],
               parent.length_m + t.edge_length_m[edge.index()],
               0,
               parent.shift,
               parent.observed_sum,
               parent.distinct,
               parent.total,
               s.undo.size(),
               parent.sole && tree.one_way_in[child.index()] != 0};
    next.arrive = steps_for(next.length_m, map.parameters.graph.node_spacing_m);
    const int J = std::max(1, next.arrive);
    char rotated = 0;
    // Steps driven on this edge: from arriving at the parent (step 1 at the
    // root) up to the step before arriving here (score_route's loop). Only
    // the first can turn.
    for (int delta = std::max(1, parent.arrive); delta < J; ++delta) {
      const StepView v = step_view(t, options, horizon, edge, parent.node,
                                   parent.node != tree.root && parent.arrive == delta, delta + next.shift);
      if (v.turned) rotated = 1;
      next.observed_sum += v.mass;
      const SetTable::Range& r = v.range();
      next.total += r.all_end - r.all_begin;
      const std::uint32_t* word = v.sets->word.data();
      const std::uint64_t* mask = v.sets->mask.data();
      for (std::uint32_t w = r.word_begin; w < r.word_end;
           ++w) {  // Eq. 38: β_i = 1 the first time i is observed on this path
        const std::uint64_t before = seen[word[w]];
        const std::uint64_t first = mask[w] & ~before;
        if (first == 0) continue;  // all seen before on this path (the usual case: views overlap)
        next.distinct += count_bits(first);
        s.undo.emplace_back(word[w], before);
        seen[word[w]] = before | first;
      }
      if (v.turned) next.shift += rotate_steps;
    }
    const std::size_t k = child.index();
    s.rotated[k] = rotated;
    if (out.candidate[k]) {
      const double alpha = next.total > 0 ? static_cast<double>(next.distinct) / static_cast<double>(next.total) : 1.0;
      const double path_term = J > 1 ? alpha / static_cast<double>(J - 1) * next.observed_sum : 0.0;
      const int arrival = J + next.shift;
      const double goal_term = horizon.sum_visible(child, arrival);
      out.score[k] = goal_term + path_term;
      if (all_terms) {  // select() needs the score alone: fewer cache lines written
        out.drive_steps[k] = J;
        out.alpha[k] = alpha;
        out.path_term[k] = path_term;
        out.arrival_step[k] = arrival;
        out.goal_term[k] = goal_term;
      }
      if (s.plan_is_tree != nullptr) {
        s.on_tree[k] = s.plan_is_tree[k];
      } else {
        s.on_tree[k] = !sole_routes_only || next.sole ? 1 : 0;
      }
    }
    s.stack.push_back(next);
  }
}

// Whether `route` over `edges` is the tree's route to its last node.
bool is_tree_route(const RouteTree& tree, const std::vector<NodeId>& route, const std::vector<EdgeId>& edges) {
  NodeId z = route.back();
  for (std::size_t i = route.size() - 1; i > 0; --i) {
    if (z != route[i] || tree.parent_edge[z.index()] != edges[i - 1]) return false;
    z = tree.parent[z.index()];
  }
  return z == tree.root && z == route[0];
}

// The intermediate rotations of the tree's route to k (score_tree's walk).
void tree_rotations(const RouteTree& tree, const std::vector<char>& rotated, NodeId k, std::vector<NodeId>& out) {
  out.clear();
  for (NodeId z = k; z != tree.root; z = tree.parent[z.index()]) {
    if (rotated[z.index()]) out.push_back(tree.parent[z.index()]);
  }
  std::reverse(out.begin(), out.end());
}

// Scores every node into s.scores (and, for `full`, s.tree / s.on_tree).
// `all_terms` false (select()): only candidate, distance_m and score are kept.
void score_all(const SearchContext& ctx, SelectorKind kind, const SelectorOptions& options, bool all_terms,
               Scratch& s) {
  if (kind != SelectorKind::kLimited && kind != SelectorKind::kFull) {
    throw std::invalid_argument(std::string("score_candidates: no l_k for selector '") + to_string(kind) + "'");
  }
  check_context(ctx);
  const CompiledMap& map = ctx.map;
  const std::size_t n = map.node_count();
  Scores& out = s.scores;
  out.resize(n);
  s.arrive_step.resize(n);
  const DistanceRow from_robot = map.robot_distances_from(ctx.robot_node);
  const double spacing_m = map.parameters.graph.node_spacing_m;
  BeliefHorizon& horizon = s.horizon;
  const SupportTables* shared = options.tables ? &options.tables->data() : nullptr;

  if (kind == SelectorKind::kLimited) {       // arrival = J, no path term (score_candidates fills those in)
    std::vector<int>& steps = s.arrive_step;  // J of the candidates whose O_k can see belief, else 0
    horizon.start(map, ctx.hmm, ctx.belief, ctx.fine_belief, shared);
    int last = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = from_robot[k];
      out.distance_m[k] = d;
      const bool candidate = k != ctx.robot_node.index() && std::isfinite(d);
      out.candidate[k] = candidate ? 1 : 0;
      out.score[k] = 0.0;
      const int J = candidate ? std::max(1, steps_for(d, spacing_m)) : 0;
      if (all_terms) out.drive_steps[k] = J;
      steps[k] = horizon.sees_belief(NodeId(static_cast<std::int32_t>(k))) ? J : 0;
      last = std::max(last, steps[k]);
    }
    const double horizon_bytes =
        static_cast<double>(horizon.tables().nodes.size()) * (last + 1.0) * static_cast<double>(sizeof(double));
    if (horizon_bytes <= kWholeHorizonBytes) {  // small: keep every step, score in node order
      for (std::size_t k = 0; k < n; ++k) {
        if (steps[k] > 0) out.score[k] = horizon.sum_visible(NodeId(static_cast<std::int32_t>(k)), steps[k]);
      }
    } else {
      // Large (a building floor: megabytes): one sweep over τ, the candidates
      // bucketed by J (counting sort), each scored when its step is
      // predicted; only two steps are kept. The same sums, in another order.
      horizon.keep_last_two();
      std::vector<std::uint32_t>& first = s.by_steps_start;  // J = j: by_steps[first[j] .. first[j + 1])
      first.assign(static_cast<std::size_t>(last) + 2, 0);
      for (std::size_t k = 0; k < n; ++k) ++first[static_cast<std::size_t>(steps[k]) + 1];
      for (std::size_t j = 1; j < first.size(); ++j) first[j] += first[j - 1];
      s.by_steps.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        s.by_steps[first[static_cast<std::size_t>(steps[k])]++] = static_cast<std::uint32_t>(k);
      }
      // first[j] is now where j + 1 starts; j = 0 (nothing to score) is left out.
      for (std::size_t j = 1, q = first[0]; j <= static_cast<std::size_t>(last); ++j) {
        for (; q < first[j]; ++q) {
          const std::uint32_t k = s.by_steps[q];
          out.score[k] = horizon.sum_visible(NodeId(static_cast<std::int32_t>(k)), static_cast<int>(j));
        }
      }
    }
    if (all_terms) {
      for (std::size_t k = 0; k < n; ++k) out.goal_term[k] = out.score[k];
    }
    return;
  }

  horizon.start(map, ctx.hmm, ctx.belief, ctx.fine_belief, shared);

  for (std::size_t k = 0; k < n; ++k) {
    out.distance_m[k] = from_robot[k];
    const bool candidate = k != ctx.robot_node.index() && std::isfinite(out.distance_m[k]);
    out.candidate[k] = candidate ? 1 : 0;
    out.score[k] = 0.0;
    if (all_terms) {
      out.drive_steps[k] = candidate ? std::max(1, steps_for(out.distance_m[k], spacing_m)) : 0;
      out.arrival_step[k] = 0;
      out.goal_term[k] = out.path_term[k] = 0.0;
      out.alpha[k] = 1.0;
    }
  }
  s.seen_stamp.resize(n, 0u);
  const int rotate_steps = rotation_steps(map);
  const RobotRouteForest* forest = horizon.tables().route_forest.get();
  if (forest != nullptr && forest->node_count == n) {
    s.tree_in_use = &forest->tree[ctx.robot_node.index()];
    s.plan_is_tree = forest->plan_is_tree.data() + ctx.robot_node.index() * n;
  } else {
    robot_route_tree_into(map, horizon.tables().arcs, ctx.robot_node, s.tree);
    s.tree_in_use = &s.tree;
    s.plan_is_tree = nullptr;
  }
  // Without dense tables the tree's routes are the plans' routes; with them,
  // robot_route()'s, which are the tree's wherever the route is the sole one.
  const bool dense = map.has_dense_distances();
  score_tree(map, options, rotate_steps, horizon, dense, all_terms, s);
  // robot_route()'s steps, when the shared tables hold them: the same test
  // without walking each route against its end's distance row.
  const RobotRouteSteps* steps = horizon.tables().route_steps.get();
  if (steps != nullptr && steps->node_count != n) steps = nullptr;
  const RobotArcs& arcs = horizon.tables().arcs;
  for (std::size_t k = 0; k < n; ++k) {
    if (!out.candidate[k] || s.on_tree[k]) continue;
    const NodeId node(static_cast<std::int32_t>(k));
    if (dense && steps != nullptr && s.plan_is_tree == nullptr && steps->gives_tree_route(arcs, s.tree, node)) {
      s.on_tree[k] = 1;  // score_tree gave this route's terms
      continue;
    }
    const bool found =
        dense && ((steps != nullptr && steps->route(arcs, ctx.robot_node, node, s.route, s.route_edges)) ||
                  robot_route(map, ctx.robot_node, node, s.route, s.route_edges));
    if (!found || s.route.size() < 2) {
      out.candidate[k] = 0;  // no route fits the distances: not drivable
      continue;
    }
    if (is_tree_route(*s.tree_in_use, s.route, s.route_edges)) {  // (with steps: only after a second try)
      s.on_tree[k] = 1;
      continue;
    }
    score_route(map, options, rotate_steps, horizon, s, k);
  }
}

// The route candidate k was scored on (into `route`) and, for `full`, its
// intermediate rotations; false when there is none.
bool scored_route(const SearchContext& ctx, SelectorKind kind, const SelectorOptions& options, Scratch& s,
                  std::size_t k, std::vector<NodeId>& route, std::vector<NodeId>& rotate_at) {
  const CompiledMap& map = ctx.map;
  const NodeId goal(static_cast<std::int32_t>(k));
  rotate_at.clear();
  if (kind == SelectorKind::kLimited) {
    // Without dense tables robot_route() needs the goal's distance row (a
    // Dijkstra); the robot's row gives the same route when it is the sole one.
    if (!map.has_dense_distances() &&
        sole_tree_route(map, s.horizon.tables().arcs, map.robot_distances_from(ctx.robot_node), ctx.robot_node, goal,
                        route)) {
      return true;
    }
    if (!robot_route(map, ctx.robot_node, goal, s.route, s.route_edges)) return false;
    route.assign(s.route.begin(), s.route.end());
    return route.size() >= 2;
  }
  if (s.on_tree[k]) {
    s.tree_in_use->route_to(goal, route);
    tree_rotations(*s.tree_in_use, s.rotated, goal, rotate_at);
    return route.size() >= 2;
  }
  if (!robot_route(map, ctx.robot_node, goal, s.route, s.route_edges) || s.route.size() < 2) return false;
  score_route(map, options, rotation_steps(map), s.horizon, s, k);  // again, for its rotations
  route = s.route;
  rotate_at = s.rotate_at;
  return true;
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
    score_all(ctx, kind_, options_, /*all_terms=*/false, scratch_);
    Scores& scores = scratch_.scores;
    const std::size_t n = scores.candidate.size();
    for (;;) {
      std::size_t best = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (scores.candidate[k] && (best == n || better(scores, k, best))) best = k;
      }
      if (best == n) return stay_plan(ctx.robot_node, true);
      SearchPlan plan;
      if (!scored_route(ctx, kind_, options_, scratch_, best, plan.route, plan.rotate_at)) {
        scores.candidate[best] = 0;  // not drivable after all; take the next best
        continue;
      }
      plan.rotate_at_goal = true;
      plan.score = scores.score[best];
      return plan;
    }
  }

 private:
  SelectorKind kind_;
  SelectorOptions options_;
  Scratch scratch_;  // reused buffers (one selector per episode)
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
  return steps_for(distance_m, map.parameters.graph.node_spacing_m);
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
  Scratch s;
  score_all(context, kind, options, /*all_terms=*/true, s);
  const Scores& scores = s.scores;
  std::vector<CandidateScore> out(scores.candidate.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    CandidateScore& c = out[k];
    c.node = NodeId(static_cast<std::int32_t>(k));
    c.candidate = scores.candidate[k] != 0;
    c.distance_m = scores.distance_m[k];
    c.drive_steps = scores.drive_steps[k];
    c.goal_term = scores.goal_term[k];
    c.score = scores.score[k];
    if (kind == SelectorKind::kLimited) {
      c.arrival_step = c.candidate ? c.drive_steps : 0;
      continue;  // path term 0, α 1, no route kept
    }
    c.arrival_step = scores.arrival_step[k];
    c.path_term = scores.path_term[k];
    c.alpha = scores.alpha[k];
    if (c.candidate) scored_route(context, kind, options, s, k, c.route, c.rotate_at);
  }
  return out;
}

}  // namespace foresight::search
