// The people-finding HMM (dissertation 6.3).
// The model and its choices: docs/finding.md, "HMM specification".
#include "foresight/runtime/search/person_hmm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/map_validation.hpp"
#include "foresight/runtime/core/math.hpp"
#include "search/sparse_product.hpp"

namespace foresight::search {
namespace {

constexpr double kStochasticTolerance = 1e-9;

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("PersonHmm: " + what); }

bool finite_non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

void normalise(Belief& belief) {
  const double sum = belief.sum();
  if (sum > 0.0) belief /= sum;
}

// One outcome of a walking step: the path position (index into the path's
// node list) reached and its probability.
struct StepOutcome {
  std::size_t position;
  double probability;
};

// Eq. (W) above for the k-th node of a path with cumulative arc lengths `arc`.
std::vector<StepOutcome> walking_step(const std::vector<double>& arc, std::size_t k, double advance_m) {
  const std::size_t last = arc.size() - 1;
  const double x = arc[k] + advance_m;
  if (x >= arc[last]) return {{last, 1.0}};
  // First arc length > x is at index >= k+1 (arc[k] <= x) and <= last (x < arc[last]).
  const std::size_t r = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), x) - arc.begin()) - 1;
  const double f = (x - arc[r]) / (arc[r + 1] - arc[r]);
  std::vector<StepOutcome> out;
  if (f < 1.0) out.push_back({r, 1.0 - f});
  if (f > 0.0) out.push_back({r + 1, f});
  return out;
}

// Walks of `path` start at rate f_p = π_a · T'(a,b) · weight_p / Σ weight
// (0 for a path of no weight).
double path_flow(const TypicalPath& path, const std::vector<double>& walks,
                 const std::vector<std::vector<double>>& effective,
                 const std::vector<std::vector<double>>& pair_weight) {
  if (path.weight <= 0.0) return 0.0;
  return walks[path.from] * effective[path.from][path.to] * path.weight / pair_weight[path.from][path.to];
}

// One typical path walked `advance_m` per step (Eq. W), shared by the lumped
// chain and the finer chain: for each path node k that the walk passes
// (reach h_k > 0) calls visit(k, h_k, stay_k, outcomes), then carries h on
// to the nodes a step reaches. `nodes` receives the path's nodes (a one-node
// path, two destinations on one node, doubled: a zero-length walk); `arc`
// and `reach` are scratch.
template <typename Visit>
void walk_path(const CompiledMap& map, const TypicalPath& path, double advance_m, std::vector<NodeId>& nodes,
               std::vector<double>& arc, std::vector<double>& reach, Visit visit) {
  nodes = path.nodes;
  if (nodes.size() == 1) nodes.push_back(nodes.front());
  arc.assign(nodes.size(), 0.0);
  for (std::size_t k = 1; k < nodes.size(); ++k) arc[k] = arc[k - 1] + hop_length_m(map, nodes[k - 1], nodes[k]);
  reach.assign(nodes.size(), 0.0);
  reach[0] = 1.0;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if (reach[k] <= 0.0) continue;
    const std::vector<StepOutcome> outcomes = walking_step(arc, k, advance_m);
    double stay = 0.0;
    for (const StepOutcome& o : outcomes) {
      if (o.position == k) stay = o.probability;
    }
    visit(k, reach[k], stay, outcomes);
    const double expected_steps = reach[k] / (1.0 - stay);  // stay < 1 since advance_m > 0
    for (const StepOutcome& o : outcomes) {
      if (o.position != k) reach[o.position] += expected_steps * o.probability;
    }
  }
}

