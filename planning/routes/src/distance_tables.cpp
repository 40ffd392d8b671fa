#include "foresight/planning/routes/distance_tables.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <thread>

namespace foresight {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

}  // namespace

std::vector<float> all_pairs_distances(const std::vector<GraphNode>& nodes, const std::vector<GraphEdge>& edges,
                                       Traveller who, int threads) {
  const std::size_t n = nodes.size();
  Graph graph(n);
  for (const auto& e : edges) {
    const bool usable = who == Traveller::kRobot ? e.robot_passable : e.human_passable;
    if (usable) boost::add_edge(e.u.index(), e.v.index(), e.length_m, graph);
  }
  std::vector<float> table(n * n, kUnreachable);
  auto run_rows = [&](std::size_t first, std::size_t stride) {
    std::vector<double> dist(n);
    for (std::size_t s = first; s < n; s += stride) {
      boost::dijkstra_shortest_paths(
          graph, static_cast<Vertex>(s),
          boost::distance_map(boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, graph))));
      for (std::size_t t = 0; t < n; ++t) {
        if (dist[t] < std::numeric_limits<double>::max()) table[s * n + t] = static_cast<float>(dist[t]);
      }
    }
  };
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  if (workers == 1) {
    run_rows(0, 1);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w) pool.emplace_back(run_rows, static_cast<std::size_t>(w), workers);
    for (auto& t : pool) t.join();
  }
  return table;
}

}  // namespace foresight
