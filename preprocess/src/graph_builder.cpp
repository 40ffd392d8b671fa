#include "graph_builder.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "foresight/preprocess/geodesic_partition.hpp"
#include "foresight/runtime/grid_line_of_sight.hpp"

namespace foresight::detail {
namespace {

double distance(Point2 a, Point2 b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

// The medial axis as a graph of its segment endpoints.
struct Skeleton {
  std::vector<Point2> position;
  std::vector<float> clearance_m;
  std::vector<std::vector<int>> neighbors;
  std::vector<char> removed;

  int degree(int v) const {
    int d = 0;
    for (int n : neighbors[v]) d += removed[n] ? 0 : 1;
    return d;
  }
  int next_along(int v, int previous) const {
    for (int n : neighbors[v]) {
      if (!removed[n] && n != previous) return n;
    }
    return -1;
  }
};

Skeleton make_skeleton(const std::vector<SkeletonSegment>& segments, const OccupancyGrid& grid,
                       const ClearanceField& clearance) {
  Skeleton s;
  std::map<std::pair<long long, long long>, int> index;
  auto vertex = [&](Point2 p) {
    const auto key = std::make_pair(std::llround(p.x_m * 1e6), std::llround(p.y_m * 1e6));
    auto [it, inserted] = index.try_emplace(key, static_cast<int>(s.position.size()));
    if (inserted) {
      s.position.push_back(p);
      s.clearance_m.push_back(clearance.cell_clearance_m(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m)));
      s.neighbors.emplace_back();
    }
    return it->second;
  };
  for (const auto& seg : segments) {
    const int a = vertex(seg.a), b = vertex(seg.b);
    if (a == b) continue;
    if (std::find(s.neighbors[a].begin(), s.neighbors[a].end(), b) != s.neighbors[a].end()) continue;
    s.neighbors[a].push_back(b);
    s.neighbors[b].push_back(a);
  }
  s.removed.assign(s.position.size(), 0);
  return s;
}

// Removes spurs: leaf branches that end at a junction and reach no farther
// than the junction's own clearance plus half a node spacing (they point at
// bumps and corners of the boundary, not into new space).
void prune_spurs(Skeleton& s, double node_spacing_m) {
  for (int pass = 0; pass < 6; ++pass) {
    bool changed = false;
    for (int leaf = 0; leaf < static_cast<int>(s.position.size()); ++leaf) {
      if (s.removed[leaf] || s.degree(leaf) != 1) continue;
      std::vector<int> chain{leaf};
      double length = 0.0;
      int previous = -1, current = leaf;
      while (true) {
        const int next = s.next_along(current, previous);
        if (next < 0) break;
        length += distance(s.position[current], s.position[next]);
        previous = current;
        current = next;
        if (s.degree(current) != 2) break;
        chain.push_back(current);
      }
      if (s.degree(current) < 3) continue;  // an isolated chain: keep it
      if (length < s.clearance_m[current] + 0.5 * node_spacing_m) {
        for (int v : chain) s.removed[v] = 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
}

// Accepted node positions, hashed for "is anything within r" queries.
class NodeSpacing {
 public:
  explicit NodeSpacing(double cell_m) : cell_m_(cell_m) {}
  bool has_node_within(Point2 p, double r) const {
    const auto [cx, cy] = key(p);
    for (long long y = cy - 1; y <= cy + 1; ++y) {
      for (long long x = cx - 1; x <= cx + 1; ++x) {
        auto it = cells_.find(pack(x, y));
        if (it == cells_.end()) continue;
        for (const Point2& q : it->second) {
          if (distance(p, q) < r) return true;
        }
      }
    }
    return false;
  }
  void add(Point2 p) {
    const auto [cx, cy] = key(p);
    cells_[pack(cx, cy)].push_back(p);
  }

 private:
  std::pair<long long, long long> key(Point2 p) const {
    return {static_cast<long long>(std::floor(p.x_m / cell_m_)), static_cast<long long>(std::floor(p.y_m / cell_m_))};
  }
  static long long pack(long long x, long long y) { return x * 1'000'003LL + y; }
  double cell_m_;
  std::unordered_map<long long, std::vector<Point2>> cells_;
};

struct Builder {
  const OccupancyGrid& grid;
  const FreeComponents& components;
  const ClearanceField& clearance;
  const AgentParameters& parameters;
  double spacing_m;
  double min_separation_m;
  BuiltGraph out;
  NodeSpacing hash;

  Builder(const OccupancyGrid& g, const FreeComponents& c, const ClearanceField& cl, const AgentParameters& p)
      : grid(g),
        components(c),
        clearance(cl),
        parameters(p),
        spacing_m(p.graph.node_spacing_m),
        min_separation_m(0.6 * p.graph.node_spacing_m),
        hash(0.6 * p.graph.node_spacing_m) {}

  bool in_kept_cell(Point2 p) const {
    const int x = grid.world_to_cell_x(p.x_m), y = grid.world_to_cell_y(p.y_m);
    return grid.in_bounds(x, y) && components.kept(grid.index(x, y));
  }
  std::size_t cell_of(Point2 p) const { return grid.index(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m)); }
  // Exact clearance of the point near walls (a node in the middle of a
  // two-cell slit sits on a cell corner, where the cell-centre value is half a
  // cell too small); the distance transform beyond the radii that matter.
  float clearance_at(Point2 p) const {
    const double cap = std::max(parameters.robot.radius_m, parameters.human.radius_m) + 2 * grid.resolution_m;
    const double exact = clearance.point_clearance_m(p, cap);
    if (exact < cap) return static_cast<float>(exact);
    return std::max(static_cast<float>(cap),
                    clearance.cell_clearance_m(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m)));
  }

  int add_node(Point2 p, NodeKind kind, std::string name = {}) {
    GraphNode node;
    node.position = p;
    node.kind = kind;
    node.clearance_m = clearance_at(p);
    node.name = std::move(name);
    out.nodes.push_back(std::move(node));
    hash.add(p);
    return static_cast<int>(out.nodes.size()) - 1;
  }
  bool try_add(Point2 p, NodeKind kind) {
    if (!in_kept_cell(p) || hash.has_node_within(p, min_separation_m)) return false;
    // Skeleton points where not even a person fits (between clutter specks)
    // make poor nodes; coverage fills such areas from better-placed nodes.
    if (clearance_at(p) < parameters.human.radius_m) return false;
    if (kind == NodeKind::kCorridor && clearance_at(p) >= spacing_m) kind = NodeKind::kRoom;
    add_node(p, kind);
    return true;
  }

  void place_skeleton_nodes(Skeleton& s) {
    const int n = static_cast<int>(s.position.size());
    std::vector<int> junctions;
    for (int v = 0; v < n; ++v) {
      if (!s.removed[v] && s.degree(v) >= 3) junctions.push_back(v);
    }
    // Widest junctions first: they sit where corridors really meet.
    std::stable_sort(junctions.begin(), junctions.end(),
                     [&](int a, int b) { return s.clearance_m[a] > s.clearance_m[b]; });
    for (int v : junctions) try_add(s.position[v], NodeKind::kJunction);

    std::vector<char> visited(n, 0);
    auto sample_chain = [&](const std::vector<Point2>& chain) {
      double length = 0.0;
      for (std::size_t i = 1; i < chain.size(); ++i) length += distance(chain[i - 1], chain[i]);
      const int pieces = std::max(1, static_cast<int>(std::lround(length / spacing_m)));
      double walked = 0.0;
      std::size_t i = 1;
      for (int k = 1; k < pieces; ++k) {
        const double target = length * k / pieces;
        while (i < chain.size() && walked + distance(chain[i - 1], chain[i]) < target) {
          walked += distance(chain[i - 1], chain[i]);
          ++i;
        }
        if (i >= chain.size()) break;
        const double seg = distance(chain[i - 1], chain[i]);
        const double t = seg > 0 ? (target - walked) / seg : 0.0;
        try_add({chain[i - 1].x_m + t * (chain[i].x_m - chain[i - 1].x_m),
                 chain[i - 1].y_m + t * (chain[i].y_m - chain[i - 1].y_m)},
                NodeKind::kCorridor);
      }
    };
    auto walk = [&](int start, int first) {
      std::vector<Point2> chain{s.position[start]};
      int previous = start, current = first;
      while (true) {
        chain.push_back(s.position[current]);
        if (s.degree(current) != 2 || visited[current]) break;
        visited[current] = 1;
        const int next = s.next_along(current, previous);
        if (next < 0) break;
        previous = current;
        current = next;
      }
      return chain;
    };
    for (int v = 0; v < n; ++v) {
      if (s.removed[v] || s.degree(v) == 2 || s.degree(v) == 0) continue;
      if (s.degree(v) == 1) ++out.skeleton_branches, try_add(s.position[v], NodeKind::kCorridor);
      for (int first : s.neighbors[v]) {
        if (s.removed[first] || (s.degree(first) == 2 && visited[first])) continue;
        if (s.degree(first) != 2 && first < v) continue;  // key-to-key edge: once
        ++out.skeleton_branches;
        sample_chain(walk(v, first));
      }
    }
    for (int v = 0; v < n; ++v) {  // loops without any branch point
      if (s.removed[v] || visited[v] || s.degree(v) != 2) continue;
      visited[v] = 1;
      ++out.skeleton_branches;
      auto chain = walk(v, s.next_along(v, -1));
      sample_chain(chain);
      try_add(s.position[v], NodeKind::kCorridor);
    }
    for (int v = 0; v < n; ++v) out.skeleton_vertices += s.removed[v] ? 0 : 1;
  }

  // Where an uncovered cell is farthest from every node, add a node near it:
  // up to 0.75 spacing away (so the cell stays covered) where the clearance is
  // largest, capped at what the robot needs, so it does not hug a wall.
  Point2 coverage_position(std::size_t far_cell) const {
    const int fx = static_cast<int>(far_cell % grid.width_cells), fy = static_cast<int>(far_cell / grid.width_cells);
    const Point2 far{grid.cell_center_x_m(fx), grid.cell_center_y_m(fy)};
    const double reach = 0.75 * spacing_m;
    const int r = std::max(1, static_cast<int>(reach / grid.resolution_m));
    const double cap = std::max(0.5 * spacing_m, parameters.robot.radius_m + 2 * grid.resolution_m);
    Point2 best = far;
    double best_score = -1.0;
    for (int y = fy - r; y <= fy + r; ++y) {
      for (int x = fx - r; x <= fx + r; ++x) {
        if (!grid.in_bounds(x, y) || components.label[grid.index(x, y)] != components.label[far_cell]) continue;
        const Point2 p{grid.cell_center_x_m(x), grid.cell_center_y_m(y)};
        const double d = distance(p, far);
        if (d > reach) continue;
        const double score = std::min<double>(clearance.cell_clearance_m(x, y), cap) - 1e-3 * d;
        if (score > best_score && grid_line_of_sight(grid, far, p)) {
          best_score = score;
          best = p;
        }
      }
    }
    return best;
  }

  GeodesicPartition partition_all() const {
    GeodesicPartition partition(grid, components);
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      partition.add_source(cell_of(out.nodes[i].position), static_cast<std::int32_t>(i));
    }
    return partition;
  }

  void cover(GeodesicPartition& partition) {
    // Cells still farther than a spacing from every node; the list only
    // shrinks as nodes are added, so each round scans what is left.
    std::vector<std::size_t> uncovered;
    const auto& dist = partition.distance_m();
    for (std::size_t c = 0; c < dist.size(); ++c) {
      if (components.kept(c) && dist[c] > spacing_m) uncovered.push_back(c);
    }
    while (!uncovered.empty()) {
      std::size_t far_cell = uncovered.front();
      std::size_t kept = 0;
      for (std::size_t c : uncovered) {
        if (dist[c] <= spacing_m) continue;
        uncovered[kept++] = c;
        if (dist[c] > dist[far_cell] || (dist[c] == dist[far_cell] && c < far_cell)) far_cell = c;
      }
      uncovered.resize(kept);
      if (uncovered.empty()) break;
      const Point2 p = coverage_position(far_cell);
      const int id = add_node(p, NodeKind::kRoom);
      ++out.coverage_nodes;
      partition.add_source(cell_of(p), id);
    }
  }

  // Candidate edges: node pairs whose geodesic cells touch.
  std::set<std::pair<int, int>> touching_pairs(const GeodesicPartition& partition) const {
    std::set<std::pair<int, int>> pairs;
    const auto& nearest = partition.nearest_node();
    for (int y = 0; y < grid.height_cells; ++y) {
      for (int x = 0; x < grid.width_cells; ++x) {
        const int a = nearest[grid.index(x, y)];
        if (a < 0) continue;
        for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x, y + 1}}) {
          if (!grid.in_bounds(nx, ny)) continue;
          const int b = nearest[grid.index(nx, ny)];
          if (b >= 0 && b != a) pairs.insert({std::min(a, b), std::max(a, b)});
        }
      }
    }
    return pairs;
  }

  static int find(std::vector<int>& parent, int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }

  // Edges between touching, mutually visible nodes. Returns touching pairs
  // that are not visible and join otherwise disconnected parts of the graph.
  std::vector<std::pair<int, int>> connect(const GeodesicPartition& partition) {
    out.edges.clear();
    const double cap = std::max(parameters.robot.radius_m, parameters.human.radius_m) + 2 * grid.resolution_m;
    std::vector<std::pair<int, int>> blocked;
    std::vector<int> parent(out.nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto candidates = touching_pairs(partition);
    candidates.insert(forced.begin(), forced.end());
    for (const auto& [a, b] : candidates) {
      const Point2 pa = out.nodes[a].position, pb = out.nodes[b].position;
      if (!grid_line_of_sight(grid, pa, pb)) {
        blocked.push_back({a, b});
        continue;
      }
      GraphEdge e;
      e.u = NodeId(a);
      e.v = NodeId(b);
      e.length_m = distance(pa, pb);
      e.clearance_m = clearance.segment_clearance_m(pa, pb, cap);
      e.robot_passable = e.clearance_m >= parameters.robot.radius_m;
      e.human_passable = e.clearance_m >= parameters.human.radius_m;
      out.edges.push_back(e);
      parent[find(parent, a)] = find(parent, b);
    }
    drop_redundant_impassable_edges();
    std::vector<std::pair<int, int>> bridges;
    for (const auto& [a, b] : blocked) {
      if (find(parent, a) != find(parent, b)) {
        bridges.push_back({a, b});
        parent[find(parent, a)] = find(parent, b);
      }
    }
    return bridges;
  }

  // An edge too narrow for the robot and the person is only kept where it is
  // the sole link between two parts of the graph (a component must stay
  // connected); elsewhere it is clutter in the picture and in every search.
  void drop_redundant_impassable_edges() {
    std::vector<int> parent(out.nodes.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& e : out.edges) {
      if (e.human_passable) parent[find(parent, e.u.value)] = find(parent, e.v.value);
    }
    std::vector<GraphEdge> kept;
    for (const auto& e : out.edges) {
      if (!e.human_passable) {
        const int a = find(parent, e.u.value), b = find(parent, e.v.value);
        if (a == b) continue;
        parent[a] = b;
      }
      kept.push_back(e);
    }
    out.edges = std::move(kept);
  }

  // Joins two touching regions whose nodes cannot see each other: walks the
  // grid path between them (inside the two regions) and adds nodes where the
  // line of sight breaks, each linked to the previous by a forced edge.
  void bridge(GeodesicPartition& partition, int a, int b) {
    const auto& nearest = partition.nearest_node();
    const std::size_t start = cell_of(out.nodes[a].position), goal = cell_of(out.nodes[b].position);
    std::vector<std::size_t> came_from(grid.cell_count(), SIZE_MAX);
    std::vector<std::size_t> frontier{start};
    came_from[start] = start;
    for (int restricted = 1; restricted >= 0 && came_from[goal] == SIZE_MAX; --restricted) {
      if (!restricted) {  // regions not connected through themselves: use the whole component
        std::fill(came_from.begin(), came_from.end(), SIZE_MAX);
        came_from[start] = start;
        frontier = {start};
      }
      for (std::size_t i = 0; i < frontier.size() && came_from[goal] == SIZE_MAX; ++i) {
        const std::size_t c = frontier[i];
        const int x = static_cast<int>(c % grid.width_cells), y = static_cast<int>(c / grid.width_cells);
        for (const auto& [nx, ny] : {std::pair{x + 1, y}, std::pair{x - 1, y}, std::pair{x, y + 1}, std::pair{x, y - 1}}) {
          if (!grid.in_bounds(nx, ny)) continue;
          const std::size_t m = grid.index(nx, ny);
          if (came_from[m] != SIZE_MAX || !components.kept(m)) continue;
          if (restricted && nearest[m] != a && nearest[m] != b) continue;
          came_from[m] = c;
          frontier.push_back(m);
        }
      }
    }
    if (came_from[goal] == SIZE_MAX) return;  // different components: nothing to bridge
    std::vector<std::size_t> path{goal};
    while (path.back() != start) path.push_back(came_from[path.back()]);
    std::reverse(path.begin(), path.end());
    auto centre = [&](std::size_t c) {
      return Point2{grid.cell_center_x_m(static_cast<int>(c % grid.width_cells)),
                    grid.cell_center_y_m(static_cast<int>(c / grid.width_cells))};
    };
    int current = a;
    std::size_t index = 0;
    while (!grid_line_of_sight(grid, out.nodes[current].position, out.nodes[b].position)) {
      std::size_t next = index + 1;
      for (std::size_t j = path.size() - 1; j > index + 1; --j) {
        if (grid_line_of_sight(grid, out.nodes[current].position, centre(path[j]))) {
          next = j;
          break;
        }
      }
      // The goal cell's centre is not b's position; stop one cell short, from
      // where b is always visible (two adjacent cells form a convex rectangle).
      next = std::min(next, path.size() - 2);
      if (next <= index) break;
      int id = -1;
      if (partition.distance_m()[path[next]] == 0.0f) {  // reuse a node already in that cell
        const int there = nearest[path[next]];
        if (grid_line_of_sight(grid, out.nodes[current].position, out.nodes[there].position)) id = there;
      }
      if (id < 0) {
        id = add_node(centre(path[next]), NodeKind::kCorridor);
        partition.add_source(path[next], id);
        ++out.bridge_nodes;
      }
      forced.insert({std::min(current, id), std::max(current, id)});
      current = id;
      index = next;
    }
    if (current != b) forced.insert({std::min(current, b), std::max(current, b)});
  }

  std::set<std::pair<int, int>> forced;  // mutually visible pairs that must be edges
};

}  // namespace

