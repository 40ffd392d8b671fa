#pragma once
// Private to the selectors: what `limited` and `full` derive from one map and
// person model before scoring (the public handle: selector_tables.hpp).
//
// The support D: the nodes that the occupation likelihood, the finer chain's
// states and the beliefs seen so far touch, closed under P. Every prediction
// of a belief on D stays on D, every other entry is an exact 0, and adding
// an exact 0 to a non-negative sum changes nothing: so predictions, their
// normalising sums (eigen_sum_order.hpp) and the sums over O_k and the FOV
// sets can leave the rest out and still give PersonHmm's numbers bit for
// bit. On find1 D is 78 of 272 nodes; on the 200 m floor, 2,273 of 14,553.
//
// P on D is kept by rows (compressed rows, structure of arrays), each row's
// entries in the order the column-major product adds into it, rows grouped
// by length so that each group is a loop of fixed trip count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

namespace foresight::search::detail {

struct SupportTables {
  static constexpr std::uint32_t kOutside = 0xffffffffu;
  static constexpr std::size_t kFixedLengths = 8;  // longer rows: one loop with a branch per entry

  // (Re)builds for `map` and `hmm` (sizes checked by the caller). D holds
  // the occupation likelihood's support, the fine states' nodes, the
  // support of `belief` (may be null) and the nodes of `previous` (may be
  // null, or this object: D then only grows).
  void build(const CompiledMap& map, const PersonHmm& hmm, const Belief* belief, const SupportTables* previous);
  // Built for these very objects (and sizes).
  bool fits(const CompiledMap& map, const PersonHmm& hmm) const;
  // Every non-zero entry of `belief` lies on D.
  bool holds(const Belief& belief) const;
  // PersonHmm::predict_into on D: `next` = P · `prev`, normalised by the
  // sum over all nodes that Eigen would take (positions in D, |D| each).
  void predict(const double* prev, double* next) const;

  // What the tables were built for.
  const CompiledMap* map = nullptr;
  const PersonHmm* hmm = nullptr;
  std::size_t node_count = 0, edge_count = 0, fine_count = 0;
  const double* transition_values = nullptr;

  // D in the order of its rows (by row length, then node id), each node's
  // position in D (kOutside off D), and the positions in the order Eigen's
  // sum adds them: by slot, ascending node id within a slot, slot s ending
  // at sum_end[s].
  std::vector<std::uint32_t> nodes;
  std::vector<std::uint32_t> local;
  std::vector<std::uint32_t> sum_order;
  std::vector<std::uint32_t> sum_end;
  // P on D: row r's entries at [row_start[r], row_start[r + 1]), columns as
  // positions in D; rows of length L from length_start[L] (L <= kFixedLengths;
  // the last group holds the longer rows).
  std::vector<std::uint32_t> row_start;
  std::vector<std::uint32_t> length_start;
  std::vector<std::uint32_t> column;
  std::vector<double> value;
  // O_k ∩ D and the FOV sets ∩ D as positions in D, in the sets' order
  // (CSR over k, and over 2 * edge + (from_u ? 0 : 1)).
  std::vector<std::uint32_t> visible_start, visible_local;
  std::vector<std::uint32_t> fov_start, fov_local;
  std::vector<std::uint32_t> fine_local;  // per fine state: its node's position in D
  // Eq. 39's intersections: junction nodes with >= 3 distinct robot-passable neighbours.
  std::vector<char> intersection;
};

}  // namespace foresight::search::detail
