// Graph invariants on every shipped environment and every real map in
// ../shared/maps: nodes in free cells, edges through free cells only, each
// component's graph connected, every free cell near a node, and the CGAL
// visibility sets agreeing with grid ray casting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <queue>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/grid_line_of_sight.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> map_inputs() {
  std::vector<std::string> inputs;
  const fs::path data = fs::path(test::source_dir()) / "data";
  for (const char* env : {"known_a", "known_b", "follow", "find1", "find2", "find3"}) {
    inputs.push_back((data / env / "scenario.yaml").string());
  }
  if (test::have_shared_maps()) {
    std::vector<std::string> shared;
    for (const auto& dir : fs::directory_iterator(test::shared_maps_dir())) {
      if (!dir.is_directory()) continue;
      for (const auto& f : fs::directory_iterator(dir.path())) {
        if (f.path().extension() == ".yaml") shared.push_back(f.path().string());
      }
    }
    std::sort(shared.begin(), shared.end());
    inputs.insert(inputs.end(), shared.begin(), shared.end());
  }
  return inputs;
}

const CompiledMap& compiled(const std::string& input) {
  static std::map<std::string, std::unique_ptr<CompiledMap>> cache;
  auto& slot = cache[input];
  if (!slot) {
    NullProgress progress;
    slot = std::make_unique<CompiledMap>(compile_file(input, CompileOptions{}, progress));
  }
  return *slot;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  const fs::path p(info.param);
  std::string name = p.parent_path().filename().string() + "_" + p.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class GraphInvariants : public testing::TestWithParam<std::string> {};

TEST_P(GraphInvariants, NodesLieInFreeCells) {
  const CompiledMap& m = compiled(GetParam());
  ASSERT_GT(m.nodes.size(), 0u);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const Point2 p = m.nodes[i].position;
    EXPECT_TRUE(m.grid.is_free(m.grid.world_to_cell_x(p.x_m), m.grid.world_to_cell_y(p.y_m)))
        << "node " << i << " at (" << p.x_m << ", " << p.y_m << ")";
  }
}

TEST_P(GraphInvariants, NoEdgeCrossesANonFreeCell) {
  const CompiledMap& m = compiled(GetParam());
  const double step = m.grid.resolution_m / 16.0;
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const Point2 a = m.nodes[m.edges[e].u.index()].position, b = m.nodes[m.edges[e].v.index()].position;
    const int samples = static_cast<int>(std::ceil(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / step));
    for (int s = 0; s <= samples; ++s) {
      const double t = samples ? static_cast<double>(s) / samples : 0.0;
      const double x = a.x_m + t * (b.x_m - a.x_m), y = a.y_m + t * (b.y_m - a.y_m);
      ASSERT_TRUE(m.grid.is_free(m.grid.world_to_cell_x(x), m.grid.world_to_cell_y(y)))
          << "edge " << e << " crosses a non-free cell at (" << x << ", " << y << ")";
    }
  }
}

TEST_P(GraphInvariants, EachComponentsGraphIsConnected) {
  const CompiledMap& m = compiled(GetParam());
  std::vector<int> seen(m.nodes.size(), 0);
  std::map<int, int> searches_per_component;
  for (std::size_t start = 0; start < m.nodes.size(); ++start) {
    if (seen[start]) continue;
    ++searches_per_component[m.node_component[start]];
    std::queue<std::size_t> q;
    q.push(start);
    seen[start] = 1;
    while (!q.empty()) {
      const auto n = q.front();
      q.pop();
      for (const auto& nb : m.adjacency[n]) {
        if (!seen[nb.node.index()]) {
          seen[nb.node.index()] = 1;
          q.push(nb.node.index());
        }
      }
    }
  }
  for (const auto& [component, searches] : searches_per_component) {
    EXPECT_EQ(searches, 1) << "component " << component << " splits into " << searches << " graph parts";
  }
  EXPECT_EQ(static_cast<int>(searches_per_component.size()), m.component_count);
}

TEST_P(GraphInvariants, EveryFreeCellIsNearANode) {
  const CompiledMap& m = compiled(GetParam());
  const OccupancyGrid& g = m.grid;
  // Independent multi-source Dijkstra (8-connected, no corner cutting).
  std::vector<double> dist(g.cell_count(), INFINITY);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (const auto& n : m.nodes) {
    const auto c = g.index(g.world_to_cell_x(n.position.x_m), g.world_to_cell_y(n.position.y_m));
    dist[c] = 0;
    q.push({0, c});
  }
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[c]) continue;
    const int x = static_cast<int>(c % g.width_cells), y = static_cast<int>(c / g.width_cells);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((!dx && !dy) || !g.is_free(x + dx, y + dy)) continue;
        if (dx && dy && (!g.is_free(x + dx, y) || !g.is_free(x, y + dy))) continue;
        const double nd = d + g.resolution_m * ((dx && dy) ? std::sqrt(2.0) : 1.0);
        const auto n = g.index(x + dx, y + dy);
        if (nd < dist[n]) {
          dist[n] = nd;
          q.push({nd, n});
        }
      }
    }
  }
  double worst = 0.0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    if (std::isfinite(dist[c])) {
      ASSERT_GE(m.cell_to_node[c], 0) << "reachable free cell " << c << " has no node";
      worst = std::max(worst, dist[c]);
    } else {
      ASSERT_EQ(m.cell_to_node[c], -1) << "unreachable cell " << c << " maps to a node";
    }
  }
  EXPECT_LE(worst, 1.5 * m.parameters.graph.node_spacing_m);
}

TEST_P(GraphInvariants, VisibilityAgreesWithGridRayCasting) {
  const CompiledMap& m = compiled(GetParam());
  std::size_t pairs = 0, agree = 0;
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    std::vector<char> in_ok(m.nodes.size(), 0);
    for (NodeId j : m.visible_nodes[k]) in_ok[j.index()] = 1;
    EXPECT_TRUE(in_ok[k]) << "O_k must contain k";
    for (std::size_t j = 0; j < m.nodes.size(); ++j) {
      if (j == k) continue;
      const Point2 a = m.nodes[k].position, b = m.nodes[j].position;
      if (std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > m.parameters.robot.range_m) {
        EXPECT_FALSE(in_ok[j]) << "node " << j << " beyond range in O_" << k;
        continue;
      }
      ++pairs;
      agree += (grid_line_of_sight(m.grid, a, b) == static_cast<bool>(in_ok[j])) ? 1 : 0;
    }
  }
  ASSERT_GT(pairs, 0u);
  const double rate = static_cast<double>(agree) / pairs;
  RecordProperty("agreement", std::to_string(rate));
  EXPECT_GE(rate, 0.98) << agree << " of " << pairs << " pairs agree";
}

INSTANTIATE_TEST_SUITE_P(Maps, GraphInvariants, testing::ValuesIn(map_inputs()), test_name);

}  // namespace
}  // namespace foresight
