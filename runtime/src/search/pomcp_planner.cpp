// POMCP over the search graph (see pomcp_planner.hpp for the model).
#include "foresight/runtime/search/pomcp_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/false_negative_model.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::search {

void check(const PomcpOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("pomcp: " + what); };
  if (o.simulations < 1) fail("simulations must be >= 1");
  if (!(o.time_budget_ms >= 0.0) || !std::isfinite(o.time_budget_ms)) fail("time budget must be finite and >= 0 ms");
  if (o.particles < 1) fail("particles must be >= 1");
  if (o.horizon_steps < 1) fail("horizon must be >= 1 step");
  if (!(o.discount > 0.0 && o.discount <= 1.0)) fail("discount must be in (0, 1]");
  if (!(o.ucb_c >= 0.0) || !std::isfinite(o.ucb_c)) fail("UCB constant must be finite and >= 0");
  if (!(o.reinvigorate_share >= 0.0 && o.reinvigorate_share <= 1.0)) fail("reinvigorate share must be in [0, 1]");
}

namespace {

constexpr std::uint64_t kParticleStream = 1;
constexpr std::uint64_t kDecisionStream = 2;
constexpr std::uint64_t kUpdateStream = 3;

// One history node: the statistics of each action tried from it and the
// history node after that action and "not found".
struct TreeNode {
  struct Edge {
    PomcpAction action;
    int visits = 0;
    double value = 0.0;  // mean discounted return
    int child = -1;      // index into the tree
  };
  int visits = 0;
  std::vector<Edge> edges;  // empty until expanded
};

}  // namespace

struct PomcpPlanner::State {
  const CompiledMap* map;
  const PersonModel* model;
  PomcpOptions options;
  int rotate_steps = 0;
  std::vector<sim::PersonWalker> particles;
  std::vector<TreeNode> tree;
  int root = -1;
  std::int64_t decisions = 0;
  std::int64_t updates = 0;
  int last_simulations = 0;
  int reinvigorations = 0;
  std::vector<std::int32_t> rollout_order;  // destinations by particle mass, this decision

  std::vector<PomcpAction> actions(NodeId n) const {
    std::vector<PomcpAction> out{PomcpAction{true, NodeId()}};
    for (const Neighbor& nb : map->adjacency[n.index()]) {
      if (!map->edges[nb.edge.index()].robot_passable) continue;
      const PomcpAction a{false, nb.node};
      if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
    }
    std::sort(out.begin() + 1, out.end(), [](const PomcpAction& a, const PomcpAction& b) { return a.to < b.to; });
    return out;
  }

  EdgeId edge(NodeId from, NodeId to) const { return robot_edge_between(*map, from, to); }

  int steps(NodeId from, const PomcpAction& a) const {
    if (a.observe) return std::max(1, rotate_steps);
    const EdgeId e = edge(from, a.to);
    return e.valid() ? std::max(1, robot_steps_for(*map, map->edges[e.index()].length_m)) : 1;
  }

  // Whether the simulated sensor sees the walker on step k (0-based) of `a` from `from`.
  bool detects(const sim::PersonWalker& w, NodeId from, const PomcpAction& a, int k, int total, sim::Rng& rng) const {
    const NodeId p = w.node();
    if (!p.valid()) return false;
    const std::vector<NodeId>* seen = nullptr;
    Point2 robot = map->nodes[from.index()].position;
    if (a.observe) {
      seen = &map->visible_nodes[from.index()];
    } else {
      const EdgeId e = edge(from, a.to);
      if (!e.valid()) return false;
      seen = &map->fov_set(e, map->edges[e.index()].u == from);
      const Point2 to = map->nodes[a.to.index()].position;
      const double f = static_cast<double>(k + 1) / total;
      robot = Point2{robot.x_m + f * (to.x_m - robot.x_m), robot.y_m + f * (to.y_m - robot.y_m)};
    }
    if (!std::binary_search(seen->begin(), seen->end(), p)) return false;
    const double miss = false_negative_probability(map->parameters, distance_m(robot, w.position()));
    return rng.uniform01() >= miss;
  }

  NodeId after(NodeId from, const PomcpAction& a) const { return a.observe ? from : a.to; }

  // Plays `a` on `w`: the discounted return of its steps (from discount^t0)
  // and whether the person was found.
  double play(sim::PersonWalker& w, NodeId from, const PomcpAction& a, int& t, bool& found, sim::Rng& rng) const {
    const int total = steps(from, a);
    double ret = 0.0;
    for (int k = 0; k < total && t < options.horizon_steps; ++k) {
      w.step();
      if (detects(w, from, a, k, total, rng)) {
        found = true;
        return ret;
      }
      ret -= std::pow(options.discount, t);
      ++t;
    }
    return ret;
  }

