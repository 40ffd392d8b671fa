#pragma once
// The people-finding HMM (dissertation 6.3): one hidden state per graph node,
// a sparse column-stochastic transition matrix P learned from the person's
// typical paths, mean speed and waiting times, the occupation likelihood as
// the initial belief, prediction (Eq. 32) and the negative-observation update
// (Eq. 33). The model choices and their equations: docs/finding.md,
// "HMM specification".
//
// Model and data are separate (like GTSAM factors vs Values): a PersonHmm is
// an immutable model (const means thread-safe); a Belief is a plain vector the
// caller owns and passes through predict() / observe_negative().
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/false_negative_model.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/search/fine_chain.hpp"

namespace foresight::search {

// Bel(i) = probability that the person is near graph node i. Every Belief
// returned by PersonHmm is non-negative and sums to 1.
using Belief = Eigen::VectorXd;

// Column-major: column j is the distribution p(. | j) of the next node.
using TransitionMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor>;

// Result of a negative-observation update.
struct NegativeObservationUpdate {
  Belief belief;  // the normalised posterior; the prior itself when `degenerate`
  // Σ_i p(not detected | i) Bel(i): the probability of this negative
  // observation under the prior (1 when nothing was observed).
  double miss_likelihood = 1.0;
  // True when the observation would have left no mass anywhere (possible only
  // with a zero false-negative probability over all nodes that carry belief);
  // the prior is returned unchanged rather than a vector of zeros or NaNs.
  bool degenerate = false;
};

class PersonHmm {
 public:
  // Learns P and the occupation likelihood from the person model at the
  // clock dt = step_seconds(map.parameters); γ uses map.parameters.sensor and
  // robot.range_m. Throws std::invalid_argument when the model does not fit
  // the map (no destinations, node or destination indices out of range, a
  // path that does not start/end at its destinations' nodes, a negative path
  // weight or transition probability, a non-positive speed or clock).
  //
  // `speed_classes` K shapes only fine_chain(): the person walks each leg at
  // one of K speeds (fine_chain.hpp). P, the occupation likelihood and
  // fine_states() use the mean speed whatever K.
  static PersonHmm build(const CompiledMap& map, const PersonModel& person, int speed_classes = 1);

  // A model from a given transition matrix and initial belief (used by tests
  // and by loaders that stored P). `transition` must be N x N, non-negative,
  // every column summing to 1 (±1e-9); `occupation` of size N, non-negative,
  // summing to 1 (±1e-9; renormalised exactly); `node_positions` of size N.
  // Throws std::invalid_argument otherwise.
  static PersonHmm from_transition(TransitionMatrix transition, Belief occupation, std::vector<Point2> node_positions,
                                   const SensorParameters& sensor, double range_m);

  std::size_t node_count() const { return node_positions_.size(); }
  const TransitionMatrix& transition() const { return transition_; }
  // p(to | from), the entry P(to, from).
  double transition_probability(NodeId to, NodeId from) const;

  // Average fraction of time the person spends at each node (time walking
  // typical paths plus time waiting at destinations), normalised; the
  // stationary distribution of P. The simulator draws the start node from it.
  const Belief& occupation_likelihood() const { return occupation_; }
  // The fine states with positive mass, in build order (destinations, then
  // paths node by node); empty for a model made by from_transition(). What
  // an assist session's hand-off reads "which leg explains a node" from.
  const std::vector<FineState>& fine_states() const { return fine_states_; }
  // The finer chain itself (fine_chain.hpp): with one speed class its states
  // are fine_states() and it lumps onto P; with K classes, every walking
  // state comes once per class. Empty for a model made by from_transition().
  const FineChain& fine_chain() const { return fine_chain_; }
  // The initial belief of a search: the occupation likelihood.
  Belief initial_belief() const { return occupation_; }

  // Eq. 32: Bel_t(i) = Σ_j p(i | j) Bel_{t-1}(j). O(nnz(P)).
  Belief predict(const Belief& belief) const;
  // The same into a caller's vector (resized; `out` must not be `belief`),
  // for loops that predict many steps without allocating each one.
  void predict_into(const Belief& belief, Belief& out) const;
  // Bel_{t+1}, ..., Bel_{t+steps} (element 0 is one step ahead), as Algorithm 2
  // needs them. Empty for steps <= 0.
  std::vector<Belief> predict_steps(const Belief& belief, int steps) const;

  // Eq. 33 for a negative observation: every node in `observed_nodes` (the
  // FOV set, duplicates counted once) is scaled by γ_i, the false-negative
  // probability at its distance from `robot_position`; then renormalised.
  NegativeObservationUpdate observe_negative(const Belief& belief, const std::vector<NodeId>& observed_nodes,
                                             Point2 robot_position) const;
  // γ for `node` seen from `robot_position`.
  double false_negative_at(NodeId node, Point2 robot_position) const;

 private:
  PersonHmm(const TransitionMatrix& transition, Belief occupation, std::vector<Point2> node_positions,
            const SensorParameters& sensor, double range_m);
  void check_size(const Belief& belief, const char* where) const;

  TransitionMatrix transition_;
  Belief occupation_;
  std::vector<FineState> fine_states_;
  FineChain fine_chain_;
  std::vector<Point2> node_positions_;
  SensorParameters sensor_;
  double range_m_ = 0.0;
};

}  // namespace foresight::search
