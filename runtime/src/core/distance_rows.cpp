#include "foresight/runtime/core/distance_rows.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {
namespace {

// Rows kept whatever the budget: a decision reads the robot's row and a few destinations'.
constexpr std::size_t kMinCachedRows = 4;

}  // namespace

DistanceRows::DistanceRows(const DistanceRows& other)
    : offset_(other.offset_), arcs_(other.arcs_), cache_bytes_(other.cache_bytes_) {}

DistanceRows& DistanceRows::operator=(const DistanceRows& other) {
  if (this == &other) return *this;
  std::lock_guard<std::mutex> lock(mutex_);
  offset_ = other.offset_;
  arcs_ = other.arcs_;
  cache_bytes_ = other.cache_bytes_;
  lru_.clear();
  index_.clear();
  return *this;
}

DistanceRows::DistanceRows(DistanceRows&& other) noexcept
    : offset_(std::move(other.offset_)), arcs_(std::move(other.arcs_)), cache_bytes_(other.cache_bytes_) {}

DistanceRows& DistanceRows::operator=(DistanceRows&& other) noexcept {
  if (this == &other) return *this;
  std::lock_guard<std::mutex> lock(mutex_);
  offset_ = std::move(other.offset_);
  arcs_ = std::move(other.arcs_);
  cache_bytes_ = other.cache_bytes_;
  lru_.clear();
  index_.clear();
  return *this;
}

void DistanceRows::rebuild(std::size_t node_count, const std::vector<GraphEdge>& edges, Traveller who) {
  std::lock_guard<std::mutex> lock(mutex_);
  lru_.clear();
  index_.clear();
  offset_.assign(node_count + 1, 0);
  auto usable = [&](const GraphEdge& e) {
    return (who == Traveller::kRobot ? e.robot_passable : e.human_passable) && e.u.index() < node_count &&
           e.v.index() < node_count;
  };
  for (const GraphEdge& e : edges) {
    if (!usable(e)) continue;
    ++offset_[e.u.index() + 1];
    ++offset_[e.v.index() + 1];
  }
  for (std::size_t k = 0; k < node_count; ++k) offset_[k + 1] += offset_[k];
  arcs_.assign(offset_[node_count], {0, 0.0});
  std::vector<std::size_t> fill(offset_.begin(), offset_.end() - 1);
  for (const GraphEdge& e : edges) {
    if (!usable(e)) continue;
    arcs_[fill[e.u.index()]++] = {static_cast<std::uint32_t>(e.v.index()), e.length_m};
    arcs_[fill[e.v.index()]++] = {static_cast<std::uint32_t>(e.u.index()), e.length_m};
  }
}

void DistanceRows::set_cache_bytes(std::int64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  cache_bytes_ = bytes;
  lru_.clear();
  index_.clear();
}

std::uint64_t DistanceRows::rows_computed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_computed_;
}

DistanceRows::Row DistanceRows::cached(std::size_t source) const {
  const auto it = index_.find(source);
  if (it == index_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->second;
}

DistanceRows::Row DistanceRows::insert(std::size_t source, Row row) const {
  if (Row existing = cached(source)) return existing;  // another thread computed it meanwhile
  const std::size_t n = std::max<std::size_t>(1, node_count());
  const auto budget_rows =
      static_cast<std::size_t>(std::max<std::int64_t>(0, cache_bytes_) / static_cast<std::int64_t>(n * sizeof(float)));
  const std::size_t capacity = std::max(kMinCachedRows, budget_rows);
  while (lru_.size() >= capacity) {
    index_.erase(lru_.back().first);
    lru_.pop_back();
  }
  lru_.emplace_front(source, row);
  index_[source] = lru_.begin();
  ++rows_computed_;
  return row;
}

DistanceRows::Row DistanceRows::compute(std::size_t source) const {
  // Dijkstra in double, rounded to float at the end: the dense tables' arithmetic.
  const std::size_t n = node_count();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    for (std::size_t i = offset_[u]; i < offset_[u + 1]; ++i) {
      const std::size_t v = arcs_[i].first;
      const double nd = d + arcs_[i].second;
      if (nd < dist[v]) {
        dist[v] = nd;
        open.push({nd, v});
      }
    }
  }
  auto row = std::make_shared<std::vector<float>>(n, kUnreachable);
  for (std::size_t t = 0; t < n; ++t) {
    if (dist[t] < std::numeric_limits<double>::max()) (*row)[t] = static_cast<float>(dist[t]);
  }
  return row;
}

DistanceRow DistanceRows::from(NodeId source) const {
  const std::size_t s = source.index();
  if (!source.valid() || s >= node_count()) {
    throw std::out_of_range("distance rows: node " + std::to_string(source.value) + " outside the " +
                            std::to_string(node_count()) +
                            "-node graph (no dense table, and rebuild_adjacency() not called?)");
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Row row = cached(s)) return DistanceRow(row->data(), row);
  }
  Row row = compute(s);  // outside the lock: the other thread keeps answering from the cache
  std::lock_guard<std::mutex> lock(mutex_);
  row = insert(s, std::move(row));
  return DistanceRow(row->data(), row);
}

float DistanceRows::distance(NodeId a, NodeId b) const {
  if (!a.valid() || a.index() >= node_count()) return from(a)[b];  // throws the message
  if (!b.valid() || b.index() >= node_count()) return from(b)[a];
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (Row row = cached(a.index())) return (*row)[b.index()];
    if (Row row = cached(b.index())) return (*row)[a.index()];
  }
  return from(a)[b];
}

}  // namespace foresight
