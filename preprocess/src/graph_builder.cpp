#include "graph_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>

#include "edge_paths.hpp"
#include "foresight/preprocess/geodesic_partition.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/polyline.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight::detail {
namespace {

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
        length += distance_m(s.position[current], s.position[next]);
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
          if (distance_m(p, q) < r) return true;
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
  const WalkableRegions& regions;
  const ClearanceField& clearance;
  const AgentParameters& parameters;
  double spacing_m;
  double min_separation_m;
  double robot_radius_m;  // the footprint's inscribed radius for polygons
  std::size_t fixed_count = 0;
  BuiltGraph out;
  NodeSpacing hash;

  Builder(const OccupancyGrid& g, const WalkableRegions& r, const ClearanceField& cl, const AgentParameters& p)
      : grid(g),
        regions(r),
        clearance(cl),
        parameters(p),
        spacing_m(p.graph.node_spacing_m),
        min_separation_m(0.6 * p.graph.node_spacing_m),
        robot_radius_m(inscribed_robot_radius_m(p.robot)),
        hash(0.6 * p.graph.node_spacing_m) {}

  std::size_t cell_of(Point2 p) const { return grid.index(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m)); }
  bool in_walkable_cell(Point2 p) const {
    const int x = grid.world_to_cell_x(p.x_m), y = grid.world_to_cell_y(p.y_m);
    return grid.in_bounds(x, y) && regions.walkable(grid.index(x, y));
  }
  bool drivable_node(std::size_t node) const { return regions.drivable(cell_of(out.nodes[node].position)); }
  Point2 centre(std::size_t c) const {
    return {grid.cell_center_x_m(static_cast<int>(c % grid.width_cells)),
            grid.cell_center_y_m(static_cast<int>(c / grid.width_cells))};
  }
  // Exact clearance of the point near walls (a node in the middle of a
  // two-cell slit sits on a cell corner, where the cell-centre value is half a
  // cell too small); the distance transform beyond the radii that matter.
  double clearance_cap_m() const {
    return std::max(parameters.robot.radius_m, parameters.human.radius_m) + 2 * grid.resolution_m;
  }
  float clearance_at(Point2 p) const {
    const double cap = clearance_cap_m();
    const double exact = clearance.point_clearance_m(p, cap);
    if (exact < cap) return static_cast<float>(exact);
    return std::max(static_cast<float>(cap),
                    clearance.cell_clearance_m(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m)));
  }

  int add_node(Point2 p, NodeKind kind, std::string name = {}) {
    // On a drivable cell but too close to a wall for the robot (off the
    // cell's centre): the centre, which clears it.
    const std::size_t cell = cell_of(p);
    if (regions.drivable(cell) && clearance.point_clearance_m(p, robot_radius_m) < robot_radius_m - 1e-9) {
      p = centre(cell);
    }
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
    // Only where a person fits: skeleton points between clutter specks or in
    // slits make poor nodes; coverage fills such areas from better places.
    if (!in_walkable_cell(p) || hash.has_node_within(p, min_separation_m)) return false;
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
      const std::vector<double> cumulative = cumulative_lengths(chain);
      const double length = cumulative.back();
      const int pieces = std::max(1, static_cast<int>(std::lround(length / spacing_m)));
      for (int k = 1; k < pieces; ++k) try_add(point_at(chain, cumulative, length * k / pieces), NodeKind::kCorridor);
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

  GeodesicPartition partition_all() const {
    GeodesicPartition partition(grid, regions.region);
    std::vector<std::pair<std::size_t, std::int32_t>> sources;
    for (std::size_t i = 0; i < out.nodes.size(); ++i) {
      sources.emplace_back(cell_of(out.nodes[i].position), static_cast<std::int32_t>(i));
    }
    partition.add_sources(sources);
    return partition;
  }

  // Where an uncovered cell is farthest from every node, add a node near it:
  // up to 0.75 spacing away, in sight, where the clearance is largest (capped
  // at what the robot needs, so it does not hug a wall), but at least 0.55
  // spacing (straight line, so along any path too) from every other node, so
  // that it is never merged away.
  Point2 coverage_position(std::size_t far_cell) const {
    const int fx = static_cast<int>(far_cell % grid.width_cells), fy = static_cast<int>(far_cell / grid.width_cells);
    const Point2 far = centre(far_cell);
    const std::int32_t region = regions.region[far_cell];
    const double reach = 0.75 * spacing_m;
    const double keep_away_m = 0.55 * spacing_m;
    const int r = std::max(1, static_cast<int>(reach / grid.resolution_m));
    const double cap = std::max(0.5 * spacing_m, parameters.robot.radius_m + 2 * grid.resolution_m);
    auto same_region = [&](int x, int y) { return grid.in_bounds(x, y) && regions.region[grid.index(x, y)] == region; };
    Point2 best = far;
    double best_score = -1.0;
    for (int y = fy - r; y <= fy + r; ++y) {
      for (int x = fx - r; x <= fx + r; ++x) {
        if (!same_region(x, y)) continue;
        const Point2 p{grid.cell_center_x_m(x), grid.cell_center_y_m(y)};
        if (hash.has_node_within(p, keep_away_m)) continue;
        const double d = distance_m(p, far);
        if (d > reach) continue;
        const double score = std::min<double>(clearance.cell_clearance_m(x, y), cap) - 1e-3 * d;
        if (score > best_score && segment_through_cells(grid, far, p, same_region)) {
          best_score = score;
          best = p;
        }
      }
    }
    return best;
  }

  void cover(GeodesicPartition& partition) {
    // The farthest cell still farther than a spacing from every node (ties:
    // the smaller cell index), by a lazy max-heap: a node added only lowers
    // distances, so an entry whose stored distance is above its cell's
    // current one is pushed again with the current one. The top entry whose
    // distance is current is then the farthest cell: every other cell's
    // current distance is at most its stored one. A scan of all uncovered
    // cells per added node gave the same cell in time cells x nodes
    // (docs/benchmarks.md, "Building scale").
    using Entry = std::pair<float, std::uint32_t>;  // (distance, cell); cells fit: max_grid_cells
    auto farther = [](const Entry& a, const Entry& b) {
      return a.first != b.first ? a.first < b.first : a.second > b.second;
    };
    const auto& dist = partition.distance_m();
    std::vector<Entry> heap;
    for (std::size_t c = 0; c < dist.size(); ++c) {
      if (regions.walkable(c) && dist[c] > spacing_m) heap.emplace_back(dist[c], static_cast<std::uint32_t>(c));
    }
    std::make_heap(heap.begin(), heap.end(), farther);
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), farther);
      const Entry top = heap.back();
      heap.pop_back();
      const float now = dist[top.second];
      if (!(now > spacing_m)) continue;  // covered meanwhile
      if (now != top.first) {            // nearer a node since: back in with its distance
        heap.emplace_back(now, top.second);
        std::push_heap(heap.begin(), heap.end(), farther);
        continue;
      }
      const std::size_t far_cell = top.second;
      const Point2 p = coverage_position(far_cell);
      const int id = add_node(p, NodeKind::kRoom);
      ++out.coverage_nodes;
      partition.add_source(cell_of(p), id);
    }
  }

  // Every robot region holds a node the robot can stand on: where one has
  // none, a node goes to its widest cell.
  void ensure_robot_region_nodes(GeodesicPartition& partition) {
    std::vector<char> has_node(static_cast<std::size_t>(regions.robot_region_count), 0);
    for (const auto& n : out.nodes) {
      const std::int32_t r = regions.robot_region[cell_of(n.position)];
      if (r >= 0) has_node[static_cast<std::size_t>(r)] = 1;
    }
    std::vector<std::size_t> widest(has_node.size(), SIZE_MAX);
    for (std::size_t c = 0; c < regions.robot_region.size(); ++c) {
      const std::int32_t r = regions.robot_region[c];
      if (r < 0 || has_node[static_cast<std::size_t>(r)]) continue;
      std::size_t& w = widest[static_cast<std::size_t>(r)];
      const int x = static_cast<int>(c % grid.width_cells), y = static_cast<int>(c / grid.width_cells);
      if (w == SIZE_MAX ||
          clearance.cell_clearance_m(x, y) > clearance.cell_clearance_m(static_cast<int>(w % grid.width_cells),
                                                                        static_cast<int>(w / grid.width_cells))) {
        w = c;
      }
    }
    for (std::size_t c : widest) {
      if (c == SIZE_MAX) continue;
      const int id = add_node(centre(c), NodeKind::kRoom);
      ++out.robot_region_nodes;
      partition.add_source(c, id);
    }
  }

  // Nodes whose walkable path to a neighbour (their edge) is shorter than
  // half a spacing (pockets of SLAM noise breed such clusters) are merged
  // into one: a destination wins, then a node the robot can stand on, then
  // the wider, then the older. Returns whether any node went; the edges are
  // then stale.
  bool merge_close_nodes() {
    auto rank = [&](std::size_t k) {
      return std::make_tuple(k < fixed_count ? 1 : 0, drivable_node(k) ? 1 : 0, out.nodes[k].clearance_m,
                             -static_cast<long long>(k));
    };
    std::vector<const GraphEdge*> close;
    for (const auto& e : out.edges) {
      if (e.length_m < 0.5 * spacing_m) close.push_back(&e);
    }
    std::stable_sort(close.begin(), close.end(),
                     [](const GraphEdge* l, const GraphEdge* r) { return l->length_m < r->length_m; });
    std::vector<char> removed(out.nodes.size(), 0);
    bool any = false;
    for (const GraphEdge* e : close) {
      const std::size_t a = e->u.index(), b = e->v.index();
      if (removed[a] || removed[b]) continue;
      if (a < fixed_count && b < fixed_count) continue;  // two destinations stay two nodes
      removed[rank(a) < rank(b) ? a : b] = 1;
      any = true;
    }
    if (!any) return false;
    std::vector<GraphNode> kept;
    hash = NodeSpacing(min_separation_m);
    for (std::size_t k = 0; k < out.nodes.size(); ++k) {
      if (removed[k]) {
        ++out.merged_nodes;
        continue;
      }
      hash.add(out.nodes[k].position);
      kept.push_back(std::move(out.nodes[k]));
    }
    out.nodes = std::move(kept);
    out.edges.clear();
    return true;
  }

  // The robot drives a path when it stays on drivable cells and its exact
  // clearance falls short of the robot's radius by at most the dip of a step
  // between two points that clear it, 0.8 cell apart either side of the
  // middle (a node off its cell centre to a neighbouring centre):
  // r - sqrt(r^2 - (0.8 res)^2), 3 mm at 5 cm cells, 8 cm at 25 cm cells.
  double robot_tolerance_m() const {
    const double half_step = 0.8 * grid.resolution_m;
    return robot_radius_m - std::sqrt(std::max(0.0, robot_radius_m * robot_radius_m - half_step * half_step));
  }
  bool robot_segment(Point2 a, Point2 b) const {
    const double need = robot_radius_m - robot_tolerance_m();
    return clearance.segment_clearance_m(a, b, need) >= need;
  }
  bool drivable_path(const std::vector<Point2>& path) const {
    if (!polyline_on_cells(grid, regions.robot_region, path)) return false;
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (!robot_segment(path[i - 1], path[i])) return false;
    }
    return true;
  }
  std::vector<Point2> pull_drivable(Point2 from, const std::vector<std::size_t>& cells, Point2 to) const {
    std::vector<Point2> path = pull_string(grid, regions.robot_region, from, cells, to,
                                           [&](Point2 a, Point2 b) { return robot_segment(a, b); });
    return drivable_path(path) ? path : std::vector<Point2>{};
  }

  GraphEdge make_edge(std::int32_t a, std::int32_t b, std::vector<Point2> path, bool drivable) const {
    GraphEdge e;
    e.u = NodeId(a);
    e.v = NodeId(b);
    e.path = std::move(path);
    e.length_m = polyline_length_m(e.path);
    double c = clearance_cap_m();
    for (std::size_t i = 1; i < e.path.size() && c > 0.0; ++i) {
      c = std::min(c, clearance.segment_clearance_m(e.path[i - 1], e.path[i], c));
    }
    e.clearance_m = c;
    e.human_passable = true;
    e.robot_passable = drivable;
    return e;
  }

  // One edge per touching pair of walkable cells, along the shortest
  // walkable path between the two nodes. It is robot-passable when that path,
  // or a drivable one at most half as long again, stays on drivable cells.
  void connect(const GeodesicPartition& partition) {
    out.edges.clear();
    const auto& nearest = partition.nearest_node();
    for (const auto& crossing : boundary_crossings(grid, partition)) {
      const std::vector<std::size_t> cells = crossing_cells(partition, crossing);
      const Point2 pa = out.nodes[static_cast<std::size_t>(crossing.a)].position;
      const Point2 pb = out.nodes[static_cast<std::size_t>(crossing.b)].position;
      // The shortest walkable path, taut; drivable as it is, or on the
      // drivable cells, or by a short drivable detour (inside the ellipse of
      // points whose distances to the two nodes add up to the limit).
      std::vector<Point2> walk = pull_string(grid, regions.region, pa, cells, pb);
      std::vector<Point2> path;
      if (drivable_path(walk)) {
        path = walk;
      } else if (std::all_of(cells.begin(), cells.end(), [&](std::size_t c) { return regions.drivable(c); })) {
        path = pull_drivable(pa, cells, pb);
      }
      if (path.empty() && regions.drivable(cells.front()) && regions.drivable(cells.back())) {
        const double limit_m = 1.5 * cell_path_length_m(grid, cells) + 2.0 * grid.resolution_m;
        const std::vector<std::size_t> detour =
            shortest_cell_path(grid, cells.front(), cells.back(), [&](std::size_t c) {
              const Point2 p = centre(c);
              return regions.drivable(c) && distance_m(p, pa) + distance_m(p, pb) <= limit_m;
            });
        if (!detour.empty() && cell_path_length_m(grid, detour) <= limit_m) {
          path = pull_drivable(pa, detour, pb);
          out.robot_detours += path.empty() ? 0 : 1;
        }
      }
      const bool drivable = !path.empty();
      if (!drivable) path = std::move(walk);
      if (path.empty()) continue;  // cannot happen: partition steps stay on walkable cells
      out.edges.push_back(make_edge(crossing.a, crossing.b, std::move(path), drivable));
    }
    // Two destinations in one cell: the earlier owns the cell; the later is
    // joined to it inside the cell.
    for (std::size_t k = 0; k < out.nodes.size(); ++k) {
      const std::int32_t owner = nearest[cell_of(out.nodes[k].position)];
      if (owner < 0 || owner == static_cast<std::int32_t>(k)) continue;
      const auto a = static_cast<std::int32_t>(std::min<std::size_t>(k, static_cast<std::size_t>(owner)));
      const auto b = static_cast<std::int32_t>(std::max<std::size_t>(k, static_cast<std::size_t>(owner)));
      const bool drivable = regions.drivable(cell_of(out.nodes[k].position));
      out.edges.push_back(make_edge(
          a, b, {out.nodes[static_cast<std::size_t>(a)].position, out.nodes[static_cast<std::size_t>(b)].position},
          drivable));
    }
  }

  static std::size_t find(std::vector<std::size_t>& parent, std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }

  // Each robot region's nodes form one component over robot-passable edges:
  // a partition of the drivable cells among the nodes standing on them
  // gives candidate links along drivable paths; the shortest ones that join
  // two components are added (or replace a human-only edge's path), as in
  // Kruskal's algorithm.
  void connect_robot_regions() {
    const std::size_t n = out.nodes.size();
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> edge_of;
    for (std::size_t i = 0; i < out.edges.size(); ++i) {
      const GraphEdge& e = out.edges[i];
      edge_of[{e.u.value, e.v.value}] = i;
      if (e.robot_passable) parent[find(parent, e.u.index())] = find(parent, e.v.index());
    }
    GeodesicPartition robot(grid, regions.robot_region);
    std::vector<std::pair<std::size_t, std::int32_t>> sources;
    for (std::size_t k = 0; k < n; ++k) {
      if (drivable_node(k)) sources.emplace_back(cell_of(out.nodes[k].position), static_cast<std::int32_t>(k));
    }
    robot.add_sources(sources);
    std::vector<BoundaryCrossing> crossings = boundary_crossings(grid, robot);
    std::stable_sort(crossings.begin(), crossings.end(),
                     [](const BoundaryCrossing& l, const BoundaryCrossing& r) { return l.length_m < r.length_m; });
    for (const auto& crossing : crossings) {
      const auto a = static_cast<std::size_t>(crossing.a), b = static_cast<std::size_t>(crossing.b);
      if (find(parent, a) == find(parent, b)) continue;
      std::vector<Point2> path =
          pull_drivable(out.nodes[a].position, crossing_cells(robot, crossing), out.nodes[b].position);
      if (path.empty()) continue;  // grazes a corner: the next crossing may join the two
      GraphEdge e = make_edge(crossing.a, crossing.b, std::move(path), true);
      auto it = edge_of.find({crossing.a, crossing.b});
      if (it != edge_of.end()) {
        out.edges[it->second] = std::move(e);
      } else {
        edge_of[{crossing.a, crossing.b}] = out.edges.size();
        out.edges.push_back(std::move(e));
      }
      ++out.robot_links;
      parent[find(parent, a)] = find(parent, b);
    }
  }
};

}  // namespace

