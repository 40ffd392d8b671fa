#include "foresight/runtime/core/distance_rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {
namespace {

// Rows kept whatever the budget: a decision reads the robot's row and a few destinations'.
constexpr std::size_t kMinCachedRows = 4;
// More buckets than this (edges very short next to the longest): the heap instead.
constexpr std::size_t kMaxBuckets = 4096;

}  // namespace

DistanceRows::DistanceRows(const DistanceRows& other)
    : offset_(other.offset_),
      arcs_(other.arcs_),
      cache_bytes_(other.cache_bytes_),
      bucket_m_(other.bucket_m_),
      ring_(other.ring_) {}

DistanceRows& DistanceRows::operator=(const DistanceRows& other) {
  if (this == &other) return *this;
  std::lock_guard<std::mutex> lock(mutex_);
  offset_ = other.offset_;
  arcs_ = other.arcs_;
  cache_bytes_ = other.cache_bytes_;
  bucket_m_ = other.bucket_m_;
  ring_ = other.ring_;
  lru_.clear();
  index_.clear();
  return *this;
}

DistanceRows::DistanceRows(DistanceRows&& other) noexcept
    : offset_(std::move(other.offset_)),
      arcs_(std::move(other.arcs_)),
      cache_bytes_(other.cache_bytes_),
      bucket_m_(other.bucket_m_),
      ring_(other.ring_) {}

DistanceRows& DistanceRows::operator=(DistanceRows&& other) noexcept {
  if (this == &other) return *this;
  std::lock_guard<std::mutex> lock(mutex_);
  offset_ = std::move(other.offset_);
  arcs_ = std::move(other.arcs_);
  cache_bytes_ = other.cache_bytes_;
  bucket_m_ = other.bucket_m_;
  ring_ = other.ring_;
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
  double shortest_m = std::numeric_limits<double>::infinity(), longest_m = 0.0;
  for (const auto& arc : arcs_) {
    shortest_m = std::min(shortest_m, arc.second);
    longest_m = std::max(longest_m, arc.second);
  }
  bucket_m_ = 0.0;
  ring_ = 0;
  if (!arcs_.empty() && shortest_m > 0.0 && std::isfinite(longest_m)) {
    const double width_m = 0.5 * shortest_m;
    const double ring = std::ceil(longest_m / width_m) + 2.0;
    if (ring <= static_cast<double>(kMaxBuckets)) {
      bucket_m_ = width_m;
      ring_ = static_cast<std::size_t>(ring);
    }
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
  // Dijkstra in double, rounded to float at the end: the dense tables'
  // arithmetic. A label is the smallest left-to-right sum over the routes to
  // its node (x -> x + length only grows and keeps order), whatever order
  // nodes with final labels are settled in, so both queues give the same row.
  const std::size_t n = node_count();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  if (ring_ > 0) {
    dijkstra_buckets(source, dist);
  } else {
    dijkstra_heap(source, dist);
  }
  auto row = std::make_shared<std::vector<float>>(n, kUnreachable);
  for (std::size_t t = 0; t < n; ++t) {
    if (dist[t] < std::numeric_limits<double>::max()) (*row)[t] = static_cast<float>(dist[t]);
  }
  return row;
}

void DistanceRows::dijkstra_buckets(std::size_t source, std::vector<double>& dist) const {
  // Bucket b holds labels in [b w, (b + 1) w), w = half the shortest arc: an
  // arc leads at least two buckets on, so when b is the first non-empty one
  // its labels are final. Labels in the queue span at most the longest arc,
  // so ring_ buckets are reused in turn. Lowered labels leave stale entries.
  const std::size_t n = node_count();
  std::vector<char> settled(n, 0);
  std::vector<std::vector<std::uint32_t>> ring(ring_);
  auto bucket = [&](double label) { return static_cast<std::size_t>(label / bucket_m_); };
  dist[source] = 0.0;
  ring[0].push_back(static_cast<std::uint32_t>(source));
  std::size_t queued = 1;
  for (std::size_t current = 0; queued > 0; ++current) {
    std::vector<std::uint32_t>& entries = ring[current % ring_];
    for (std::size_t q = 0; q < entries.size(); ++q) {  // nothing is added to this bucket meanwhile
      const std::uint32_t u = entries[q];
      --queued;
      if (settled[u] || bucket(dist[u]) != current) continue;
      settled[u] = 1;
      const double d = dist[u];
      for (std::size_t i = offset_[u]; i < offset_[u + 1]; ++i) {
        const std::uint32_t v = arcs_[i].first;
        const double nd = d + arcs_[i].second;
        if (!(nd < dist[v])) continue;
        dist[v] = nd;
        ring[bucket(nd) % ring_].push_back(v);
        ++queued;
      }
    }
    entries.clear();
  }
}

void DistanceRows::dijkstra_heap(std::size_t source, std::vector<double>& dist) const {
  // An indexed 4-ary heap of (label, node) that lowers labels in place.
  const std::size_t n = node_count();
  constexpr std::uint32_t kNotQueued = 0xffffffffu;
  struct Entry {
    double label;
    std::uint32_t node;
  };
  std::vector<std::uint32_t> slot(n, kNotQueued);  // position in the heap
  std::vector<Entry> heap;
  auto place = [&](std::size_t i, const Entry& e) {
    heap[i] = e;
    slot[e.node] = static_cast<std::uint32_t>(i);
  };
  auto sift_up = [&](std::size_t i, Entry e) {
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(e.label < heap[parent].label)) break;
      place(i, heap[parent]);
      i = parent;
    }
    place(i, e);
  };
  auto sift_down = [&](Entry e) {
    const std::size_t size = heap.size();
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= size) break;
      std::size_t best = first;
      const std::size_t last = std::min(first + 4, size);
      for (std::size_t c = first + 1; c < last; ++c) {
        if (heap[c].label < heap[best].label) best = c;
      }
      if (!(heap[best].label < e.label)) break;
      place(i, heap[best]);
      i = best;
    }
    place(i, e);
  };
  dist[source] = 0.0;
  heap.push_back({0.0, static_cast<std::uint32_t>(source)});
  slot[source] = 0;
  while (!heap.empty()) {
    const Entry top = heap.front();
    const Entry tail = heap.back();
    heap.pop_back();
    if (!heap.empty()) sift_down(tail);
    const double d = top.label;
    for (std::size_t i = offset_[top.node]; i < offset_[top.node + 1]; ++i) {
      const std::uint32_t v = arcs_[i].first;
      const double nd = d + arcs_[i].second;
      if (!(nd < dist[v])) continue;  // also every settled node
      dist[v] = nd;
      if (slot[v] == kNotQueued) {
        heap.push_back({nd, v});
        sift_up(heap.size() - 1, {nd, v});
      } else {
        sift_up(slot[v], {nd, v});
      }
    }
  }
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