  double rollout(sim::PersonWalker& w, NodeId robot, int t, sim::Rng& rng) const {
    double ret = 0.0;
    std::vector<char> turned(map->destinations.size(), 0);
    std::vector<std::int32_t> order = rollout_order;
    std::vector<NodeId> route;
    std::vector<EdgeId> edges;
    std::size_t pick = 0;
    while (t < options.horizon_steps) {
      // The next destination of the order not yet turned at and reachable.
      NodeId goal;
      for (; pick < order.size(); ++pick) {
        const std::int32_t d = order[pick];
        if (turned[static_cast<std::size_t>(d)]) continue;
        const NodeId n = map->destinations[static_cast<std::size_t>(d)].node;
        if (std::isfinite(map->robot_distance(robot, n))) {
          goal = n;
          turned[static_cast<std::size_t>(d)] = 1;
          break;
        }
      }
      bool found = false;
      if (!goal.valid()) {  // every destination turned at: keep looking round
        ret += play(w, robot, PomcpAction{true, NodeId()}, t, found, rng);
        if (found) return ret;
        continue;
      }
      robot_route(*map, robot, goal, route, edges);
      for (std::size_t i = 1; i < route.size() && t < options.horizon_steps; ++i) {
        ret += play(w, robot, PomcpAction{false, route[i]}, t, found, rng);
        if (found) return ret;
        robot = route[i];
      }
      ret += play(w, robot, PomcpAction{true, NodeId()}, t, found, rng);
      if (found) return ret;
      // Then the nearest destination not yet turned at.
      std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(pick), order.end(),
                       [&](std::int32_t a, std::int32_t b) {
                         return map->robot_distance(robot, map->destinations[static_cast<std::size_t>(a)].node) <
                                map->robot_distance(robot, map->destinations[static_cast<std::size_t>(b)].node);
                       });
    }
    return ret;
  }

  int new_node() {
    tree.push_back(TreeNode{});
    return static_cast<int>(tree.size()) - 1;
  }

  double simulate(sim::PersonWalker& w, NodeId robot, int node, int t, sim::Rng& rng) {
    if (t >= options.horizon_steps) return 0.0;
    TreeNode* h = &tree[static_cast<std::size_t>(node)];
    if (h->edges.empty()) {
      for (const PomcpAction& a : actions(robot)) h->edges.push_back(TreeNode::Edge{a, 0, 0.0, -1});
    }
    // UCB1; an untried action first, in action order.
    std::size_t best = 0;
    double best_score = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h->edges.size(); ++i) {
      const TreeNode::Edge& e = h->edges[i];
      const double score = e.visits == 0 ? std::numeric_limits<double>::infinity()
                                         : e.value + options.ucb_c * std::sqrt(std::log(h->visits + 1.0) / e.visits);
      if (score > best_score) {
        best_score = score;
        best = i;
      }
    }
    const PomcpAction a = h->edges[best].action;
    bool found = false;
    double ret = play(w, robot, a, t, found, rng);
    if (!found && t < options.horizon_steps) {
      int child = tree[static_cast<std::size_t>(node)].edges[best].child;
      const bool fresh = child < 0;
      if (fresh) {
        child = new_node();
        tree[static_cast<std::size_t>(node)].edges[best].child = child;
      }
      ret += fresh ? rollout(w, after(robot, a), t, rng) : simulate(w, after(robot, a), child, t, rng);
    }
    TreeNode& hn = tree[static_cast<std::size_t>(node)];  // the vector may have grown
    TreeNode::Edge& e = hn.edges[best];
    ++hn.visits;
    ++e.visits;
    e.value += (ret - e.value) / e.visits;
    return ret;
  }

  void draw_particles(const Belief& belief, std::size_t count, sim::Rng rng,
                      std::vector<sim::PersonWalker>& out) const {
    sim::PersonStartOptions start;
    start.node_likelihood.assign(belief.data(), belief.data() + belief.size());
    start.initial_wait = sim::InitialWait::kResidual;
    for (std::size_t i = 0; i < count; ++i) out.emplace_back(*map, *model, start, rng.split(i));
  }
};

PomcpPlanner::PomcpPlanner(const CompiledMap& map, const PersonModel& model, const PomcpOptions& options)
    : s_(std::make_unique<State>()) {
  check(options);
  if (map.adjacency.size() != map.node_count()) throw std::invalid_argument("pomcp: the map has no adjacency lists");
  s_->map = &map;
  s_->model = &model;
  s_->options = options;
  s_->rotate_steps = rotation_steps(map);
}

PomcpPlanner::~PomcpPlanner() = default;
PomcpPlanner::PomcpPlanner(PomcpPlanner&&) noexcept = default;
PomcpPlanner& PomcpPlanner::operator=(PomcpPlanner&&) noexcept = default;

