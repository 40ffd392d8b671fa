#include "foresight/planning/learning/known_world.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace foresight {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

struct FoundGoal {};

class GoalVisitor : public boost::default_astar_visitor {
 public:
  explicit GoalVisitor(Vertex goal) : goal_(goal) {}
  void examine_vertex(Vertex u, const Graph&) const {
    if (u == goal_) throw FoundGoal{};
  }

 private:
  Vertex goal_;
};

class EuclideanHeuristic : public boost::astar_heuristic<Graph, double> {
 public:
  EuclideanHeuristic(const known::GridWorld& grid, int goal) : grid_(&grid), goal_(grid.centre(goal)) {}
  double operator()(Vertex v) const {
    const Point2 p = grid_->centre(static_cast<int>(v));
    return std::hypot(p.x_m - goal_.x_m, p.y_m - goal_.y_m);
  }

 private:
  const known::GridWorld* grid_;
  Point2 goal_;
};

}  // namespace

known::GridDistances known_grid_distances(const known::GridWorld& grid) {
  const int n = grid.cell_count();
  Graph g(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    for (int a = 1; a < known::kActionCount; ++a) {
      const int t = grid.move(c, a);
      if (t >= 0) boost::add_edge(static_cast<Vertex>(c), static_cast<Vertex>(t), grid.action_length_m(a), g);
    }
  }
  known::GridDistances d;
  d.cell_count = n;
  d.metres.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<double> dist(static_cast<std::size_t>(n));
  std::vector<Vertex> pred(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    if (!grid.passable(s)) continue;
    for (int t = 0; t < n; ++t) {
      if (!grid.passable(t)) continue;
      if (s == t) {
        d.metres[static_cast<std::size_t>(s) * static_cast<std::size_t>(n) + static_cast<std::size_t>(t)] = 0.0;
        continue;
      }
      std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
      try {
        boost::astar_search(
            g, static_cast<Vertex>(s), EuclideanHeuristic(grid, t),
            boost::visitor(GoalVisitor(static_cast<Vertex>(t)))
                .distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g)))
                .predecessor_map(boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g))));
      } catch (const FoundGoal&) {
      }
      d.metres[static_cast<std::size_t>(s) * static_cast<std::size_t>(n) + static_cast<std::size_t>(t)] =
          dist[static_cast<std::size_t>(t)];
    }
  }
  return d;
}

KnownWorld build_known_world(const KnownEnvironmentSpec& spec) {
  if (spec.locations.size() < 2) throw std::invalid_argument("needs at least two designated locations");
  KnownWorld w{spec,
               known::GridWorld::build(spec.map, spec.robot_radius_m, known::GridWorld::CellRule::kCentre, spec.grid),
               known::GridWorld::build(spec.map, spec.human_radius_m, known::GridWorld::CellRule::kAnywhere, spec.grid),
               {},
               {},
               {},
               {}};
  w.robot_distances = known_grid_distances(w.robot_grid);
  int fixed = -1;
  for (std::size_t i = 0; i < spec.locations.size(); ++i) {
    const KnownLocation& l = spec.locations[i];
    const int c = w.person_grid.cell_at(l.position);
    if (c < 0 || !w.person_grid.passable(c)) {
      throw std::invalid_argument("location " + l.name + " lies outside the grid or where the person does not fit");
    }
    w.location_cells.push_back(c);
    if (l.name == spec.fixed_start) fixed = static_cast<int>(i);
  }
  if (!spec.fixed_start.empty() && fixed < 0) {
    throw std::invalid_argument("fixed start '" + spec.fixed_start + "' is not a designated location");
  }
  const int n = static_cast<int>(spec.locations.size());
  for (int f = 0; f < n; ++f) {
    if (fixed >= 0 && f != fixed) continue;
    w.starts.push_back(f);
    for (int t = 0; t < n; ++t) {
      if (t != f) w.classes.push_back({f, t});
    }
  }
  // Every location must be reachable for the robot (through its nearest robot cell).
  for (std::size_t i = 0; i < w.location_cells.size(); ++i) {
    const int a = w.robot_proxy(w.location_cells[i]);
    const int b = w.robot_proxy(w.location_cells[0]);
    if (a < 0 || b < 0 || !std::isfinite(w.robot_distances.at(a, b))) {
      throw std::invalid_argument("location " + spec.locations[i].name + " cannot be reached by the robot");
    }
  }
  return w;
}

}  // namespace foresight
