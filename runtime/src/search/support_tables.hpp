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
#include <memory>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/route_tree.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

namespace foresight::search::detail {

// A family of node sets (O_k, or the FOV sets), each kept three ways: in
// full as the nodes' spatial ranks (for the repetition counts of Eq. 38),
// the same as 64-bit words of a bitset over the ranks (word index and mask,
// ascending: the route tree's distinct counts, a few words per set since
// nearby nodes have nearby ranks), and restricted to D as positions in D
// (for the sums), each in the set's own order. The sets are stored in an
// order of their own; set s's ranges are range[s], in one cache line.
struct SetTable {
  struct Range {
    std::uint32_t all_begin, all_end;    // into all
    std::uint32_t d_begin, d_end;        // into on_d
    std::uint32_t word_begin, word_end;  // into word and mask
  };
  std::vector<Range> range;
  std::vector<std::uint32_t> all;
  std::vector<std::uint32_t> on_d;
  std::vector<std::uint32_t> word;  // rank / 64
  std::vector<std::uint64_t> mask;  // bit rank % 64 of each rank in the set with that word
};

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
  // the last group holds the longer rows). Within a group of fixed length the
  // rows go in pairs with their entries interleaved (support_tables.cpp,
  // pair_entries), so row_start bounds the pair, not the row.
  std::vector<std::uint32_t> row_start;
  std::vector<std::uint32_t> length_start;
  std::vector<std::uint32_t> column;
  std::vector<double> value;
  // O_k (indexed by k) and the FOV sets (by 2 * edge + (from_u ? 0 : 1)).
  SetTable visible, fov;
  std::vector<std::uint32_t> fine_local;  // per fine state: its node's position in D
  // Eq. 39's intersections: junction nodes with >= 3 distinct robot-passable neighbours.
  std::vector<char> intersection;
  // The map as the tree walk reads it, in flat arrays: robot arcs; each
  // edge's u and length.
  RobotArcs arcs;
  std::vector<std::uint32_t> edge_u;
  std::vector<double> edge_length_m;
  // robot_route()'s steps (route_tree.hpp) on maps with dense tables, built
  // by SelectorTables alone (|nodes|^2 work, once per map) and kept by the
  // rebuilds that start from them; null: `full` asks robot_route().
  std::shared_ptr<const RobotRouteSteps> route_steps;
  // Every robot node's route tree and verdicts (route_tree.hpp), where they
  // fit in SelectorTables' budget; the same ownership. Null: one tree per decision.
  std::shared_ptr<const RobotRouteForest> route_forest;
};

}  // namespace foresight::search::detail
