#include "foresight/planning/routes/person_model_builder.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/edge_path.hpp"

namespace foresight {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

constexpr double kInfinity = std::numeric_limits<double>::max();
constexpr double kRowSumTolerance = 1e-6;

[[noreturn]] void fail(const std::string& message) { throw std::invalid_argument("person model: " + message); }

std::string format_m(double v) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << v;
  return out.str();
}

// The graph the person walks on: human-passable edges only. A human-only
// passage is included; robot-only edges are not.
struct HumanGraph {
  Graph graph;
  // Per node: (neighbour, shortest edge length), sorted by neighbour id.
  std::vector<std::vector<std::pair<std::int32_t, double>>> neighbours;

  explicit HumanGraph(const CompiledMap& map) : graph(map.nodes.size()), neighbours(map.nodes.size()) {
    const auto n = static_cast<std::int32_t>(map.nodes.size());
    for (std::size_t e = 0; e < map.edges.size(); ++e) {
      const GraphEdge& edge = map.edges[e];
      if (edge.u.value < 0 || edge.u.value >= n || edge.v.value < 0 || edge.v.value >= n) {
        fail("edge " + std::to_string(e) + " references a node outside the graph");
      }
      if (!(edge.length_m >= 0.0) || !std::isfinite(edge.length_m)) {
        fail("edge " + std::to_string(e) + " has an invalid length");
      }
      if (!edge.human_passable || edge.u == edge.v) continue;
      boost::add_edge(edge.u.index(), edge.v.index(), edge.length_m, graph);
      add_neighbour(edge.u.value, edge.v.value, edge.length_m);
      add_neighbour(edge.v.value, edge.u.value, edge.length_m);
    }
    for (auto& list : neighbours) std::sort(list.begin(), list.end());
  }

  bool adjacent(std::int32_t a, std::int32_t b) const { return edge_length_m(a, b) < kInfinity; }
  // Length of the shortest human-passable edge a-b; kInfinity if none.
  double edge_length_m(std::int32_t a, std::int32_t b) const {
    const auto& list = neighbours[static_cast<std::size_t>(a)];
    auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(b, -kInfinity));
    return it != list.end() && it->first == b ? it->second : kInfinity;
  }
  // Length of a node sequence, summed from its start (the same sequence
  // always gives the same value).
  double length_m(const std::vector<std::int32_t>& path) const {
    double sum = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k) sum += edge_length_m(path[k - 1], path[k]);
    return sum;
  }

 private:
  void add_neighbour(std::int32_t a, std::int32_t b, double length_m) {
    auto& list = neighbours[static_cast<std::size_t>(a)];
    for (auto& [id, len] : list) {
      if (id == b) {
        len = std::min(len, length_m);
        return;
      }
    }
    list.emplace_back(b, length_m);
  }
};

// Shortest human paths from one source (Boost.Graph Dijkstra with a
// predecessor map). Among equally short paths the predecessor of each node is
// its smallest-id neighbour on a shortest path, so the result does not depend
// on the order of the map's edges.
struct ShortestTree {
  std::int32_t source = -1;
  std::vector<double> dist_m;  // kInfinity where unreachable
  std::vector<std::int32_t> predecessor;

  bool reaches(std::int32_t v) const { return dist_m[static_cast<std::size_t>(v)] < kInfinity; }

  // Nodes from `source` to `target`; empty if unreachable.
  std::vector<std::int32_t> path_to(std::int32_t target) const {
    if (!reaches(target)) return {};
    std::vector<std::int32_t> out{target};
    while (out.back() != source) {
      out.push_back(predecessor[static_cast<std::size_t>(out.back())]);
      assert(out.size() <= dist_m.size());
    }
    std::reverse(out.begin(), out.end());
    return out;
  }
};