BuiltGraph build_graph(const OccupancyGrid& grid, const FreeComponents& components, const ClearanceField& clearance,
                       const std::vector<SkeletonSegment>& skeleton_segments, const std::vector<FixedNode>& fixed,
                       const AgentParameters& parameters) {
  Builder b(grid, components, clearance, parameters);
  for (const auto& f : fixed) b.add_node(f.position, NodeKind::kDestination, f.name);
  Skeleton skeleton = make_skeleton(skeleton_segments, grid, clearance);
  prune_spurs(skeleton, parameters.graph.node_spacing_m);
  b.place_skeleton_nodes(skeleton);

  GeodesicPartition partition = b.partition_all();
  for (int round = 0;; ++round) {
    b.cover(partition);
    const auto bridges = b.connect(partition);
    if (bridges.empty() || round >= 20) break;
    // Bridge nodes join the partition incrementally: add_source only
    // relaxes the cells they are now nearest to.
    for (const auto& [u, v] : bridges) b.bridge(partition, u, v);
  }
  b.out.cell_to_node = partition.nearest_node();
  double far_m = 0.0;
  partition.farthest_cell(&far_m);
  b.out.max_cell_to_node_m = std::max(0.0, far_m);
  return std::move(b.out);
}

}  // namespace foresight::detail
