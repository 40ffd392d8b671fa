// The selectors' tables for one map and model (support_tables.hpp).
#include "search/support_tables.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "search/eigen_sum_order.hpp"

namespace foresight::search::detail {
namespace {

// next[r] = Σ_e value[e] · prev[column[e]] over the rows [begin, end) of
// `Length` entries each (from 0: 0 + x is x), in the rows' order.
template <std::size_t Length>
void gather_rows(std::uint32_t begin, std::uint32_t end, const std::uint32_t* column, const double* value,
                 const double* prev, double* next) {
  const std::uint32_t* c = column;
  const double* v = value;
  for (std::uint32_t r = begin; r < end; ++r, c += Length, v += Length) {
    double acc = 0.0;
    if constexpr (Length > 0) {
      for (std::size_t e = 0; e < Length; ++e) acc += v[e] * prev[c[e]];
    }
    next[r] = acc;
  }
}

template <std::size_t... L>
void gather_fixed(std::index_sequence<L...> /*lengths*/, const SupportTables& t, const double* prev, double* next) {
  (gather_rows<L>(t.length_start[L], t.length_start[L + 1], t.column.data() + t.row_start[t.length_start[L]],
                  t.value.data() + t.row_start[t.length_start[L]], prev, next),
   ...);
}

}  // namespace

bool SupportTables::fits(const CompiledMap& m, const PersonHmm& h) const {
  return map == &m && hmm == &h && node_count == m.node_count() && edge_count == m.edges.size() &&
         fine_count == h.fine_chain().state_count() && transition_values == h.transition().valuePtr();
}

bool SupportTables::holds(const Belief& belief) const {
  const double* p = belief.data();
  for (std::size_t i = 0; i < node_count; ++i) {
    if (p[i] != 0.0 && local[i] == kOutside) return false;
  }
  return true;
}

void SupportTables::build(const CompiledMap& m, const PersonHmm& h, const Belief* belief,
                          const SupportTables* previous) {
  const std::size_t n = m.node_count();
  // D: what carries belief now or on average, and where P can take it.
  std::vector<char> in(n, 0);
  std::vector<std::uint32_t> open;
  auto seed = [&](std::size_t i) {
    if (in[i]) return;
    in[i] = 1;
    open.push_back(static_cast<std::uint32_t>(i));
  };
  if (previous != nullptr && previous->node_count == n) {
    for (std::uint32_t i : previous->nodes) seed(i);
  }
  const Belief& occupation = h.occupation_likelihood();
  for (std::size_t i = 0; i < n; ++i) {
    if (occupation[static_cast<Eigen::Index>(i)] != 0.0) seed(i);
    if (belief != nullptr && (*belief)[static_cast<Eigen::Index>(i)] != 0.0) seed(i);
  }
  for (const FineState& x : h.fine_chain().states()) seed(x.node.index());
  const TransitionMatrix& p = h.transition();
  const int* outer = p.outerIndexPtr();
  const int* inner = p.innerIndexPtr();
  const double* entry = p.valuePtr();
  for (std::size_t q = 0; q < open.size(); ++q) {
    const std::uint32_t j = open[q];
    for (int k = outer[j]; k < outer[j + 1]; ++k) seed(static_cast<std::size_t>(inner[k]));
  }

  // Row lengths of P on D (every entry of a column on D lies on D), then D
  // grouped by them, ascending ids within a group.
  std::vector<std::uint32_t> length(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    if (!in[j]) continue;
    for (int k = outer[j]; k < outer[j + 1]; ++k) ++length[static_cast<std::size_t>(inner[k])];
  }
  auto group = [&](std::size_t i) { return std::min<std::size_t>(length[i], kFixedLengths + 1); };
  length_start.assign(kFixedLengths + 3, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i]) ++length_start[group(i) + 1];
  }
  for (std::size_t g = 0; g + 1 < length_start.size(); ++g) length_start[g + 1] += length_start[g];
  const std::size_t size = length_start.back();
  nodes.resize(size);
  local.assign(n, kOutside);
  std::vector<std::uint32_t> next(length_start.begin(), length_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!in[i]) continue;
    const std::uint32_t r = next[group(i)]++;
    nodes[r] = static_cast<std::uint32_t>(i);
    local[i] = r;
  }
  sum_end.assign(EigenOrderSum::kSlots, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i]) ++sum_end[EigenOrderSum::slot(i, n)];
  }
  for (std::size_t g = 1; g < sum_end.size(); ++g) sum_end[g] += sum_end[g - 1];
  next.assign(EigenOrderSum::kSlots, 0);
  for (std::size_t g = 1; g < next.size(); ++g) next[g] = sum_end[g - 1];
  sum_order.resize(size);
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i]) sum_order[next[EigenOrderSum::slot(i, n)]++] = local[i];
  }

  // The rows: columns visited in ascending order fill each row in the order
  // the column-major product adds into it.
  row_start.assign(size + 1, 0);
  for (std::size_t r = 0; r < size; ++r) row_start[r + 1] = row_start[r] + length[nodes[r]];
  column.resize(row_start[size]);
  value.resize(row_start[size]);
  next.assign(row_start.begin(), row_start.end() - 1);
  for (std::size_t j = 0; j < n; ++j) {
    if (!in[j]) continue;
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const std::uint32_t at = next[local[static_cast<std::size_t>(inner[k])]]++;
      column[at] = local[j];
      value[at] = entry[k];
    }
  }

  auto restrict_sets = [&](const std::vector<std::vector<NodeId>>& sets, std::vector<std::uint32_t>& start,
                           std::vector<std::uint32_t>& on_d) {
    start.assign(sets.size() + 1, 0);
    on_d.clear();
    for (std::size_t s = 0; s < sets.size(); ++s) {
      for (NodeId i : sets[s]) {
        if (local[i.index()] != kOutside) on_d.push_back(local[i.index()]);
      }
      start[s + 1] = static_cast<std::uint32_t>(on_d.size());
    }
  };
  restrict_sets(m.visible_nodes, visible_start, visible_local);
  restrict_sets(m.fov_nodes, fov_start, fov_local);
  fine_local.clear();
  for (const FineState& x : h.fine_chain().states()) fine_local.push_back(local[x.node.index()]);

  intersection.assign(n, 0);
  std::vector<NodeId> seen;
  for (std::size_t k = 0; k < n; ++k) {
    seen.clear();
    for (const Neighbor& nb : m.adjacency[k]) {
      if (!m.edges[nb.edge.index()].robot_passable) continue;
      if (std::find(seen.begin(), seen.end(), nb.node) == seen.end()) seen.push_back(nb.node);
    }
    intersection[k] = m.nodes[k].kind == NodeKind::kJunction && seen.size() >= 3 ? 1 : 0;
  }

  map = &m;
  hmm = &h;
  node_count = n;
  edge_count = m.edges.size();
  fine_count = h.fine_chain().state_count();
  transition_values = p.valuePtr();
}

void SupportTables::predict(const double* prev, double* next) const {
  const std::size_t size = nodes.size();
  gather_fixed(std::make_index_sequence<kFixedLengths + 1>(), *this, prev, next);
  for (std::uint32_t r = length_start[kFixedLengths + 1]; r < size; ++r) {  // the long rows
    double acc = 0.0;
    for (std::uint32_t e = row_start[r]; e < row_start[r + 1]; ++e) acc += value[e] * prev[column[e]];
    next[r] = acc;
  }
  std::array<double, EigenOrderSum::kSlots> slots{};
  for (std::size_t g = 0, q = 0; g < slots.size(); ++g) {
    double acc = 0.0;
    for (; q < sum_end[g]; ++q) acc += next[sum_order[q]];
    slots[g] = acc;
  }
  const double sum = EigenOrderSum::total(slots);
  if (sum > 0.0 && sum != 1.0) {  // PersonHmm's normalise; x / 1 is x
    for (std::size_t r = 0; r < size; ++r) next[r] /= sum;
  }
}

}  // namespace foresight::search::detail