ShortestTree shortest_tree(const HumanGraph& g, std::int32_t source) {
  const std::size_t n = g.neighbours.size();
  ShortestTree tree;
  tree.source = source;
  tree.dist_m.assign(n, kInfinity);
  std::vector<Vertex> boost_predecessor(n);
  const auto index = boost::get(boost::vertex_index, g.graph);
  boost::dijkstra_shortest_paths(
      g.graph, static_cast<Vertex>(source),
      boost::predecessor_map(boost::make_iterator_property_map(boost_predecessor.begin(), index))
          .distance_map(boost::make_iterator_property_map(tree.dist_m.begin(), index)));
  tree.predecessor.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v) {
    if (static_cast<std::int32_t>(v) == source || !tree.reaches(static_cast<std::int32_t>(v))) continue;
    const double dv = tree.dist_m[v];
    const double tolerance = 1e-9 * std::max(1.0, dv);
    std::int32_t best = -1;
    for (const auto& [u, len] : g.neighbours[v]) {
      const double du = tree.dist_m[static_cast<std::size_t>(u)];
      if (du < dv && du + len <= dv + tolerance) {
        best = u;  // neighbours are sorted by id: the first match is the smallest
        break;
      }
    }
    // Only zero-length edges leave no strictly closer neighbour; keep Boost's.
    tree.predecessor[v] = best >= 0 ? best : static_cast<std::int32_t>(boost_predecessor[v]);
  }
  return tree;
}

class TreeCache {
 public:
  explicit TreeCache(const HumanGraph& g) : graph_(g) {}
  const ShortestTree& from(std::int32_t source) {
    auto it = trees_.find(source);
    if (it == trees_.end()) it = trees_.emplace(source, shortest_tree(graph_, source)).first;
    return it->second;
  }

 private:
  const HumanGraph& graph_;
  std::map<std::int32_t, ShortestTree> trees_;
};

struct Context {
  const CompiledMap& map;
  HumanGraph graph;
  TreeCache trees;

  explicit Context(const CompiledMap& m) : map(m), graph(m), trees(graph) {}

  std::int32_t node_count() const { return static_cast<std::int32_t>(map.nodes.size()); }
  std::int32_t destination_node(std::int32_t d) const {
    return map.destinations[static_cast<std::size_t>(d)].node.value;
  }
  std::string destination_label(std::int32_t d) const {
    return "destination " + std::to_string(d) + " '" + map.destinations[static_cast<std::size_t>(d)].name + "'";
  }
  // The walk through `nodes` along the edges' paths.
  std::vector<Point2> polyline(const std::vector<std::int32_t>& nodes) const {
    std::vector<NodeId> ids;
    ids.reserve(ids.size() + nodes.size());
    for (std::int32_t v : nodes) ids.emplace_back(v);
    return node_route_polyline(map, ids, /*robot=*/false);
  }

  // a .. b on human-passable edges (just {a} if a == b); empty if unreachable.
  std::vector<std::int32_t> join(std::int32_t a, std::int32_t b) {
    if (a == b) return {a};
    if (graph.adjacent(a, b)) return {a, b};
    return trees.from(a).path_to(b);
  }
};

void validate_options(const PathGenerationOptions& o) {
  if (o.max_detours < 0) fail("max_detours must be >= 0");
  if (!(o.max_detour_ratio >= 1.0) || !std::isfinite(o.max_detour_ratio)) fail("max_detour_ratio must be >= 1");
  if (!(o.max_shared_fraction >= 0.0 && o.max_shared_fraction <= 1.0)) fail("max_shared_fraction must be in [0, 1]");
  if (!(o.shortest_weight > 0.0) || !std::isfinite(o.shortest_weight)) fail("shortest_weight must be > 0");
  if (!(o.detour_weight > 0.0) || !std::isfinite(o.detour_weight)) fail("detour_weight must be > 0");
}

void validate_destinations(const CompiledMap& map) {
  for (std::size_t d = 0; d < map.destinations.size(); ++d) {
    const NodeId node = map.destinations[d].node;
    if (!node.valid() || node.index() >= map.nodes.size()) {
      fail("destination " + std::to_string(d) + " '" + map.destinations[d].name + "' has no graph node");
    }
  }
}