void PomcpPlanner::reset(const Belief& belief) {
  if (static_cast<std::size_t>(belief.size()) != s_->map->node_count())
    throw std::invalid_argument("pomcp: the belief has the wrong size");
  s_->particles.clear();
  s_->draw_particles(belief, static_cast<std::size_t>(s_->options.particles),
                     sim::Rng(s_->options.seed).split(kParticleStream), s_->particles);
  s_->tree.clear();
  s_->root = -1;
}

void PomcpPlanner::update(NodeId from, const PomcpAction& action, int steps, const Belief& belief) {
  State& s = *s_;
  sim::Rng rng = sim::Rng(s.options.seed).split(kUpdateStream).split(static_cast<std::uint64_t>(s.updates++));
  const int total = s.steps(from, action);
  std::vector<sim::PersonWalker> kept;
  kept.reserve(s.particles.size());
  for (sim::PersonWalker& w : s.particles) {
    bool seen = false;
    for (int k = 0; k < steps && !seen; ++k) {
      w.step();
      seen = s.detects(w, from, action, std::min(k, total - 1), total, rng);
    }
    if (!seen) kept.push_back(std::move(w));
  }
  const auto want = static_cast<std::size_t>(s.options.particles);
  if (kept.size() < static_cast<std::size_t>(std::ceil(s.options.reinvigorate_share * static_cast<double>(want)))) {
    ++s.reinvigorations;
    s.draw_particles(belief, want - kept.size(), rng.split(1), kept);
  }
  s.particles = std::move(kept);
  // Tree reuse: the history after this action and "not found".
  int next = -1;
  if (s.root >= 0) {
    for (const TreeNode::Edge& e : s.tree[static_cast<std::size_t>(s.root)].edges) {
      if (e.action == action) next = e.child;
    }
  }
  s.root = next;
}

PomcpAction PomcpPlanner::decide(NodeId robot) {
  State& s = *s_;
  if (!robot.valid() || robot.index() >= s.map->node_count())
    throw std::invalid_argument("pomcp: robot node out of range");
  if (s.particles.empty()) throw std::logic_error("pomcp: decide() before reset()");
  sim::Rng rng = sim::Rng(s.options.seed).split(kDecisionStream).split(static_cast<std::uint64_t>(s.decisions++));
  if (s.root < 0) {
    s.tree.clear();
    s.root = s.new_node();
  }
  // Rollout order: destinations by the particles heading for or waiting at them.
  std::vector<double> mass(s.map->destinations.size(), 0.0);
  for (const sim::PersonWalker& w : s.particles) {
    const std::int32_t d = w.target_destination();
    if (d >= 0 && static_cast<std::size_t>(d) < mass.size()) mass[static_cast<std::size_t>(d)] += 1.0;
  }
  std::vector<std::int32_t> order(mass.size());
  for (std::size_t d = 0; d < order.size(); ++d) order[d] = static_cast<std::int32_t>(d);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return mass[static_cast<std::size_t>(a)] > mass[static_cast<std::size_t>(b)];
  });
  const auto started = std::chrono::steady_clock::now();
  int n = 0;
  for (;; ++n) {
    if (s.options.time_budget_ms > 0.0) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
      if (ms >= s.options.time_budget_ms) break;
    } else if (n >= s.options.simulations) {
      break;
    }
    sim::Rng sim_rng = rng.split(static_cast<std::uint64_t>(n));
    const std::size_t pick =
        static_cast<std::size_t>(sim_rng.uniform_int(0, static_cast<std::int64_t>(s.particles.size()) - 1));
    sim::PersonWalker w = s.particles[pick];
    w.reseed(sim_rng.split(1));
    s.rollout_order = order;
    s.simulate(w, robot, s.root, 0, sim_rng);
  }
  s.last_simulations = n;
  const TreeNode& root = s.tree[static_cast<std::size_t>(s.root)];
  PomcpAction best{true, NodeId()};
  double best_value = -std::numeric_limits<double>::infinity();
  for (const TreeNode::Edge& e : root.edges) {
    if (e.visits == 0) continue;
    if (e.value > best_value + 1e-12) {
      best_value = e.value;
      best = e.action;
    }
  }
  return best;
}

const std::vector<sim::PersonWalker>& PomcpPlanner::particles() const { return s_->particles; }
int PomcpPlanner::last_simulations() const { return s_->last_simulations; }
int PomcpPlanner::reinvigorations() const { return s_->reinvigorations; }
std::int64_t PomcpPlanner::decisions() const { return s_->decisions; }
int PomcpPlanner::action_steps(NodeId from, const PomcpAction& action) const { return s_->steps(from, action); }

}  // namespace foresight::search