// The finer chain with `speed_classes` walking speeds (fine_chain.hpp): the
// person walks each leg at one speed, the midpoint of one of K equally
// likely bins of [speed_min, speed_max] (K = 1: the mean speed, the chain
// P lumps). States: the waits (one per destination), then per class, per
// path, per node passed. Masses: waiting π_a·W; walking (c, p, k):
// f_p / K · e_{c,p,k} (the walking-step recursion at class c's speed);
// normalised to sum to 1.
FineChain build_fine_chain(const CompiledMap& map, const PersonModel& person, const std::vector<double>& walks,
                           const std::vector<std::vector<double>>& effective,
                           const std::vector<std::vector<double>>& pair_weight, double wait_steps, double dt_s,
                           int speed_classes) {
  const std::size_t d = map.destinations.size();
  const HumanParameters& human = person.human;
  const auto classes = static_cast<std::size_t>(std::max(1, speed_classes));
  std::vector<double> advance_m(classes);
  for (std::size_t c = 0; c < classes; ++c) {
    const double speed = classes == 1
                             ? 0.5 * (human.speed_min_mps + human.speed_max_mps)
                             : human.speed_min_mps + (static_cast<double>(c) + 0.5) / static_cast<double>(classes) *
                                                         (human.speed_max_mps - human.speed_min_mps);
    advance_m[c] = std::max(speed * dt_s, 1e-9);  // a zero speed would never leave the node
  }
  std::vector<FineState> states;
  std::vector<int> wait_state(d, -1);
  for (std::size_t a = 0; a < d; ++a) {
    const double waiting = walks[a] * wait_steps;
    if (waiting <= 0.0) continue;
    wait_state[a] = static_cast<int>(states.size());
    states.push_back({-1, 0, static_cast<std::int32_t>(a), map.destinations[a].node, waiting, 0});
  }
  // Moves to resolve once every state exists: to (class, path, position), or
  // position -1 for the wait at the path's destination.
  struct Move {
    int from;
    std::size_t speed_class;
    std::size_t path;
    std::int32_t position;
    double probability;
  };
  std::vector<Move> moves;
  std::vector<std::vector<std::vector<int>>> walk_state(classes, std::vector<std::vector<int>>(person.paths.size()));
  std::vector<NodeId> nodes;
  std::vector<double> arc, reach;
  for (std::size_t c = 0; c < classes; ++c) {
    for (std::size_t pi = 0; pi < person.paths.size(); ++pi) {
      const TypicalPath& path = person.paths[pi];
      const double flow = path_flow(path, walks, effective, pair_weight);
      if (flow <= 0.0) continue;
      std::vector<int>& walk = walk_state[c][pi];
      walk.assign(std::max<std::size_t>(2, path.nodes.size()), -1);
      if (wait_state[path.from] >= 0) {
        moves.push_back({wait_state[path.from], c, pi, 0, flow / walks[path.from] / static_cast<double>(classes)});
      }
      walk_path(
          map, path, advance_m[c], nodes, arc, reach,
          [&](std::size_t k, double reach_k, double stay, const std::vector<StepOutcome>& outcomes) {
            const double occupancy = flow / static_cast<double>(classes) * reach_k / (1.0 - stay);
            if (!(occupancy > 0.0)) return;
            walk[k] = static_cast<int>(states.size());
            states.push_back({static_cast<std::int32_t>(pi), static_cast<std::int32_t>(k), path.to, nodes[k], occupancy,
                              static_cast<std::int32_t>(c)});
            for (const StepOutcome& o : outcomes) {
              const bool arrived = o.position + 1 == nodes.size();
              moves.push_back({walk[k], c, pi, arrived ? -1 : static_cast<std::int32_t>(o.position), o.probability});
            }
          });
    }
  }
  // A wait ends with probability 1 / W per step, shared among the paths out
  // of it by their flows; a move to a state that does not exist (impossible
  // for a validated model) keeps the person where they are.
  std::vector<double> exit_share(d, 0.0);
  for (const Move& m : moves) {
    const FineState& x = states[static_cast<std::size_t>(m.from)];
    if (x.path < 0) exit_share[static_cast<std::size_t>(x.destination)] += m.probability;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(moves.size() + d);
  for (std::size_t a = 0; a < d; ++a) {
    if (wait_state[a] < 0) continue;
    const double leave = exit_share[a] > 0.0 ? 1.0 / wait_steps : 0.0;
    triplets.emplace_back(wait_state[a], wait_state[a], 1.0 - leave);
  }
  for (const Move& m : moves) {
    const FineState& x = states[static_cast<std::size_t>(m.from)];
    const std::vector<int>& walk = walk_state[m.speed_class][m.path];
    int to = m.from;
    double p = m.probability;
    if (x.path < 0) {
      to = walk.empty() ? -1 : walk[0];
      p = m.probability / exit_share[static_cast<std::size_t>(x.destination)] / wait_steps;
    } else if (m.position < 0) {
      to = wait_state[person.paths[m.path].to];
    } else {
      to = walk[static_cast<std::size_t>(m.position)];
    }
    triplets.emplace_back(to >= 0 ? to : m.from, m.from, p);
  }
  double total = 0.0;
  for (const FineState& x : states) total += x.mass;
  for (FineState& x : states) x.mass /= total;
  const int f = static_cast<int>(states.size());
  Eigen::SparseMatrix<double, Eigen::ColMajor> transition(f, f);
  transition.setFromTriplets(triplets.begin(), triplets.end());
  transition.prune(0.0);
  std::vector<Point2> positions;
  positions.reserve(map.nodes.size());
  for (const GraphNode& node : map.nodes) positions.push_back(node.position);
  return FineChain(std::move(states), transition, map.nodes.size(), person.paths.size(), d, std::move(positions),
                   map.parameters.sensor, map.parameters.robot.range_m);
}

}  // namespace

