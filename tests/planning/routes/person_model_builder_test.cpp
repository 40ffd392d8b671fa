// Person model from the scenario: transitions, given polylines mapped onto the
// graph, generated shortest paths and detours, on tiny hand-made maps.
#include "foresight/planning/routes/person_model_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace foresight {
namespace {

struct EdgeSpec {
  int u, v;
  bool robot = true;
  bool human = true;
};

// Nodes at `positions`, edges with Euclidean lengths, destinations at `dest_nodes`
// (named d0, d1, ...). No grid: enough for generated paths.
CompiledMap graph_map(const std::vector<Point2>& positions, const std::vector<EdgeSpec>& edges,
                      const std::vector<int>& dest_nodes) {
  CompiledMap m;
  for (const Point2& p : positions) m.nodes.push_back({p, NodeKind::kCorridor, 0.5, ""});
  for (const EdgeSpec& e : edges) {
    const Point2 a = positions[static_cast<std::size_t>(e.u)], b = positions[static_cast<std::size_t>(e.v)];
    m.edges.push_back({NodeId(e.u), NodeId(e.v), std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), 0.5, e.robot, e.human, {}});
  }
  for (std::size_t d = 0; d < dest_nodes.size(); ++d) {
    const std::string name = "d" + std::to_string(d);
    auto& node = m.nodes[static_cast<std::size_t>(dest_nodes[d])];
    node.kind = NodeKind::kDestination;
    node.name = name;
    m.destinations.push_back({name, NodeId(dest_nodes[d])});
  }
  m.rebuild_adjacency();
  return m;
}

// A grid of 0.5 m cells; free cells map to the Euclidean-nearest node among
// `owners` (all nodes if empty), ties to the smaller id.
void add_grid(CompiledMap& m, int width, int height, double origin_x_m, double origin_y_m,
              const std::function<bool(int, int)>& is_free, std::vector<int> owners = {}) {
  if (owners.empty()) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i) owners.push_back(static_cast<int>(i));
  }
  m.grid.width_cells = width;
  m.grid.height_cells = height;
  m.grid.resolution_m = 0.5;
  m.grid.origin_x_m = origin_x_m;
  m.grid.origin_y_m = origin_y_m;
  m.grid.cells.assign(static_cast<std::size_t>(width * height), CellState::kOccupied);
  m.cell_to_node.assign(m.grid.cells.size(), -1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!is_free(x, y)) continue;
      m.grid.cells[m.grid.index(x, y)] = CellState::kFree;
      const double cx = m.grid.cell_center_x_m(x), cy = m.grid.cell_center_y_m(y);
      int best = -1;
      double best_d = 0.0;
      for (int k : owners) {
        const Point2 p = m.nodes[static_cast<std::size_t>(k)].position;
        const double d = std::hypot(p.x_m - cx, p.y_m - cy);
        if (best < 0 || d < best_d - 1e-12) best = k, best_d = d;
      }
      m.cell_to_node[m.grid.index(x, y)] = best;
    }
  }
}

// A square ring of 8 nodes 1.5 m apart around an occupied centre block:
//   6 5 4
//   7 . 3
//   0 1 2
std::vector<Point2> ring_positions() {
  return {{0, 0}, {1.5, 0}, {3, 0}, {3, 1.5}, {3, 3}, {1.5, 3}, {0, 3}, {0, 1.5}};
}
std::vector<EdgeSpec> ring_edges() {
  std::vector<EdgeSpec> e;
  for (int i = 0; i < 8; ++i) e.push_back({i, (i + 1) % 8});
  return e;
}
CompiledMap ring_map(const std::vector<int>& dest_nodes, std::vector<EdgeSpec> edges = ring_edges()) {
  CompiledMap m = graph_map(ring_positions(), edges, dest_nodes);
  // 9 x 9 cells from (-0.75, -0.75); the 3 x 3 centre block is a wall.
  add_grid(m, 9, 9, -0.75, -0.75, [](int x, int y) { return !(x >= 3 && x <= 5 && y >= 3 && y <= 5); });
  return m;
}

// Five nodes in a row 1.5 m apart along y = 0, in a one-cell-high corridor.
CompiledMap corridor_map(const std::vector<EdgeSpec>& edges, const std::vector<int>& owners = {}) {
  CompiledMap m = graph_map({{0, 0}, {1.5, 0}, {3, 0}, {4.5, 0}, {6, 0}}, edges, {0, 4});
  add_grid(
      m, 15, 1, -0.75, -0.25, [](int, int) { return true; }, owners);
  return m;
}
std::vector<EdgeSpec> corridor_edges() { return {{0, 1}, {1, 2}, {2, 3}, {3, 4}}; }

