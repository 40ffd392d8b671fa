#pragma once
// The person's finer chain, the one PersonHmm lumps onto graph nodes
// (docs/finding.md, "HMM specification"): a state is "waiting at destination
// d" or "walking typical path p, having last passed its k-th node". Unlike
// the lumped node chain, it remembers which leg the person walks and in
// which direction, so a belief handed over from the particle filter keeps
// that knowledge while it is predicted (docs/assist.md, Eq. H2-legs).
//
// Its transitions are those the lumped matrix P is built from: a walking
// step of path p moves from k to k' with the walking-step probabilities; an
// arrival at the path's last node becomes a wait at its destination; a wait
// ends with probability 1 / wait_steps per step and starts each path out of
// the destination with its share of the destination transitions. With one
// speed class (the mean speed), lumping a belief proportional to the
// stationary masses μ within every node and predicting it gives exactly P's
// prediction of the lumped belief.
//
// With K speed classes, a walk starts in each class with probability 1 / K
// and keeps it to the destination, as the simulated person keeps the speed
// drawn for a leg: a filter over these states learns from two sightings how
// fast the person walks, and a prediction does not run ahead of a slow
// walker or behind a fast one.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight::search {

// One state of the finer chain: waiting at `destination` (path < 0), or
// walking person.paths[path] having last passed its node path_index. `mass`
// is its stationary share (all masses sum to 1); `node` the graph node it
// sits at.
struct FineState {
  std::int32_t path = -1;
  std::int32_t path_index = 0;
  std::int32_t destination = -1;
  NodeId node;
  double mass = 0.0;
  std::int32_t speed_class = 0;  // walking: which of the chain's speeds (0 when it has one)
};

// A belief over fine states, indexed like FineChain::states().
using FineBelief = Eigen::VectorXd;

class FineChain {
 public:
  FineChain() = default;
  // `transition` is F x F column-stochastic over `states` (PersonHmm::build
  // makes it); `node_count` the graph's node count; the sensor and range give
  // γ for negative observations, as in PersonHmm.
  FineChain(std::vector<FineState> states, const Eigen::SparseMatrix<double, Eigen::ColMajor>& transition,
            std::size_t node_count, std::size_t path_count, std::size_t destination_count,
            std::vector<Point2> node_positions, const SensorParameters& sensor, double range_m);

  bool empty() const { return states_.empty(); }
  std::size_t state_count() const { return states_.size(); }
  std::size_t node_count() const { return node_count_; }
  const std::vector<FineState>& states() const { return states_; }
  const Eigen::SparseMatrix<double, Eigen::ColMajor>& transition() const { return transition_; }

  // The stationary masses μ as a belief.
  FineBelief stationary() const;
  // The state of a person walking `path` in speed class `speed_class` with
  // its node `path_index` last passed: that state, else the nearest earlier
  // one of the path (steps may skip nodes), else its first; -1 when the path
  // has no state (zero weight) or the class is out of range.
  int walking_state(std::int32_t path, std::int32_t path_index, std::int32_t speed_class = 0) const;
  int speed_class_count() const { return static_cast<int>(walking_.size()); }
  // The state of waiting at `destination`; -1 when it has none.
  int waiting_state(std::int32_t destination) const;

  // One step of the chain: out = Q · belief, renormalised (`out` must not be
  // `belief`). std::invalid_argument for a belief of the wrong size.
  void predict_into(const FineBelief& belief, FineBelief& out) const;
  // Eq. 33 on fine states: every state at a node in `observed_nodes` is
  // scaled by that node's γ seen from `robot_position`; renormalised. A
  // negative observation that would leave no mass returns the belief
  // unchanged.
  FineBelief observe_negative(const FineBelief& belief, const std::vector<NodeId>& observed_nodes,
                              Point2 robot_position) const;
  // The node belief: Bel(i) = Σ of the states at node i (resized to the node count).
  void lump_into(const FineBelief& belief, Eigen::VectorXd& nodes) const;

 private:
  void check_size(const FineBelief& belief, const char* where) const;

  std::vector<FineState> states_;
  Eigen::SparseMatrix<double, Eigen::ColMajor> transition_;
  std::size_t node_count_ = 0;
  std::vector<std::vector<std::vector<int>>> walking_;  // per class, per path, per node index: the state or -1
  std::vector<int> waiting_;                            // per destination: the state or -1
  std::vector<Point2> node_positions_;
  SensorParameters sensor_;
  double range_m_ = 0.0;
};

}  // namespace foresight::search