PersonHmm::PersonHmm(const TransitionMatrix& transition, Belief occupation, std::vector<Point2> node_positions,
                     const SensorParameters& sensor, double range_m)
    : transition_(transition),  // Eigen 3.4 SparseMatrix has no move constructor: one copy
      occupation_(std::move(occupation)),
      node_positions_(std::move(node_positions)),
      sensor_(sensor),
      range_m_(range_m) {
  transition_.makeCompressed();  // predict_into reads the compressed arrays
}

PersonHmm PersonHmm::from_transition(TransitionMatrix transition, Belief occupation, std::vector<Point2> node_positions,
                                     const SensorParameters& sensor, double range_m) {
  const Eigen::Index n = static_cast<Eigen::Index>(node_positions.size());
  if (n == 0) fail("the graph has no nodes");
  if (transition.rows() != n || transition.cols() != n) {
    fail("transition matrix is " + std::to_string(transition.rows()) + " x " + std::to_string(transition.cols()) +
         ", expected " + std::to_string(n) + " x " + std::to_string(n));
  }
  if (occupation.size() != n) {
    fail("occupation likelihood has " + std::to_string(occupation.size()) + " entries, expected " + std::to_string(n));
  }
  transition.prune(0.0);
  transition.makeCompressed();
  for (Eigen::Index j = 0; j < n; ++j) {
    double sum = 0.0;
    for (TransitionMatrix::InnerIterator it(transition, j); it; ++it) {
      if (!finite_non_negative(it.value())) {
        fail("transition probability p(" + std::to_string(it.row()) + " | " + std::to_string(j) +
             ") is negative or not finite");
      }
      sum += it.value();
    }
    if (std::abs(sum - 1.0) > kStochasticTolerance) {
      fail("column " + std::to_string(j) + " of the transition matrix sums to " + std::to_string(sum) + ", not 1");
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!finite_non_negative(occupation[i]))
      fail("occupation likelihood of node " + std::to_string(i) + " is negative");
  }
  const double total = occupation.sum();
  if (std::abs(total - 1.0) > kStochasticTolerance) {
    fail("occupation likelihood sums to " + std::to_string(total) + ", not 1");
  }
  occupation /= total;
  for (double p : {sensor.false_negative_near, sensor.false_negative_far}) {
    if (!(p >= 0.0 && p <= 1.0)) fail("false-negative probability " + std::to_string(p) + " is outside [0, 1]");
  }
  if (!finite_non_negative(range_m)) fail("sensor range must be a non-negative number of metres");
  return PersonHmm(transition, std::move(occupation), std::move(node_positions), sensor, range_m);
}

