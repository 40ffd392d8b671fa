// The person's finer chain (fine_chain.hpp); PersonHmm::build makes it.
#include "foresight/runtime/search/fine_chain.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/false_negative_model.hpp"
#include "search/sparse_product.hpp"

namespace foresight::search {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("FineChain: " + what); }

}  // namespace

FineChain::FineChain(std::vector<FineState> states, const Eigen::SparseMatrix<double, Eigen::ColMajor>& transition,
                     std::size_t node_count, std::size_t path_count, std::size_t destination_count,
                     std::vector<Point2> node_positions, const SensorParameters& sensor, double range_m)
    : states_(std::move(states)),
      transition_(transition),  // Eigen 3.4 SparseMatrix has no move constructor: one copy
      node_count_(node_count),
      walking_(1, std::vector<std::vector<int>>(path_count)),
      waiting_(destination_count, -1),
      node_positions_(std::move(node_positions)),
      sensor_(sensor),
      range_m_(range_m) {
  const auto f = static_cast<Eigen::Index>(states_.size());
  if (transition_.rows() != f || transition_.cols() != f) fail("the transition matrix is not F x F");
  if (node_positions_.size() != node_count_) fail("one position per node is needed");
  transition_.makeCompressed();
  for (std::size_t s = 0; s < states_.size(); ++s) {
    const FineState& x = states_[s];
    if (!x.node.valid() || x.node.index() >= node_count_) fail("a state's node is out of range");
    if (x.path < 0) {
      if (x.destination < 0 || static_cast<std::size_t>(x.destination) >= destination_count) {
        fail("a waiting state's destination is out of range");
      }
      waiting_[static_cast<std::size_t>(x.destination)] = static_cast<int>(s);
      continue;
    }
    if (static_cast<std::size_t>(x.path) >= path_count || x.path_index < 0)
      fail("a walking state's path is out of range");
    if (x.speed_class < 0) fail("a walking state's speed class is negative");
    if (walking_.size() <= static_cast<std::size_t>(x.speed_class)) {
      walking_.resize(static_cast<std::size_t>(x.speed_class) + 1, std::vector<std::vector<int>>(path_count));
    }
    std::vector<int>& row = walking_[static_cast<std::size_t>(x.speed_class)][static_cast<std::size_t>(x.path)];
    if (row.size() <= static_cast<std::size_t>(x.path_index))
      row.resize(static_cast<std::size_t>(x.path_index) + 1, -1);
    row[static_cast<std::size_t>(x.path_index)] = static_cast<int>(s);
  }
}

FineBelief FineChain::stationary() const {
  FineBelief b(static_cast<Eigen::Index>(states_.size()));
  for (std::size_t s = 0; s < states_.size(); ++s) b[static_cast<Eigen::Index>(s)] = states_[s].mass;
  return b;
}

int FineChain::walking_state(std::int32_t path, std::int32_t path_index, std::int32_t speed_class) const {
  if (speed_class < 0 || static_cast<std::size_t>(speed_class) >= walking_.size()) return -1;
  const std::vector<std::vector<int>>& paths = walking_[static_cast<std::size_t>(speed_class)];
  if (path < 0 || static_cast<std::size_t>(path) >= paths.size()) return -1;
  const std::vector<int>& row = paths[static_cast<std::size_t>(path)];
  if (row.empty()) return -1;
  for (std::int32_t k = std::min<std::int32_t>(path_index, static_cast<std::int32_t>(row.size()) - 1); k >= 0; --k) {
    if (row[static_cast<std::size_t>(k)] >= 0) return row[static_cast<std::size_t>(k)];
  }
  for (int s : row) {
    if (s >= 0) return s;
  }
  return -1;
}

int FineChain::waiting_state(std::int32_t destination) const {
  if (destination < 0 || static_cast<std::size_t>(destination) >= waiting_.size()) return -1;
  return waiting_[static_cast<std::size_t>(destination)];
}

void FineChain::check_size(const FineBelief& belief, const char* where) const {
  if (static_cast<std::size_t>(belief.size()) != states_.size()) {
    fail(std::string(where) + ": belief has " + std::to_string(belief.size()) + " entries for " +
         std::to_string(states_.size()) + " states");
  }
}

void FineChain::predict_into(const FineBelief& belief, FineBelief& out) const {
  check_size(belief, "predict");
  if (&out == &belief) fail("predict_into: the output must not be the input");
  detail::product_skipping_zeros(transition_, belief, out);  // a tracked belief covers few legs
  const double sum = out.sum();
  if (sum > 0.0) out /= sum;  // only rounding to undo; columns sum to 1
}

FineBelief FineChain::observe_negative(const FineBelief& belief, const std::vector<NodeId>& observed_nodes,
                                       Point2 robot_position) const {
  check_size(belief, "observe_negative");
  std::vector<double> gamma(node_count_, 1.0);
  for (NodeId node : observed_nodes) {
    if (!node.valid() || node.index() >= node_count_) fail("observe_negative: observed node id out of range");
    gamma[node.index()] =
        false_negative_probability(sensor_, range_m_, distance_m(node_positions_[node.index()], robot_position));
  }
  FineBelief posterior = belief;
  for (std::size_t s = 0; s < states_.size(); ++s)
    posterior[static_cast<Eigen::Index>(s)] *= gamma[states_[s].node.index()];
  const double remaining = posterior.sum();
  if (!(remaining > std::numeric_limits<double>::min()) || !std::isfinite(remaining)) return belief;
  return posterior / remaining;
}

void FineChain::lump_into(const FineBelief& belief, Eigen::VectorXd& nodes) const {
  check_size(belief, "lump");
  nodes.setZero(static_cast<Eigen::Index>(node_count_));
  for (std::size_t s = 0; s < states_.size(); ++s) {
    nodes[static_cast<Eigen::Index>(states_[s].node.index())] += belief[static_cast<Eigen::Index>(s)];
  }
}

}  // namespace foresight::search