std::vector<int> ids(const TypicalPath& p) {
  std::vector<int> out;
  for (NodeId n : p.nodes) out.push_back(n.value);
  return out;
}

bool human_adjacent(const CompiledMap& m, int a, int b) {
  for (const GraphEdge& e : m.edges) {
    if (e.human_passable && ((e.u.value == a && e.v.value == b) || (e.u.value == b && e.v.value == a))) return true;
  }
  return false;
}

void expect_walkable(const CompiledMap& m, const TypicalPath& p) {
  ASSERT_FALSE(p.nodes.empty());
  EXPECT_EQ(p.nodes.front(), m.destinations[static_cast<std::size_t>(p.from)].node);
  EXPECT_EQ(p.nodes.back(), m.destinations[static_cast<std::size_t>(p.to)].node);
  for (std::size_t k = 1; k < p.nodes.size(); ++k) {
    EXPECT_TRUE(human_adjacent(m, p.nodes[k - 1].value, p.nodes[k].value))
        << "nodes " << p.nodes[k - 1].value << " and " << p.nodes[k].value;
  }
}

std::vector<const TypicalPath*> between(const PersonModel& model, int from, int to) {
  std::vector<const TypicalPath*> out;
  for (std::size_t i : model.paths_between(from, to)) out.push_back(&model.paths[i]);
  return out;
}

void expect_same(const PersonModel& a, const PersonModel& b) {
  ASSERT_EQ(a.transition, b.transition);
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    EXPECT_EQ(a.paths[i].from, b.paths[i].from);
    EXPECT_EQ(a.paths[i].to, b.paths[i].to);
    EXPECT_EQ(a.paths[i].weight, b.paths[i].weight);
    EXPECT_EQ(ids(a.paths[i]), ids(b.paths[i]));
    ASSERT_EQ(a.paths[i].points.size(), b.paths[i].points.size());
    for (std::size_t k = 0; k < a.paths[i].points.size(); ++k) {
      EXPECT_EQ(a.paths[i].points[k].x_m, b.paths[i].points[k].x_m);
      EXPECT_EQ(a.paths[i].points[k].y_m, b.paths[i].points[k].y_m);
    }
  }
}