PersonHmm PersonHmm::build(const CompiledMap& map, const PersonModel& person, int speed_classes) {
  if (speed_classes < 1) fail("speed_classes must be >= 1");
  const std::size_t n = map.nodes.size();
  const std::size_t d = map.destinations.size();
  if (n == 0) fail("the graph has no nodes");
  if (d == 0) fail("the map has no destinations");
  // Destinations, transitions and typical paths: the map's rules, one copy
  // of them (map_validation.hpp); throws MapInvariantError.
  validate_person_model(map, person);

  const double dt_s = step_seconds(map.parameters);
  const HumanParameters& human = person.human;
  const double speed_mps = 0.5 * (human.speed_min_mps + human.speed_max_mps);
  const double advance_m = speed_mps * dt_s;
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) fail("the step duration node_spacing_m / robot.speed_mps is not positive");
  if (!(std::isfinite(advance_m) && advance_m > 0.0)) fail("the person's mean speed is not positive");
  const double wait_s = std::max(0.0, 0.5 * (human.wait_min_s + human.wait_max_s));
  if (!std::isfinite(wait_s)) fail("the person's waiting time is not finite");
  const double wait_steps = std::max(1.0, wait_s / dt_s);

  // Sum the path weights per destination pair.
  std::vector<std::vector<double>> pair_weight(d, std::vector<double>(d, 0.0));
  for (std::size_t p = 0; p < person.paths.size(); ++p) {
    const TypicalPath& path = person.paths[p];
    pair_weight[path.from][path.to] += path.weight;
  }

  // T': the destination transitions that some typical path realises.
  std::vector<std::vector<double>> effective(d, std::vector<double>(d, 0.0));
  for (std::size_t a = 0; a < d; ++a) {
    double row = 0.0;
    for (std::size_t b = 0; b < d; ++b) {
      const double t = person.transition[a][b];
      if (pair_weight[a][b] > 0.0) effective[a][b] = t;
      row += effective[a][b];
    }
    if (row > 0.0) {
      for (double& t : effective[a]) t /= row;
    } else {
      effective[a][a] = 1.0;  // no way out: the person stays at this destination
    }
  }
  const std::vector<double> walks = stationary_distribution_l1(effective);

  // Fine-state occupancies μ and their transitions, lumped onto nodes.
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> mass(n, 0.0);
  std::vector<FineState> fine;
  for (std::size_t a = 0; a < d; ++a) {
    const std::size_t node = map.destinations[a].node.index();
    const double waiting = walks[a] * wait_steps;
    if (waiting <= 0.0) continue;
    // Waiting, and the first step out of waiting, both stay at the node.
    triplets.emplace_back(static_cast<int>(node), static_cast<int>(node), waiting);
    mass[node] += waiting;
    fine.push_back({-1, 0, static_cast<std::int32_t>(a), map.destinations[a].node, waiting});
  }
  std::vector<NodeId> nodes;
  std::vector<double> arc, reach;
  for (std::size_t pi = 0; pi < person.paths.size(); ++pi) {
    const TypicalPath& path = person.paths[pi];
    const double flow = path_flow(path, walks, effective, pair_weight);
    if (flow <= 0.0) continue;
    walk_path(
        map, path, advance_m, nodes, arc, reach,
        [&](std::size_t k, double reach_k, double stay, const std::vector<StepOutcome>& outcomes) {
          const double expected_steps = reach_k / (1.0 - stay);
          const double occupancy = flow * expected_steps;
          const int from = static_cast<int>(nodes[k].index());
          mass[nodes[k].index()] += occupancy;
          if (occupancy > 0.0) {
            fine.push_back({static_cast<std::int32_t>(pi), static_cast<std::int32_t>(k), path.to, nodes[k], occupancy});
          }
          for (const StepOutcome& o : outcomes) {
            triplets.emplace_back(static_cast<int>(nodes[o.position].index()), from, occupancy * o.probability);
          }
        });
  }

  // Divide each column by its mass; unoccupied nodes keep the person (never) there.
  const int size = static_cast<int>(n);
  TransitionMatrix lumped(size, size);
  lumped.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>> normalised;
  normalised.reserve(static_cast<std::size_t>(lumped.nonZeros()) + n);
  double total_mass = 0.0;
  for (int j = 0; j < size; ++j) {
    double column = 0.0;
    for (TransitionMatrix::InnerIterator it(lumped, j); it; ++it) column += it.value();
    if (column > 0.0) {
      for (TransitionMatrix::InnerIterator it(lumped, j); it; ++it) {
        normalised.emplace_back(static_cast<int>(it.row()), j, it.value() / column);
      }
    } else {
      normalised.emplace_back(j, j, 1.0);
    }
    total_mass += mass[static_cast<std::size_t>(j)];
  }
  TransitionMatrix transition(size, size);
  transition.setFromTriplets(normalised.begin(), normalised.end());
  transition.makeCompressed();

  Belief occupation(size);
  for (int j = 0; j < size; ++j) occupation[j] = mass[static_cast<std::size_t>(j)] / total_mass;

  std::vector<Point2> positions;
  positions.reserve(n);
  for (const GraphNode& node : map.nodes) positions.push_back(node.position);
  PersonHmm hmm = from_transition(transition, std::move(occupation), std::move(positions), map.parameters.sensor,
                                  map.parameters.robot.range_m);
  for (FineState& x : fine) x.mass /= total_mass;
  hmm.fine_states_ = std::move(fine);
  hmm.fine_chain_ = build_fine_chain(map, person, walks, effective, pair_weight, wait_steps, dt_s, speed_classes);
  return hmm;
}