BuiltGraph build_graph(const OccupancyGrid& grid, const WalkableRegions& regions, const ClearanceField& clearance,
                       const std::vector<SkeletonSegment>& skeleton_segments, const std::vector<FixedNode>& fixed,
                       const AgentParameters& parameters) {
  Builder b(grid, regions, clearance, parameters);
  for (const auto& f : fixed) b.add_node(f.position, NodeKind::kDestination, f.name);
  b.fixed_count = fixed.size();
  Skeleton skeleton = make_skeleton(skeleton_segments, grid, clearance);
  prune_spurs(skeleton, parameters.graph.node_spacing_m);
  b.place_skeleton_nodes(skeleton);

  GeodesicPartition partition = b.partition_all();
  for (int round = 0;; ++round) {
    b.cover(partition);
    b.ensure_robot_region_nodes(partition);
    b.connect(partition);
    if (round >= 8 || !b.merge_close_nodes()) break;
    partition = b.partition_all();
  }
  b.connect_robot_regions();

  b.out.cell_to_node = partition.nearest_over_free_cells();
  b.out.node_region.resize(b.out.nodes.size());
  for (std::size_t k = 0; k < b.out.nodes.size(); ++k)
    b.out.node_region[k] = regions.region[b.cell_of(b.out.nodes[k].position)];
  double far_m = 0.0;
  partition.farthest_cell(&far_m);
  b.out.max_cell_to_node_m = std::max(0.0, far_m);
  return std::move(b.out);
}

}  // namespace foresight::detail
