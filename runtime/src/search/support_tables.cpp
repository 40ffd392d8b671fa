// The selectors' tables for one map and model (support_tables.hpp).
#include "search/support_tables.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "search/eigen_sum_order.hpp"

namespace foresight::search::detail {
namespace {

// next[r] = Σ_e value[e] · prev[column[e]] over the rows [begin, end) of
// `Length` entries each (from 0: 0 + x is x), in the rows' order. Rows go in
// pairs whose entries are interleaved (pair_entries()): both lanes of a
// packed multiply and add are the scalar operations on one row each, in the
// same order, so the sums are the same bit for bit. An odd last row is
// stored plainly.
template <std::size_t Length>
void gather_rows(std::uint32_t begin, std::uint32_t end, const std::uint32_t* column, const double* value,
                 const double* prev, double* next) {
  const std::uint32_t* c = column;
  const double* v = value;
  std::uint32_t r = begin;
  for (; r + 1 < end; r += 2, c += 2 * Length, v += 2 * Length) {
#if defined(__SSE2__)
    __m128d acc = _mm_setzero_pd();
    if constexpr (Length > 0) {
      for (std::size_t e = 0; e < Length; ++e) {
        const __m128d p = _mm_loadh_pd(_mm_load_sd(prev + c[2 * e]), prev + c[2 * e + 1]);
        acc = _mm_add_pd(acc, _mm_mul_pd(_mm_loadu_pd(v + 2 * e), p));
      }
    }
    _mm_storeu_pd(next + r, acc);
#else
    double a0 = 0.0, a1 = 0.0;
    if constexpr (Length > 0) {
      for (std::size_t e = 0; e < Length; ++e) {
        a0 += v[2 * e] * prev[c[2 * e]];
        a1 += v[2 * e + 1] * prev[c[2 * e + 1]];
      }
    }
    next[r] = a0;
    next[r + 1] = a1;
#endif
  }
  if (r < end) {
    double acc = 0.0;
    if constexpr (Length > 0) {
      for (std::size_t e = 0; e < Length; ++e) acc += v[e] * prev[c[e]];
    }
    next[r] = acc;
  }
}

// Reorders the entries of each fixed-length group of rows [first, last) of
// `length` entries so that gather_rows reads a pair of rows entry by entry:
// pair q's entry e of its row j at 2 q length + 2 e + j from the group's start.
template <typename T>
void pair_entries(std::vector<T>& entries, std::size_t group_begin, std::size_t rows, std::size_t length) {
  if (length == 0 || rows < 2) return;
  std::vector<T> plain(entries.begin() + static_cast<std::ptrdiff_t>(group_begin),
                       entries.begin() + static_cast<std::ptrdiff_t>(group_begin + 2 * (rows / 2) * length));
  for (std::size_t q = 0; q < rows / 2; ++q) {
    for (std::size_t e = 0; e < length; ++e) {
      for (std::size_t j = 0; j < 2; ++j) {
        entries[group_begin + 2 * q * length + 2 * e + j] = plain[(2 * q + j) * length + e];
      }
    }
  }
}

template <std::size_t... L>
void gather_fixed(std::index_sequence<L...> /*lengths*/, const SupportTables& t, const double* prev, double* next) {
  (gather_rows<L>(t.length_start[L], t.length_start[L + 1], t.column.data() + t.row_start[t.length_start[L]],
                  t.value.data() + t.row_start[t.length_start[L]], prev, next),
   ...);
}

// Each node's rank along a Z-order (Morton) curve over its position in
// cells of one node spacing, ties by id.
std::vector<std::uint32_t> spatial_rank(const CompiledMap& m) {
  const std::size_t n = m.node_count();
  double x0 = 0.0, y0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x0 = i == 0 ? m.nodes[i].position.x_m : std::min(x0, m.nodes[i].position.x_m);
    y0 = i == 0 ? m.nodes[i].position.y_m : std::min(y0, m.nodes[i].position.y_m);
  }
  const double cell_m = m.parameters.graph.node_spacing_m > 0.0 ? m.parameters.graph.node_spacing_m : 1.0;
  auto spread = [](std::uint64_t v) {  // the low 32 bits of v to the even bits
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  };
  auto cell = [&](double v) {
    const double c = std::floor(v / cell_m);
    return static_cast<std::uint64_t>(std::isfinite(c) ? std::clamp(c, 0.0, 4294967295.0) : 0.0);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 q = m.nodes[i].position;
    keyed[i] = {spread(cell(q.x_m - x0)) | (spread(cell(q.y_m - y0)) << 1), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> rank(n);
  for (std::size_t r = 0; r < n; ++r) rank[keyed[r].second] = static_cast<std::uint32_t>(r);
  return rank;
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

  // Node ids carry no locality (neighbours are thousands apart on a floor):
  // the tables order nodes, sets and counts by a Z-order curve over the
  // nodes' positions instead, so that what a walk along a route reads lies
  // close together. Only where things are kept changes, not a number.
  const std::vector<std::uint32_t> place = spatial_rank(m);

  // Row lengths of P on D (every entry of a column on D lies on D), then D
  // grouped by them, in spatial order within a group.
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
  std::vector<std::uint32_t> by_place(n);
  for (std::size_t i = 0; i < n; ++i) by_place[place[i]] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t> next(length_start.begin(), length_start.end() - 1);
  for (std::uint32_t i : by_place) {
    if (!in[i]) continue;
    const std::uint32_t r = next[group(i)]++;
    nodes[r] = i;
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

  for (std::size_t fixed = 1; fixed <= kFixedLengths; ++fixed) {
    const std::size_t rows = length_start[fixed + 1] - length_start[fixed];
    if (rows == 0) continue;
    pair_entries(column, row_start[length_start[fixed]], rows, fixed);
    pair_entries(value, row_start[length_start[fixed]], rows, fixed);
  }

  // O_k in spatial order of k, a FOV set in that of the node it is driven from.
  std::vector<std::uint32_t> visible_order(by_place);
  std::vector<std::uint32_t> fov_order(m.fov_nodes.size());
  for (std::size_t s = 0; s < fov_order.size(); ++s) fov_order[s] = static_cast<std::uint32_t>(s);
  auto from = [&](std::uint32_t s) {
    const GraphEdge& e = m.edges[s / 2];
    return place[(s % 2 == 0 ? e.u : e.v).index()];
  };
  std::stable_sort(fov_order.begin(), fov_order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return from(a) < from(b); });
  auto store = [&](const std::vector<std::vector<NodeId>>& sets, const std::vector<std::uint32_t>& order,
                   SetTable& table) {
    table.range.assign(sets.size(), {0, 0, 0, 0, 0, 0});
    table.all.clear();
    table.on_d.clear();
    table.word.clear();
    table.mask.clear();
    std::vector<std::uint32_t> ranks;
    for (std::uint32_t s : order) {
      SetTable::Range& r = table.range[s];
      r.all_begin = static_cast<std::uint32_t>(table.all.size());
      r.d_begin = static_cast<std::uint32_t>(table.on_d.size());
      r.word_begin = static_cast<std::uint32_t>(table.word.size());
      ranks.clear();
      for (NodeId i : sets[s]) {
        table.all.push_back(place[i.index()]);
        ranks.push_back(place[i.index()]);
        if (local[i.index()] != kOutside) table.on_d.push_back(local[i.index()]);
      }
      std::sort(ranks.begin(), ranks.end());
      for (std::uint32_t q : ranks) {
        const std::uint64_t bit = std::uint64_t{1} << (q % 64);
        if (table.word.size() > r.word_begin && table.word.back() == q / 64) {
          table.mask.back() |= bit;
        } else {
          table.word.push_back(q / 64);
          table.mask.push_back(bit);
        }
      }
      r.all_end = static_cast<std::uint32_t>(table.all.size());
      r.d_end = static_cast<std::uint32_t>(table.on_d.size());
      r.word_end = static_cast<std::uint32_t>(table.word.size());
    }
  };
  store(m.visible_nodes, visible_order, visible);
  store(m.fov_nodes, fov_order, fov);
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

  arcs = robot_arcs(m);
  edge_u.resize(m.edges.size());
  edge_length_m.resize(m.edges.size());
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    edge_u[e] = static_cast<std::uint32_t>(m.edges[e].u.value);
    edge_length_m[e] = m.edges[e].length_m;
  }

  // `previous` was built for this map (the caller checks), possibly this very object.
  std::shared_ptr<const RobotRouteSteps> steps = previous != nullptr ? previous->route_steps : nullptr;
  std::shared_ptr<const RobotRouteForest> forest = previous != nullptr ? previous->route_forest : nullptr;
  route_steps = std::move(steps);
  route_forest = std::move(forest);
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