std::vector<std::vector<double>> build_transitions(const Context& ctx, const std::vector<TransitionInput>& given) {
  const auto d_count = static_cast<std::int32_t>(ctx.map.destinations.size());
  const auto d = static_cast<std::size_t>(d_count);
  std::vector<std::vector<double>> transition(d, std::vector<double>(d, 0.0));
  std::vector<char> row_given(d, 0);
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (std::size_t k = 0; k < given.size(); ++k) {
    const TransitionInput& t = given[k];
    const std::string label = "transition " + std::to_string(k);
    if (t.from < 0 || t.from >= d_count || t.to < 0 || t.to >= d_count) {
      fail(label + " refers to a destination index outside [0, " + std::to_string(d_count) + ")");
    }
    if (!(t.probability >= 0.0) || !std::isfinite(t.probability)) {
      fail(label + " (" + ctx.destination_label(t.from) + " -> " + ctx.destination_label(t.to) +
           ") has a negative or non-finite probability");
    }
    if (t.from == t.to && t.probability > 0.0) {
      fail(label + " goes from " + ctx.destination_label(t.from) + " to itself");
    }
    if (!seen.insert({t.from, t.to}).second) {
      fail(label + " repeats the pair " + ctx.destination_label(t.from) + " -> " + ctx.destination_label(t.to));
    }
    transition[static_cast<std::size_t>(t.from)][static_cast<std::size_t>(t.to)] = t.probability;
    row_given[static_cast<std::size_t>(t.from)] = 1;
  }
  if (d < 2) return transition;  // one destination: the person stays; row all zero
  for (std::size_t i = 0; i < d; ++i) {
    if (!row_given[i]) {
      for (std::size_t j = 0; j < d; ++j) transition[i][j] = i == j ? 0.0 : 1.0 / static_cast<double>(d - 1);
    }
    double sum = 0.0;
    for (double p : transition[i]) sum += p;
    if (std::abs(sum - 1.0) > kRowSumTolerance) {
      std::ostringstream msg;
      msg.precision(9);
      msg << "transition probabilities from " << ctx.destination_label(static_cast<std::int32_t>(i)) << " sum to "
          << sum << ", not 1";
      fail(msg.str());
    }
  }
  return transition;
}