std::string error_of(const CompiledMap& m, const PersonModelInput& in, const PathGenerationOptions& o = {}) {
  try {
    build_person_model(m, in, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// ---- Transitions -----------------------------------------------------------

TEST(PersonModelTransitions, DefaultIsUniformOverTheOtherDestinations) {
  const CompiledMap m = ring_map({0, 2, 4});
  const PersonModel model = build_person_model(m, {});
  ASSERT_EQ(model.destination_count(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(model.transition[i][j], i == j ? 0.0 : 0.5);
  }
}

TEST(PersonModelTransitions, GivenRowsKeptOthersUniform) {
  const CompiledMap m = ring_map({0, 2, 4});
  PersonModelInput in;
  in.transitions = {{0, 1, 0.7}, {0, 2, 0.3}};
  const PersonModel model = build_person_model(m, in);
  EXPECT_DOUBLE_EQ(model.transition[0][1], 0.7);
  EXPECT_DOUBLE_EQ(model.transition[0][2], 0.3);
  EXPECT_DOUBLE_EQ(model.transition[1][0], 0.5);
  EXPECT_DOUBLE_EQ(model.transition[1][2], 0.5);
  EXPECT_DOUBLE_EQ(model.transition[2][0], 0.5);
  EXPECT_DOUBLE_EQ(model.transition[2][1], 0.5);
}

TEST(PersonModelTransitions, RowNotSummingToOneThrows) {
  const CompiledMap m = ring_map({0, 2, 4});
  PersonModelInput in;
  in.transitions = {{0, 1, 0.5}, {0, 2, 0.3}};
  const std::string error = error_of(m, in);
  EXPECT_NE(error.find("sum to"), std::string::npos) << error;
  EXPECT_NE(error.find("'d0'"), std::string::npos) << error;
  in.transitions = {{0, 1, 0.5}, {0, 2, 0.5 + 1e-7}};  // within 1e-6
  EXPECT_NO_THROW(build_person_model(m, in));
}

TEST(PersonModelTransitions, MalformedEntriesThrow) {
  const CompiledMap m = ring_map({0, 2, 4});
  PersonModelInput in;
  in.transitions = {{0, 1, 1.2}, {0, 2, -0.2}};
  EXPECT_NE(error_of(m, in).find("negative"), std::string::npos);
  in.transitions = {{0, 0, 0.5}, {0, 1, 0.5}};
  EXPECT_NE(error_of(m, in).find("itself"), std::string::npos);
  in.transitions = {{0, 3, 1.0}};
  EXPECT_NE(error_of(m, in).find("outside"), std::string::npos);
  in.transitions = {{0, 1, 0.5}, {0, 1, 0.5}};
  EXPECT_NE(error_of(m, in).find("repeats"), std::string::npos);
}

TEST(PersonModelTransitions, SingleDestinationStays) {
  const CompiledMap m = ring_map({0});
  const PersonModel model = build_person_model(m, {});
  ASSERT_EQ(model.transition, (std::vector<std::vector<double>>{{0.0}}));
  EXPECT_TRUE(model.paths.empty());
}

TEST(PersonModel, HumanParametersAreCopied) {
  const CompiledMap m = ring_map({0, 4});
  PersonModelInput in;
  in.human.visits = 7;
  in.human.speed_max_mps = 1.7;
  in.human.wait_min_s = 3.0;
  const PersonModel model = build_person_model(m, in);
  EXPECT_EQ(model.human.visits, 7);
  EXPECT_DOUBLE_EQ(model.human.speed_max_mps, 1.7);
  EXPECT_DOUBLE_EQ(model.human.wait_min_s, 3.0);
}

// ---- Generated paths -------------------------------------------------------

TEST(PersonModelGenerated, RingGivesShortestAndTheOtherSide) {
  const CompiledMap m = ring_map({0, 4});
  const PersonModel model = build_person_model(m, {});
  const auto forward = between(model, 0, 1);
  ASSERT_EQ(forward.size(), 2u);
  // Both sides are 6 m: the tie goes to the smaller node ids.
  EXPECT_EQ(ids(*forward[0]), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(forward[0]->weight, 1.0);
  EXPECT_EQ(ids(*forward[1]), (std::vector<int>{0, 7, 6, 5, 4}));
  EXPECT_DOUBLE_EQ(forward[1]->weight, 0.5);
  const auto back = between(model, 1, 0);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(ids(*back[0]), (std::vector<int>{4, 3, 2, 1, 0}));
  EXPECT_EQ(ids(*back[1]), (std::vector<int>{4, 5, 6, 7, 0}));
  for (const TypicalPath& p : model.paths) {
    expect_walkable(m, p);
    ASSERT_EQ(p.points.size(), p.nodes.size());
    for (std::size_t k = 0; k < p.nodes.size(); ++k) {
      EXPECT_DOUBLE_EQ(p.points[k].x_m, m.nodes[p.nodes[k].index()].position.x_m);
      EXPECT_DOUBLE_EQ(p.points[k].y_m, m.nodes[p.nodes[k].index()].position.y_m);
    }
  }
}

TEST(PersonModelGenerated, DetourLongerThanTheRatioIsDropped) {
  const CompiledMap m = ring_map({0, 3});  // 4.5 m one way, 7.5 m the other: ratio 1.67
  PersonModel model = build_person_model(m, {});
  auto paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(ids(*paths[0]), (std::vector<int>{0, 1, 2, 3}));

  PathGenerationOptions wide;
  wide.max_detour_ratio = 1.7;
  model = build_person_model(m, {}, wide);
  paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(ids(*paths[1]), (std::vector<int>{0, 7, 6, 5, 4, 3}));
}

// S = 0 at (0, 0), T = 1 at (4.5, 0); branch k runs S - a_k - b_k - T with
// a_k = 2 + 2k at (1.5, y_k), b_k = 3 + 2k at (3, y_k), y = 0, 1.5, -1.5, 3.
// Lengths 4.5, 5.74, 5.74 and 8.2 m (ratio 1.82).
CompiledMap ladder_map(bool rungs_between_branch_0_and_1) {
  std::vector<Point2> pos{{0, 0}, {4.5, 0}};
  std::vector<EdgeSpec> edges;
  const double ys[] = {0.0, 1.5, -1.5, 3.0};
  for (int k = 0; k < 4; ++k) {
    const int a = 2 + 2 * k, b = 3 + 2 * k;
    pos.push_back({1.5, ys[k]});
    pos.push_back({3.0, ys[k]});
    edges.push_back({0, a});
    edges.push_back({a, b});
    edges.push_back({b, 1});
  }
  if (rungs_between_branch_0_and_1) {
    edges.push_back({2, 4});
    edges.push_back({3, 5});
  }
  return graph_map(pos, edges, {0, 1});
}

TEST(PersonModelGenerated, AtMostMaxDetoursShortestFirst) {
  const CompiledMap m = ladder_map(false);
  PersonModel model = build_person_model(m, {});
  auto paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(ids(*paths[0]), (std::vector<int>{0, 2, 3, 1}));
  EXPECT_EQ(ids(*paths[1]), (std::vector<int>{0, 4, 5, 1}));  // tie with branch 2: smaller ids first
  EXPECT_EQ(ids(*paths[2]), (std::vector<int>{0, 6, 7, 1}));
  EXPECT_DOUBLE_EQ(paths[0]->weight, 1.0);
  EXPECT_DOUBLE_EQ(paths[1]->weight, 0.5);
  EXPECT_DOUBLE_EQ(paths[2]->weight, 0.5);

  PathGenerationOptions one;
  one.max_detours = 1;
  model = build_person_model(m, {}, one);
  paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(ids(*paths[1]), (std::vector<int>{0, 4, 5, 1}));

  PathGenerationOptions none;
  none.max_detours = 0;
  model = build_person_model(m, {}, none);
  EXPECT_EQ(between(model, 0, 1).size(), 1u);

  PathGenerationOptions all;
  all.max_detours = 5;
  all.max_detour_ratio = 2.0;
  all.detour_weight = 0.25;
  model = build_person_model(m, {}, all);
  paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(ids(*paths[3]), (std::vector<int>{0, 8, 9, 1}));
  EXPECT_DOUBLE_EQ(paths[3]->weight, 0.25);
}

TEST(PersonModelGenerated, NeighbouringLaneCountsAsTheSameRoute) {
  // Rungs join branch 1 to branch 0 node by node, like two lanes of a room's
  // node mesh: branch 1 is not a different route; branch 2 still is.
  const CompiledMap m = ladder_map(true);
  const PersonModel model = build_person_model(m, {});
  const auto paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(ids(*paths[0]), (std::vector<int>{0, 2, 3, 1}));
  EXPECT_EQ(ids(*paths[1]), (std::vector<int>{0, 6, 7, 1}));

  PathGenerationOptions lax;
  lax.max_shared_fraction = 1.0;
  lax.max_detours = 5;
  const PersonModel lax_model = build_person_model(m, {}, lax);
  const auto lax_paths = between(lax_model, 0, 1);
  EXPECT_GT(lax_paths.size(), 2u);
  for (std::size_t i = 0; i < lax_paths.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(ids(*lax_paths[i]), ids(*lax_paths[j])) << "duplicate path";
  }
}

TEST(PersonModelGenerated, DetoursAreSimple) {
  // Ring with a dead-end spur 8 off node 1: going 0 -> 8 -> 4 would pass 1
  // twice. Overlap is not checked here, so only simplicity can reject it.
  std::vector<Point2> pos = ring_positions();
  pos.push_back({1.5, -1.5});
  std::vector<EdgeSpec> edges = ring_edges();
  edges.push_back({1, 8});
  PathGenerationOptions o;
  o.max_detour_ratio = 3.0;
  o.max_detours = 5;
  o.max_shared_fraction = 1.0;
  const CompiledMap m = graph_map(pos, edges, {0, 4});
  const PersonModel model = build_person_model(m, {}, o);
  for (const TypicalPath& p : model.paths) {
    std::vector<int> sorted = ids(p);
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a node repeats";
    EXPECT_EQ(std::find(sorted.begin(), sorted.end(), 8), sorted.end());
  }
  EXPECT_EQ(between(model, 0, 1).size(), 2u);
}

TEST(PersonModelGenerated, HumanOnlyShortcutIsUsedRobotOnlyEdgeIsNot) {
  // 1 - 2
  // |   |
  // 0 . 3   destinations 0 and 3; the edge 0-3 is human-only, then robot-only.
  const std::vector<Point2> pos{{0, 0}, {0, 1.5}, {1.5, 1.5}, {1.5, 0}};
  CompiledMap m = graph_map(pos, {{0, 1}, {1, 2}, {2, 3}, {0, 3, false, true}}, {0, 3});
  PersonModel model = build_person_model(m, {});
  auto paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 1u);  // the way round is 3x longer
  EXPECT_EQ(ids(*paths[0]), (std::vector<int>{0, 3}));

  m = graph_map(pos, {{0, 1}, {1, 2}, {2, 3}, {0, 3, true, false}}, {0, 3});
  model = build_person_model(m, {});
  paths = between(model, 0, 1);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(ids(*paths[0]), (std::vector<int>{0, 1, 2, 3}));
}

TEST(PersonModelGenerated, OnlyPairsWithPositiveProbability) {
  const CompiledMap m = ring_map({0, 2, 4});
  PersonModelInput in;
  in.transitions = {{0, 1, 1.0}, {0, 2, 0.0}};
  const PersonModel model = build_person_model(m, in);
  EXPECT_FALSE(between(model, 0, 1).empty());
  EXPECT_TRUE(between(model, 0, 2).empty());
  EXPECT_FALSE(between(model, 2, 0).empty());
}

TEST(PersonModelGenerated, UnreachableDestinationThrows) {
  const CompiledMap m = corridor_map({{0, 1}, {1, 2}, {3, 4}});
  const std::string error = error_of(m, {});
  EXPECT_NE(error.find("cannot reach"), std::string::npos) << error;
  EXPECT_NE(error.find("'d1'"), std::string::npos) << error;
  // With two destinations the pair cannot be switched off: a zero row is no distribution.
  PersonModelInput in;
  in.transitions = {{0, 1, 0.0}, {1, 0, 0.0}};
  EXPECT_NE(error_of(m, in).find("sum to"), std::string::npos);
}

TEST(PersonModelGenerated, DeterministicAndIndependentOfEdgeOrder) {
  const CompiledMap m = ring_map({0, 2, 4, 6});
  const PersonModel a = build_person_model(m, {});
  const PersonModel b = build_person_model(m, {});
  expect_same(a, b);
  std::vector<EdgeSpec> reversed = ring_edges();
  std::reverse(reversed.begin(), reversed.end());
  for (EdgeSpec& e : reversed) std::swap(e.u, e.v);
  const CompiledMap m2 = ring_map({0, 2, 4, 6}, reversed);
  expect_same(a, build_person_model(m2, {}));
  const auto p = between(a, 0, 2);  // node 0 -> node 4, a tie both ways round
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(ids(*p[0]), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(PersonModelGenerated, InvalidOptionsThrow) {
  const CompiledMap m = ring_map({0, 4});
  PathGenerationOptions o;
  o.max_detours = -1;
  EXPECT_THROW(build_person_model(m, {}, o), std::invalid_argument);
  o = {};
  o.max_detour_ratio = 0.9;
  EXPECT_THROW(build_person_model(m, {}, o), std::invalid_argument);
  o = {};
  o.max_shared_fraction = 1.5;
  EXPECT_THROW(build_person_model(m, {}, o), std::invalid_argument);
  o = {};
  o.detour_weight = 0.0;
  EXPECT_THROW(build_person_model(m, {}, o), std::invalid_argument);
}

// ---- Given paths -----------------------------------------------------------

TEST(PersonModelGiven, PolylineMapsOntoAdjacentNodes) {
  const CompiledMap m = ring_map({0, 4});
  PersonModelInput in;
  in.paths = {{0, 1, 2.0, {{0, 0}, {3, 0}, {3, 3}}}};
  const PersonModel model = build_person_model(m, in);
  const auto given = between(model, 0, 1);
  ASSERT_EQ(given.size(), 1u);  // a given path replaces the generated ones
  EXPECT_EQ(ids(*given[0]), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(given[0]->weight, 2.0);
  ASSERT_EQ(given[0]->points.size(), 3u);  // already starts and ends at the destinations
  EXPECT_DOUBLE_EQ(given[0]->points[1].x_m, 3.0);
  expect_walkable(m, *given[0]);
  EXPECT_EQ(between(model, 1, 0).size(), 2u);  // the reverse direction is generated
  EXPECT_EQ(model.paths.front().from, 0);      // given paths come first
}

TEST(PersonModelGiven, EndsAreForcedToTheDestinationNodes) {
  const CompiledMap m = ring_map({0, 4});
  PersonModelInput in;
  in.paths = {{0, 1, 1.0, {{1.5, 0.1}, {3, 0.1}}}};  // starts at node 1, stops at node 2
  const PersonModel model = build_person_model(m, in);
  const TypicalPath& p = model.paths.front();
  EXPECT_EQ(ids(p), (std::vector<int>{0, 1, 2, 3, 4}));
  expect_walkable(m, p);
  ASSERT_EQ(p.points.size(), 5u);  // node 0, the two points, nodes 3 and 4
  EXPECT_DOUBLE_EQ(p.points[0].x_m, 0.0);
  EXPECT_DOUBLE_EQ(p.points[1].x_m, 1.5);
  EXPECT_DOUBLE_EQ(p.points[2].x_m, 3.0);
  EXPECT_DOUBLE_EQ(p.points[3].y_m, 1.5);
  EXPECT_DOUBLE_EQ(p.points[4].y_m, 3.0);
}

TEST(PersonModelGiven, GapBetweenSampledNodesIsSpliced) {
  // Node 2 owns no cells: the samples go 0, 1, 3, 4 and 1-3 is no edge.
  const CompiledMap m = corridor_map(corridor_edges(), {0, 1, 3, 4});
  PersonModelInput in;
  in.paths = {{0, 1, 1.0, {{0, 0}, {6, 0}}}};
  const TypicalPath p = build_person_model(m, in).paths.front();
  EXPECT_EQ(ids(p), (std::vector<int>{0, 1, 2, 3, 4}));
  expect_walkable(m, p);
}

TEST(PersonModelGiven, RobotOnlyEdgeIsNotWalkedBetweenSamples) {
  std::vector<EdgeSpec> edges = ring_edges();
  edges[1].human = false;  // 1-2 is robot-only
  const CompiledMap m = ring_map({0, 4}, edges);
  PersonModelInput in;
  in.paths = {{0, 1, 1.0, {{0, 0}, {3, 0}, {3, 3}}}};
  const TypicalPath p = build_person_model(m, in).paths.front();
  expect_walkable(m, p);
  EXPECT_EQ(ids(p), (std::vector<int>{0, 1, 0, 7, 6, 5, 4, 3, 2, 3, 4}));
}

TEST(PersonModelGiven, LeavingFreeSpaceThrowsNamingThePath) {
  const CompiledMap m = ring_map({0, 4});
  PersonModelInput in;
  in.paths = {{0, 1, 1.0, {{0, 0}, {3, 0}, {3, 3}}}, {1, 0, 1.0, {{3, 3}, {0, 0}}}};  // the second cuts the wall
  const std::string error = error_of(m, in);
  EXPECT_NE(error.find("path 1"), std::string::npos) << error;
  EXPECT_NE(error.find("leaves free space"), std::string::npos) << error;
  in.paths = {{0, 1, 1.0, {{0, 0}, {3, 0}, {9, 0}}}};  // off the grid
  EXPECT_NE(error_of(m, in).find("path 0"), std::string::npos);
}

TEST(PersonModelGiven, UnreachableNodeThrowsNamingThePath) {
  const CompiledMap m = corridor_map({{0, 1}, {1, 2}, {3, 4}});
  PersonModelInput in;
  in.transitions = {{0, 1, 1.0}, {1, 0, 1.0}};
  in.paths = {{0, 1, 1.0, {{0, 0}, {6, 0}}}, {1, 0, 1.0, {{6, 0}, {0, 0}}}};
  const std::string error = error_of(m, in);
  EXPECT_NE(error.find("path 0"), std::string::npos) << error;
  EXPECT_NE(error.find("cannot be joined"), std::string::npos) << error;
}

TEST(PersonModelGiven, MalformedPathsThrow) {
  const CompiledMap m = ring_map({0, 4});
  PersonModelInput in;
  in.paths = {{0, 2, 1.0, {{0, 0}, {3, 0}}}};
  EXPECT_NE(error_of(m, in).find("outside"), std::string::npos);
  in.paths = {{0, 0, 1.0, {{0, 0}, {3, 0}}}};
  EXPECT_NE(error_of(m, in).find("same destination"), std::string::npos);
  in.paths = {{0, 1, 0.0, {{0, 0}, {3, 0}}}};
  EXPECT_NE(error_of(m, in).find("weight"), std::string::npos);
  in.paths = {{0, 1, 1.0, {{0, 0}}}};
  EXPECT_NE(error_of(m, in).find("at least 2 points"), std::string::npos);
}

}  // namespace
}  // namespace foresight