double PersonHmm::transition_probability(NodeId to, NodeId from) const {
  if (!to.valid() || !from.valid() || to.index() >= node_count() || from.index() >= node_count()) {
    fail("transition_probability: node id out of range");
  }
  return transition_.coeff(to.value, from.value);
}

void PersonHmm::check_size(const Belief& belief, const char* where) const {
  if (static_cast<std::size_t>(belief.size()) != node_count()) {
    fail(std::string(where) + ": belief has " + std::to_string(belief.size()) + " entries for " +
         std::to_string(node_count()) + " nodes");
  }
}

Belief PersonHmm::predict(const Belief& belief) const {
  Belief next;
  predict_into(belief, next);
  return next;
}

void PersonHmm::predict_into(const Belief& belief, Belief& out) const {
  check_size(belief, "predict");
  if (&out == &belief) fail("predict_into: the output must not be the input");
  detail::product_skipping_zeros(transition_, belief, out);  // O(nnz(P)) at most
  normalise(out);                                            // only rounding to undo; columns sum to 1
}

std::vector<Belief> PersonHmm::predict_steps(const Belief& belief, int steps) const {
  std::vector<Belief> out;
  if (steps <= 0) return out;
  out.reserve(static_cast<std::size_t>(steps));
  out.push_back(predict(belief));
  for (int t = 1; t < steps; ++t) out.push_back(predict(out.back()));
  return out;
}

double PersonHmm::false_negative_at(NodeId node, Point2 robot_position) const {
  if (!node.valid() || node.index() >= node_count()) fail("false_negative_at: node id out of range");
  return false_negative_probability(sensor_, range_m_, distance_m(node_positions_[node.index()], robot_position));
}

NegativeObservationUpdate PersonHmm::observe_negative(const Belief& belief, const std::vector<NodeId>& observed_nodes,
                                                      Point2 robot_position) const {
  check_size(belief, "observe_negative");
  NegativeObservationUpdate out;
  Belief posterior = belief;
  std::vector<char> done(node_count(), 0);
  for (NodeId node : observed_nodes) {
    if (!node.valid() || node.index() >= node_count()) fail("observe_negative: observed node id out of range");
    if (done[node.index()]) continue;
    done[node.index()] = 1;
    posterior[node.value] *= false_negative_at(node, robot_position);
  }
  const double prior_mass = belief.sum();
  const double remaining = posterior.sum();
  if (!(remaining > std::numeric_limits<double>::min()) || !std::isfinite(remaining)) {
    out.belief = belief;
    out.miss_likelihood = 0.0;
    out.degenerate = true;
    return out;
  }
  out.miss_likelihood = prior_mass > 0.0 ? remaining / prior_mass : 1.0;
  out.belief = std::move(posterior);
  out.belief /= remaining;
  return out;
}

}  // namespace foresight::search