// Maps a metric polyline onto the graph (see the header).
TypicalPath map_given_path(Context& ctx, const PathInput& in, std::size_t index) {
  const auto d_count = static_cast<std::int32_t>(ctx.map.destinations.size());
  const std::string label = "path " + std::to_string(index);
  if (in.from < 0 || in.from >= d_count || in.to < 0 || in.to >= d_count) {
    fail(label + " refers to a destination index outside [0, " + std::to_string(d_count) + ")");
  }
  const std::string where = label + " (" + ctx.destination_label(in.from) + " -> " + ctx.destination_label(in.to) + ")";
  if (in.from == in.to) fail(where + " starts and ends at the same destination");
  if (!(in.weight > 0.0) || !std::isfinite(in.weight)) fail(where + " must have a weight > 0");
  if (in.points.size() < 2) fail(where + " needs at least 2 points");
  const OccupancyGrid& grid = ctx.map.grid;
  if (!(grid.resolution_m > 0.0) || ctx.map.cell_node_count() != grid.cell_count()) {
    fail(where + " cannot be mapped: the map has no cell -> node table");
  }

  // Sample every quarter cell; collapse repeated nodes.
  const double step_m = grid.resolution_m / 4.0;
  std::vector<std::int32_t> sampled;
  for (std::size_t k = 0; k + 1 < in.points.size(); ++k) {
    const Point2 a = in.points[k], b = in.points[k + 1];
    if (!std::isfinite(a.x_m) || !std::isfinite(a.y_m) || !std::isfinite(b.x_m) || !std::isfinite(b.y_m)) {
      fail(where + " has a non-finite point");
    }
    const double length_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const auto steps = std::max<long>(1, static_cast<long>(std::ceil(length_m / step_m)));
    for (long i = k == 0 ? 0 : 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(steps);
      const double x = a.x_m + t * (b.x_m - a.x_m), y = a.y_m + t * (b.y_m - a.y_m);
      const NodeId node = ctx.map.node_at(x, y);
      if (!node.valid() || node.value >= ctx.node_count()) {
        fail(where + " leaves free space at (" + format_m(x) + ", " + format_m(y) + ") m");
      }
      if (sampled.empty() || sampled.back() != node.value) sampled.push_back(node.value);
    }
  }

  auto joined = [&](std::int32_t a, std::int32_t b) {
    auto nodes = ctx.join(a, b);
    if (nodes.empty()) {
      fail(where + " cannot be joined on human-passable edges: no human path from node " + std::to_string(a) +
           " to node " + std::to_string(b));
    }
    return nodes;
  };
  const std::int32_t from_node = ctx.destination_node(in.from), to_node = ctx.destination_node(in.to);
  const std::vector<std::int32_t> prefix = joined(from_node, sampled.front());
  const std::vector<std::int32_t> suffix = joined(sampled.back(), to_node);

  TypicalPath out;
  out.from = in.from;
  out.to = in.to;
  out.weight = in.weight;
  std::vector<std::int32_t> nodes = prefix;
  for (std::size_t k = 1; k < sampled.size(); ++k) {
    const auto gap = joined(sampled[k - 1], sampled[k]);
    nodes.insert(nodes.end(), gap.begin() + 1, gap.end());
  }
  nodes.insert(nodes.end(), suffix.begin() + 1, suffix.end());
  for (std::int32_t v : nodes) out.nodes.emplace_back(v);

  // From the destination node along the edges to where the given polyline
  // starts, the polyline, and from where it ends along the edges again.
  if (prefix.size() > 1) {
    out.points = ctx.polyline(prefix);
    out.points.pop_back();
  }
  out.points.insert(out.points.end(), in.points.begin(), in.points.end());
  if (suffix.size() > 1) {
    const std::vector<Point2> tail = ctx.polyline(suffix);
    out.points.insert(out.points.end(), tail.begin() + 1, tail.end());
  }
  return out;
}

// Interior nodes of a path and their human-passable neighbours.
class NearMask {
 public:
  explicit NearMask(std::size_t n) : mark_(n, 0) {}
  void set(const HumanGraph& g, const std::vector<std::int32_t>& path, char value) {
    for (std::size_t k = 1; k + 1 < path.size(); ++k) {
      const auto v = static_cast<std::size_t>(path[k]);
      mark_[v] = value;
      for (const auto& nb : g.neighbours[v]) mark_[static_cast<std::size_t>(nb.first)] = value;
    }
  }
  // Fraction of `path`'s interior nodes that are marked; 0 for no interior.
  double fraction(const std::vector<std::int32_t>& path) const {
    if (path.size() < 3) return 0.0;
    std::size_t shared = 0;
    for (std::size_t k = 1; k + 1 < path.size(); ++k) shared += mark_[static_cast<std::size_t>(path[k])] ? 1 : 0;
    return static_cast<double>(shared) / static_cast<double>(path.size() - 2);
  }

 private:
  std::vector<char> mark_;
};

struct Candidate {
  double length_m = 0.0;
  std::vector<std::int32_t> nodes;
};

