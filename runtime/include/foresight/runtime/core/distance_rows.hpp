#pragma once
// Shortest-path distances from one node to every node, computed on demand
// (single-source Dijkstra over the edges one traveller may use) and kept in a
// bounded least-recently-used cache. This is how a map too large for dense
// N x N tables answers distance queries exactly (docs/artifact-format.md,
// "Distances"): the artifact then stores only what is linear in the graph.
//
// Exactness: Dijkstra accumulates in double and rounds each distance to float
// once, as the compiler's dense tables do (planning/routes/distance_tables.hpp,
// Boost.Graph's dijkstra_shortest_paths), so a row computed here equals the
// table's row bit for bit. The runtime links Eigen and the standard library
// only, hence a Dijkstra of its own rather than Boost.Graph's: with buckets
// half the shortest edge wide (Dial's queue: no edge leads from a bucket into
// itself, so a bucket's nodes are final in any order), or an indexed 4-ary
// heap when edges are too short for buckets (distance_rows.cpp).
//
// Thread safety: const queries may run from several threads at once (a mutex
// guards the cache; a row handed out stays valid while the caller holds it).
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "foresight/runtime/core/ids.hpp"

namespace foresight {

struct GraphEdge;

// Distances in metres from one source to every node; kUnreachable where no path exists.
class DistanceRow {
 public:
  DistanceRow() = default;
  DistanceRow(const float* data, std::shared_ptr<const std::vector<float>> keep)
      : data_(data), keep_(std::move(keep)) {}
  float operator[](NodeId target) const { return data_[target.index()]; }
  float operator[](std::size_t target) const { return data_[target]; }
  bool empty() const { return data_ == nullptr; }

 private:
  const float* data_ = nullptr;                     // into a dense table or into keep_
  std::shared_ptr<const std::vector<float>> keep_;  // owns an on-demand row
};

enum class Traveller { kRobot, kHuman };

class DistanceRows {
 public:
  static constexpr std::int64_t kDefaultCacheBytes = std::int64_t{64} << 20;

  DistanceRows() = default;
  // A copy gets the graph and the budget, and an empty cache of its own.
  DistanceRows(const DistanceRows& other);
  DistanceRows& operator=(const DistanceRows& other);
  DistanceRows(DistanceRows&& other) noexcept;
  DistanceRows& operator=(DistanceRows&& other) noexcept;
  ~DistanceRows() = default;

  // Rebuilds the compact adjacency from the edges `who` may use; clears the cache.
  void rebuild(std::size_t node_count, const std::vector<GraphEdge>& edges, Traveller who);
  // Cache budget in bytes (at least a few rows are always kept); clears the cache.
  void set_cache_bytes(std::int64_t bytes);

  std::size_t node_count() const { return offset_.empty() ? 0 : offset_.size() - 1; }
  // d(a, b): from a cached row of a, else of b (the graph is undirected), else a new row of a.
  float distance(NodeId a, NodeId b) const;
  DistanceRow from(NodeId source) const;
  // Rows computed since construction (a cache miss each); for benchmarks and tests.
  std::uint64_t rows_computed() const;

 private:
  using Row = std::shared_ptr<const std::vector<float>>;
  Row cached(std::size_t source) const;  // caller holds mutex_; moves the row to the front
  Row compute(std::size_t source) const;
  void dijkstra_buckets(std::size_t source, std::vector<double>& dist) const;
  void dijkstra_heap(std::size_t source, std::vector<double>& dist) const;
  Row insert(std::size_t source, Row row) const;  // caller holds mutex_

  std::vector<std::size_t> offset_;                     // CSR: arcs of node k are [offset_[k], offset_[k + 1])
  std::vector<std::pair<std::uint32_t, double>> arcs_;  // (neighbour, edge length in metres)
  std::int64_t cache_bytes_ = kDefaultCacheBytes;
  double bucket_m_ = 0.0;  // bucket width: half the shortest arc (0: use the heap)
  std::size_t ring_ = 0;   // buckets in use at once: every label lies within the longest arc of the current one

  mutable std::mutex mutex_;
  mutable std::list<std::pair<std::size_t, Row>> lru_;  // most recent first
  mutable std::unordered_map<std::size_t, std::list<std::pair<std::size_t, Row>>::iterator> index_;
  mutable std::uint64_t rows_computed_ = 0;
};

}  // namespace foresight
