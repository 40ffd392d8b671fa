// On-demand distance rows (maps stored without dense tables): the values of
// the tables, a cache that stays within its budget, and safe concurrent reads.
#include "foresight/runtime/core/distance_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "hand_graph.hpp"

namespace foresight {
namespace {

// A 6 x 5 grid of nodes about 1 m apart, every edge human-passable; the edges
// between columns 2 and 3 are closed to the robot (a row of doors too narrow),
// so half the robot's pairs are unreachable.
CompiledMap grid_map() {
  CompiledMap m;
  const int cols = 6, rows = 5;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) test::add_node(m, x, y);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const int k = y * cols + x;
      if (x + 1 < cols) m.edges.push_back(test::make_edge(m, k, k + 1, x != 2, true, 1.0 + 0.01 * k));
      if (y + 1 < rows) m.edges.push_back(test::make_edge(m, k, k + cols, true, true));
    }
  }
  test::finish_graph(m);
  return m;
}

// Equal within float rounding (the tables here come from Floyd–Warshall), or both unreachable.
bool same_distance(float a, float b) { return a == b || std::abs(a - b) <= 1e-5F; }

TEST(DistanceRows, EqualTheDenseTablesForBothTravellers) {
  const CompiledMap dense = grid_map();
  CompiledMap rows = dense;
  rows.robot_distance_m.clear();
  rows.human_distance_m.clear();
  const std::size_t n = dense.node_count();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      const NodeId na(static_cast<std::int32_t>(a)), nb(static_cast<std::int32_t>(b));
      EXPECT_TRUE(same_distance(rows.robot_distance(na, nb), dense.robot_distance(na, nb))) << a << "-" << b;
      EXPECT_TRUE(same_distance(rows.human_distance(na, nb), dense.human_distance(na, nb))) << a << "-" << b;
      EXPECT_EQ(rows.robot_distances_from(na)[nb], rows.robot_distance(na, nb));
    }
  }
  EXPECT_EQ(rows.robot_rows.rows_computed(), n);  // one row per source, then cache hits
}

TEST(DistanceRows, UnreachableIsInfinity) {
  CompiledMap m;
  test::add_node(m, 0, 0);
  test::add_node(m, 1, 0);
  test::add_node(m, 5, 0);
  m.edges.push_back(test::make_edge(m, 0, 1, true, false));
  m.rebuild_adjacency();
  EXPECT_EQ(m.robot_distance(NodeId(0), NodeId(1)), 1.0F);
  EXPECT_EQ(m.robot_distance(NodeId(0), NodeId(2)), kUnreachable);
  EXPECT_EQ(m.human_distance(NodeId(0), NodeId(1)), kUnreachable);  // robot-only edge
  EXPECT_EQ(m.human_distance(NodeId(2), NodeId(2)), 0.0F);
}

TEST(DistanceRows, TheCacheKeepsItsBudgetAndRecomputesTheSameValues) {
  CompiledMap m = grid_map();
  m.robot_distance_m.clear();
  m.human_distance_m.clear();
  const std::size_t n = m.node_count();
  // Room for 4 rows (the minimum): a sweep over all sources misses every time.
  m.robot_rows.set_cache_bytes(0);
  std::vector<float> first;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t a = 0; a < n; ++a) {
      const float d = m.robot_distance(NodeId(static_cast<std::int32_t>(a)), NodeId(0));
      if (pass == 0)
        first.push_back(d);
      else
        EXPECT_EQ(d, first[a]);
    }
  }
  // The first query of each source from node 0 row; later ones hit row 0 or miss.
  EXPECT_LE(m.robot_rows.rows_computed(), 2 * n);
  EXPECT_GE(m.robot_rows.rows_computed(), 1U);
}

TEST(DistanceRows, ARowHandedOutOutlivesItsEviction) {
  CompiledMap m = grid_map();
  m.robot_distance_m.clear();
  m.robot_rows.set_cache_bytes(0);
  const DistanceRow row = m.robot_distances_from(NodeId(7));
  const float before = row[NodeId(20)];
  for (int s = 0; s < 20; ++s) m.robot_distances_from(NodeId(s));  // evicts row 7
  EXPECT_EQ(row[NodeId(20)], before);
}

TEST(DistanceRows, ACopyHasTheGraphButNotTheCache) {
  CompiledMap m = grid_map();
  m.robot_distance_m.clear();
  (void)m.robot_distance(NodeId(0), NodeId(5));
  const CompiledMap copy = m;
  EXPECT_EQ(copy.robot_rows.rows_computed(), 0U);
  EXPECT_EQ(copy.robot_distance(NodeId(0), NodeId(5)), m.robot_distance(NodeId(0), NodeId(5)));
}

TEST(DistanceRows, ConcurrentReadersSeeTheSameValues) {
  CompiledMap m = grid_map();
  m.human_distance_m.clear();
  m.human_rows.set_cache_bytes(0);  // evictions while both threads read
  const std::size_t n = m.node_count();
  std::vector<float> expected(n * n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b)
      expected[a * n + b] =
          m.human_distance(NodeId(static_cast<std::int32_t>(a)), NodeId(static_cast<std::int32_t>(b)));
  std::vector<int> mismatches(2, 0);
  auto reader = [&](int t) {
    for (int round = 0; round < 20; ++round) {
      for (std::size_t a = 0; a < n; ++a) {
        const std::size_t s = (a * 7 + static_cast<std::size_t>(t) * 3 + static_cast<std::size_t>(round)) % n;
        for (std::size_t b = 0; b < n; ++b) {
          const float d = m.human_distance(NodeId(static_cast<std::int32_t>(s)), NodeId(static_cast<std::int32_t>(b)));
          if (d != expected[s * n + b]) ++mismatches[static_cast<std::size_t>(t)];
        }
      }
    }
  };
  std::thread one(reader, 0), two(reader, 1);
  one.join();
  two.join();
  EXPECT_EQ(mismatches[0], 0);
  EXPECT_EQ(mismatches[1], 0);
}

TEST(DistanceRows, AnOutOfRangeNodeThrowsInsteadOfReadingPastTheGraph) {
  CompiledMap m = grid_map();
  m.robot_distance_m.clear();
  EXPECT_THROW(m.robot_distance(NodeId(0), NodeId(999)), std::out_of_range);
  EXPECT_THROW(m.robot_distances_from(NodeId(-1)), std::out_of_range);
  CompiledMap unbuilt;  // no rebuild_adjacency(): no rows to compute
  test::add_node(unbuilt, 0, 0);
  EXPECT_THROW(unbuilt.robot_distance(NodeId(0), NodeId(0)), std::out_of_range);
}

}  // namespace
}  // namespace foresight