std::vector<TypicalPath> generate_paths(Context& ctx, std::int32_t from, std::int32_t to,
                                        const PathGenerationOptions& options) {
  const std::int32_t s = ctx.destination_node(from), t = ctx.destination_node(to);
  auto make_path = [&](const std::vector<std::int32_t>& nodes, double weight) {
    TypicalPath p;
    p.from = from;
    p.to = to;
    p.weight = weight;
    for (std::int32_t v : nodes) p.nodes.emplace_back(v);
    p.points = ctx.polyline(nodes);
    return p;
  };
  if (s == t) return {make_path({s}, options.shortest_weight)};

  const ShortestTree& from_tree = ctx.trees.from(s);
  const ShortestTree& to_tree = ctx.trees.from(t);
  if (!from_tree.reaches(t)) {
    fail(ctx.destination_label(from) + " cannot reach " + ctx.destination_label(to) +
         " on human-passable edges, but the transition probability is > 0");
  }
  const std::vector<std::int32_t> shortest = from_tree.path_to(t);
  std::vector<TypicalPath> out{make_path(shortest, options.shortest_weight)};
  if (options.max_detours == 0) return out;

  const double shortest_m = from_tree.dist_m[static_cast<std::size_t>(t)];
  const double limit_m = options.max_detour_ratio * shortest_m + 1e-9 * std::max(1.0, shortest_m);
  const std::size_t n = ctx.map.nodes.size();
  std::vector<Candidate> candidates;
  std::vector<char> on_path(n, 0);
  for (std::int32_t v = 0; v < ctx.node_count(); ++v) {
    if (v == s || v == t || !from_tree.reaches(v) || !to_tree.reaches(v)) continue;
    const double length_m = from_tree.dist_m[static_cast<std::size_t>(v)] + to_tree.dist_m[static_cast<std::size_t>(v)];
    if (length_m > limit_m) continue;
    Candidate c;
    c.nodes = from_tree.path_to(v);
    const std::vector<std::int32_t> back = to_tree.path_to(v);  // t .. v
    c.nodes.insert(c.nodes.end(), back.rbegin() + 1, back.rend());
    c.length_m = ctx.graph.length_m(c.nodes);
    bool simple = true;
    for (std::int32_t u : c.nodes) {
      char& mark = on_path[static_cast<std::size_t>(u)];
      if (mark) simple = false;
      mark = 1;
    }
    for (std::int32_t u : c.nodes) on_path[static_cast<std::size_t>(u)] = 0;
    if (simple && c.nodes != shortest) candidates.push_back(std::move(c));
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.length_m != b.length_m) return a.length_m < b.length_m;
    return a.nodes < b.nodes;
  });

  std::vector<std::vector<std::int32_t>> kept{shortest};
  std::vector<NearMask> kept_masks;
  kept_masks.emplace_back(n);
  kept_masks.back().set(ctx.graph, shortest, 1);
  NearMask scratch(n);
  std::set<std::vector<std::int32_t>> tried;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(kept.size()) - 1 >= options.max_detours) break;
    if (!tried.insert(c.nodes).second) continue;
    scratch.set(ctx.graph, c.nodes, 1);
    bool distinct = true;
    for (std::size_t k = 0; k < kept.size() && distinct; ++k) {
      const double overlap = std::max(kept_masks[k].fraction(c.nodes), scratch.fraction(kept[k]));
      distinct = overlap <= options.max_shared_fraction + 1e-12;
    }
    scratch.set(ctx.graph, c.nodes, 0);
    if (!distinct) continue;
    kept.push_back(c.nodes);
    kept_masks.emplace_back(n);
    kept_masks.back().set(ctx.graph, c.nodes, 1);
    out.push_back(make_path(c.nodes, options.detour_weight));
  }
  return out;
}

}  // namespace

PersonModel build_person_model(const CompiledMap& map, const PersonModelInput& input,
                               const PathGenerationOptions& options) {
  validate_options(options);
  validate_destinations(map);
  Context ctx(map);

  PersonModel model;
  model.human = input.human;
  model.transition = build_transitions(ctx, input.transitions);

  const std::size_t d = map.destinations.size();
  std::vector<std::vector<char>> has_given(d, std::vector<char>(d, 0));
  for (std::size_t k = 0; k < input.paths.size(); ++k) {
    TypicalPath p = map_given_path(ctx, input.paths[k], k);
    has_given[static_cast<std::size_t>(p.from)][static_cast<std::size_t>(p.to)] = 1;
    model.paths.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j < d; ++j) {
      if (i == j || has_given[i][j] || !(model.transition[i][j] > 0.0)) continue;
      for (TypicalPath& p : generate_paths(ctx, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), options)) {
        model.paths.push_back(std::move(p));
      }
    }
  }
  return model;
}

}  // namespace foresight
