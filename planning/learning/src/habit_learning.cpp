// Habit learning (see habit_learning.hpp for the method).
#include "foresight/planning/learning/habit_learning.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "foresight/planning/learning/destination_clusters.hpp"
#include "foresight/planning/learning/view_edge.hpp"
#include "foresight/runtime/core/disc_collision.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/math.hpp"
#include "radius_index.hpp"

namespace foresight {
namespace {

using detail::RadiusIndex;

void check(const HabitOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("learn habits: " + what); };
  if (!(o.max_gap_s > 0.0)) fail("max_gap_s must be > 0");
  if (!(o.stay_radius_m > 0.0)) fail("stay_radius_m must be > 0");
  if (!(o.min_dwell_s > 0.0)) fail("min_dwell_s must be > 0");
  if (!(o.cluster_radius_m > 0.0)) fail("cluster_radius_m must be > 0");
  if (o.min_cluster_count < 1) fail("min_cluster_count must be >= 1");
  if (!(o.min_cluster_share >= 0.0 && o.min_cluster_share <= 1.0)) fail("min_cluster_share must be in [0, 1]");
  if (!(o.share_margin_sd >= 0.0 && std::isfinite(o.share_margin_sd))) fail("share_margin_sd must be >= 0");
  if (!(o.visit_radius_m > 0.0)) fail("visit_radius_m must be > 0");
  if (!std::isfinite(o.censor_window_s)) fail("censor_window_s must be finite (negative: censor nothing)");
  if (!(o.core_share >= 0.0 && o.core_share <= 1.0)) fail("core_share must be in [0, 1]");
  if (!(o.same_route_overlap >= 0.0 && o.same_route_overlap <= 1.0)) fail("same_route_overlap must be in [0, 1]");
  if (o.max_paths_per_pair < 1) fail("max_paths_per_pair must be >= 1");
  if (!(o.min_path_share >= 0.0 && o.min_path_share <= 1.0)) fail("min_path_share must be in [0, 1]");
  auto quantiles = [&](double lo, double hi, const char* name) {
    if (!(lo >= 0.0 && lo <= hi && hi <= 1.0))
      fail(std::string(name) + " quantiles must satisfy 0 <= low <= high <= 1");
  };
  quantiles(o.speed_quantile_low, o.speed_quantile_high, "speed");
  quantiles(o.wait_quantile_low, o.wait_quantile_high, "wait");
  if (o.min_waits < 1) fail("min_waits must be >= 1");
  if (!(o.match_sigma_m > 0.0)) fail("match_sigma_m must be > 0");
  if (!(o.match_beta_m > 0.0)) fail("match_beta_m must be > 0");
  if (!(o.match_candidate_radius_m > 0.0)) fail("match_candidate_radius_m must be > 0");
  if (!(o.train_fraction > 0.0 && o.train_fraction < 1.0)) fail("train_fraction must be in (0, 1)");
}

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

// Tracks cut where consecutive samples are more than max_gap_s apart; each
// piece remembers the recording's track index.
struct Piece {
  std::size_t track = 0;
  std::vector<WalkSample> samples;
};

std::vector<Piece> cut_tracks(const WalkRecording& recording, double max_gap_s) {
  std::vector<Piece> out;
  for (std::size_t t = 0; t < recording.tracks.size(); ++t) {
    const std::vector<WalkSample>& s = recording.tracks[t].samples;
    Piece piece{t, {}};
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (i > 0 && s[i].time_s - s[i - 1].time_s > max_gap_s) {
        out.push_back(std::move(piece));
        piece = Piece{t, {}};
      }
      piece.samples.push_back(s[i]);
    }
    if (!piece.samples.empty()) out.push_back(std::move(piece));
  }
  return out;
}

// Stay points (Li et al. 2008): maximal runs within stay_radius of their first
// sample lasting at least min_dwell_s; the run's mean position.
void stay_points(const std::vector<WalkSample>& s, const HabitOptions& o, std::vector<Point2>& out) {
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t j = i + 1;
    while (j < s.size() && distance_m(s[i].position, s[j].position) <= o.stay_radius_m) ++j;
    if (s[j - 1].time_s - s[i].time_s >= o.min_dwell_s) {
      Point2 mean{0.0, 0.0};
      for (std::size_t k = i; k < j; ++k) {
        mean.x_m += s[k].position.x_m;
        mean.y_m += s[k].position.y_m;
      }
      const double n = static_cast<double>(j - i);
      out.push_back(Point2{mean.x_m / n, mean.y_m / n});
      i = j;
    } else {
      ++i;
    }
  }
}

// The nearest cell centre (within 2 m) where the person's disc is free and
// the cell reaches the graph; the point itself when none.
Point2 snap_to_free(const CompiledMap& map, Point2 p) {
  const OccupancyGrid& g = map.grid;
  const double radius = map.parameters.human.radius_m;
  const CellCoord at = g.cell_of(p);  // world -> cell, also on a rotated map
  const int cx = at.x, cy = at.y;
  const int reach = static_cast<int>(std::ceil(2.0 / g.resolution_m));
  double best_d = std::numeric_limits<double>::infinity();
  Point2 best = p;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if (!g.is_free(x, y) || map.cell_node(g.index(x, y)) < 0) continue;
      const Point2 c = g.cell_center(x, y);
      const double d = distance_m(c, p);
      if (d >= best_d || d > 2.0) continue;
      if (!disc_is_free(g, c, radius)) continue;
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::int32_t nearest_destination(const std::vector<LearnedDestination>& dests, Point2 p, double radius) {
  std::int32_t best = -1;
  double best_d = radius;
  for (std::size_t d = 0; d < dests.size(); ++d) {
    const double dist = distance_m(dests[d].position, p);
    if (dist <= best_d) {
      best_d = dist;
      best = static_cast<std::int32_t>(d);
    }
  }
  return best;
}

// The node sequence of a walk before joining: the cell -> node table per sample.
std::vector<NodeId> nearest_nodes(const CompiledMap& map, const std::vector<Point2>& positions) {
  std::vector<NodeId> raw;
  for (Point2 p : positions) {
    const NodeId n = map.node_at(p.x_m, p.y_m);
    if (n.valid() && (raw.empty() || raw.back() != n)) raw.push_back(n);
  }
  return raw;
}

// HMM map matching (Newson & Krumm 2009) with graph nodes as states:
// candidates are the nodes within `candidate_radius_m` of a sample (and its
// cell's node); emission N(|z - node|; 0, sigma); transition
// exp(-| |z_t - z_t+1| - d_human(u, v) | / beta). Viterbi in log space. A
// sample no candidate of the previous one can reach starts a new chain.
std::vector<NodeId> viterbi_nodes(const CompiledMap& map, const RadiusIndex& node_index,
                                  const std::vector<Point2>& positions, const HabitOptions& o) {
  std::vector<NodeId> out;
  std::vector<NodeId> prev_nodes;
  std::vector<double> prev_score;
  std::vector<std::vector<std::int32_t>> back;  // per sample of the chain: best predecessor index
  std::vector<std::vector<NodeId>> layers;
  auto flush = [&]() {
    if (layers.empty()) return;
    std::size_t best = 0;
    for (std::size_t c = 1; c < prev_score.size(); ++c) {
      if (prev_score[c] > prev_score[best]) best = c;
    }
    std::vector<NodeId> chain(layers.size());
    std::int32_t at = static_cast<std::int32_t>(best);
    for (std::size_t t = layers.size(); t-- > 0;) {
      chain[t] = layers[t][static_cast<std::size_t>(at)];
      at = back[t][static_cast<std::size_t>(at)];
    }
    for (NodeId n : chain) {
      if (out.empty() || out.back() != n) out.push_back(n);
    }
    layers.clear();
    back.clear();
  };
  const double inv_two_sigma2 = 1.0 / (2.0 * o.match_sigma_m * o.match_sigma_m);
  Point2 prev_position{};
  for (Point2 z : positions) {
    std::vector<NodeId> cand;
    for (std::size_t k : node_index.near(z)) cand.emplace_back(static_cast<std::int32_t>(k));
    const NodeId own = map.node_at(z.x_m, z.y_m);
    if (own.valid() && std::find(cand.begin(), cand.end(), own) == cand.end()) cand.push_back(own);
    if (cand.empty()) continue;
    std::vector<double> score(cand.size());
    std::vector<std::int32_t> from(cand.size(), -1);
    for (std::size_t c = 0; c < cand.size(); ++c) {
      const double d = distance_m(z, map.nodes[cand[c].index()].position);
      score[c] = -d * d * inv_two_sigma2;
    }
    if (!layers.empty()) {
      const double step = distance_m(prev_position, z);
      bool any = false;
      for (std::size_t c = 0; c < cand.size(); ++c) {
        double best = -std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < prev_nodes.size(); ++p) {
          const double route = map.human_distance(prev_nodes[p], cand[c]);
          if (!std::isfinite(route) || !std::isfinite(prev_score[p])) continue;
          const double v = prev_score[p] - std::abs(step - route) / o.match_beta_m;
          if (v > best) {
            best = v;
            from[c] = static_cast<std::int32_t>(p);
          }
        }
        any = any || from[c] >= 0;
        score[c] = from[c] >= 0 ? score[c] + best : -std::numeric_limits<double>::infinity();
      }
      if (!any) {
        flush();
        for (std::size_t c = 0; c < cand.size(); ++c) {
          const double d = distance_m(z, map.nodes[cand[c].index()].position);
          score[c] = -d * d * inv_two_sigma2;
        }
        std::fill(from.begin(), from.end(), -1);
      }
    }
    layers.push_back(cand);
    back.push_back(from);
    prev_nodes = cand;
    prev_score = score;
    prev_position = z;
  }
  flush();
  return out;
}

// Map matching: the matcher's node sequence, gaps between non-adjacent nodes
// joined by the person's shortest walk, loops cut. Empty when a gap cannot be joined.
std::vector<NodeId> match_to_graph(const CompiledMap& map, const RadiusIndex& node_index,
                                   const std::vector<Point2>& positions, const HabitOptions& o) {
  const std::vector<NodeId> raw = o.map_matching == MapMatching::kViterbi ? viterbi_nodes(map, node_index, positions, o)
                                                                          : nearest_nodes(map, positions);
  std::vector<NodeId> joined;
  std::vector<NodeId> hop;
  std::vector<EdgeId> hop_edges;
  for (NodeId n : raw) {
    if (joined.empty() || human_edge_between(map, joined.back(), n).valid()) {
      joined.push_back(n);
      continue;
    }
    if (!human_route(map, joined.back(), n, hop, hop_edges)) return {};
    joined.insert(joined.end(), hop.begin() + 1, hop.end());
  }
  // Cut loops: on revisiting a node, drop what was walked since its first visit.
  std::vector<NodeId> simple;
  std::unordered_map<std::int32_t, std::size_t> at;
  for (NodeId n : joined) {
    const auto it = at.find(n.value);
    if (it != at.end()) {
      for (std::size_t k = it->second + 1; k < simple.size(); ++k) at.erase(simple[k].value);
      simple.resize(it->second + 1);
      continue;
    }
    at[n.value] = simple.size();
    simple.push_back(n);
  }
  return simple;
}

// Share of a's nodes that are on b or one human-passable edge from it.
double shared_fraction(const CompiledMap& map, const std::vector<NodeId>& a, const std::vector<char>& on_b) {
  if (a.empty()) return 1.0;
  std::size_t shared = 0;
  for (NodeId n : a) {
    bool near = on_b[n.index()] != 0;
    for (std::size_t k = 0; !near && k < map.adjacency[n.index()].size(); ++k) {
      const Neighbor& nb = map.adjacency[n.index()][k];
      near = map.edges[nb.edge.index()].human_passable && on_b[nb.node.index()] != 0;
    }
    shared += near ? 1 : 0;
  }
  return static_cast<double>(shared) / static_cast<double>(a.size());
}

double route_overlap(const CompiledMap& map, const std::vector<NodeId>& a, const std::vector<NodeId>& b,
                     std::vector<char>& scratch) {
  std::fill(scratch.begin(), scratch.end(), 0);
  for (NodeId n : b) scratch[n.index()] = 1;
  const double ab = shared_fraction(map, a, scratch);
  std::fill(scratch.begin(), scratch.end(), 0);
  for (NodeId n : a) scratch[n.index()] = 1;
  return std::min(ab, shared_fraction(map, b, scratch));
}

}  // namespace

std::vector<std::vector<double>> smoothed_transitions(const std::vector<std::vector<int>>& counts, double alpha) {
  const std::size_t d = counts.size();
  std::vector<std::vector<double>> p(d, std::vector<double>(d, 0.0));
  if (d < 2) return p;
  for (std::size_t a = 0; a < d; ++a) {
    double row = 0.0;
    for (std::size_t b = 0; b < d; ++b) row += b == a ? 0.0 : counts[a][b];
    for (std::size_t b = 0; b < d; ++b) {
      if (b != a) p[a][b] = (counts[a][b] + alpha) / (row + alpha * static_cast<double>(d - 1));
    }
  }
  return p;
}

double leave_one_out_alpha(const std::vector<std::vector<int>>& counts) {
  const std::size_t d = counts.size();
  if (d < 2) return 1.0;
  double best_alpha = 1.0;
  double best = -std::numeric_limits<double>::infinity();
  for (double alpha : kSmoothingGrid) {
    double score = 0.0;
    for (std::size_t a = 0; a < d; ++a) {
      double row = 0.0;
      for (std::size_t b = 0; b < d; ++b) row += b == a ? 0.0 : counts[a][b];
      for (std::size_t b = 0; b < d; ++b) {
        if (b == a || counts[a][b] == 0) continue;
        score +=
            counts[a][b] * std::log((counts[a][b] - 1.0 + alpha) / (row - 1.0 + alpha * static_cast<double>(d - 1)));
      }
    }
    if (score >= best - 1e-12) {
      best = score;
      best_alpha = alpha;
    }
  }
  return best_alpha;
}

std::vector<std::vector<double>> balanced_transitions(std::vector<std::vector<double>> p) {
  const std::size_t d = p.size();
  for (std::size_t a = 0; a < d; ++a) {
    if (p[a].size() != d) throw std::invalid_argument("balanced_transitions: the matrix is not square");
    bool positive = false;
    for (std::size_t b = 0; b < d; ++b) positive = positive || (b != a && p[a][b] > 0.0);
    if (!positive && d >= 2) throw std::invalid_argument("balanced_transitions: a row has no positive entry");
  }
  if (d < 2) return p;
  auto normalise_rows = [&] {
    double worst = 0.0;
    for (auto& row : p) {
      double sum = 0.0;
      for (double v : row) sum += v;
      worst = std::max(worst, std::fabs(sum - 1.0));
      for (double& v : row) v /= sum;
    }
    return worst;
  };
  std::vector<double> column(d);
  for (int sweep = 0; sweep < 10000; ++sweep) {
    std::fill(column.begin(), column.end(), 0.0);
    for (const auto& row : p) {
      for (std::size_t b = 0; b < d; ++b) column[b] += row[b];
    }
    double worst = 0.0;
    for (std::size_t b = 0; b < d; ++b) worst = std::max(worst, std::fabs(column[b] - 1.0));
    for (auto& row : p) {
      for (std::size_t b = 0; b < d; ++b) row[b] /= column[b];
    }
    worst = std::max(worst, normalise_rows());
    if (worst < 1e-12) break;
  }
  normalise_rows();
  return p;
}

namespace {

// TransitionForm::kAuto's blocked cross-validation by time (PriorCheck).
PriorCheck check_prior(const std::vector<LearnedWalk>& walks, std::size_t dest_count, double alpha,
                       const HabitOptions& options) {
  PriorCheck check;
  check.uniform = dest_count >= 2 ? std::log(1.0 / static_cast<double>(dest_count)) : 0.0;
  const int blocks = std::max(2, options.prior_check_blocks);
  if (dest_count < 2 || walks.size() < 2 * static_cast<std::size_t>(blocks)) return check;
  double first = walks.front().start_s, last = walks.front().start_s;
  for (const LearnedWalk& w : walks) {
    first = std::min(first, w.start_s);
    last = std::max(last, w.start_s);
  }
  const double span = (last - first) / blocks;
  if (!(span > 0.0)) return check;
  double sum = 0.0;
  int blocks_used = 0;
  for (int k = 0; k < blocks; ++k) {
    const double from = first + k * span, until = k + 1 == blocks ? last + 1.0 : first + (k + 1) * span;
    std::vector<std::vector<int>> counts(dest_count, std::vector<int>(dest_count, 0));
    std::vector<std::int32_t> held_out;
    for (const LearnedWalk& w : walks) {
      if (w.start_s >= from && w.start_s < until) {
        held_out.push_back(w.to);
      } else if (w.start_s < from - options.prior_check_guard_s || w.start_s >= until + options.prior_check_guard_s) {
        ++counts[static_cast<std::size_t>(w.from)][static_cast<std::size_t>(w.to)];
      }
    }
    if (held_out.empty()) continue;
    ++blocks_used;
    const std::vector<double> pi = stationary_distribution_max(smoothed_transitions(counts, alpha));
    for (std::int32_t to : held_out) {
      sum += std::log(std::max(pi[static_cast<std::size_t>(to)], 1e-9));
      ++check.scored_walks;
    }
  }
  if (blocks_used < 2) return check;
  check.made = true;
  check.blocks = blocks_used;
  check.counted = sum / check.scored_walks;
  check.chosen = check.counted > check.uniform ? TransitionForm::kCounted : TransitionForm::kBalanced;
  return check;
}

}  // namespace

double mean_log_likelihood(const std::vector<std::vector<double>>& transition,
                           const std::vector<std::pair<std::int32_t, std::int32_t>>& walks) {
  double sum = 0.0;
  int n = 0;
  for (const auto& [a, b] : walks) {
    if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= transition.size() ||
        static_cast<std::size_t>(b) >= transition.size()) {
      continue;
    }
    sum += std::log(std::max(transition[a][b], 1e-9));
    ++n;
  }
  return n == 0 ? 0.0 : sum / n;
}

LearnedHabits learn_habits(const CompiledMap& map, const WalkRecording& recording, const HabitOptions& options,
                           const ReferenceHabits* reference) {
  check(options);
  LearnedHabits out;
  const std::vector<Piece> pieces = cut_tracks(recording, options.max_gap_s);
  out.tracks = static_cast<int>(pieces.size());

  // 2. Candidate places. A track under way when its file began, or still
  // under way when it ended, was cut by the recording there, not by the
  // person arriving or leaving: that end is no candidate. Nor is one where
  // the person walked into or out of the recorded area (view_edge.hpp).
  std::vector<Point2> candidates;
  const std::vector<RecordingSpan> spans = track_spans(recording);
  std::vector<RecordedArea> areas;
  if (options.edge_censor) {
    for (std::vector<double>& extent : track_extents(recording)) areas.emplace_back(std::move(extent));
  }
  for (const Piece& p : pieces) {
    const RecordingSpan& span = spans[p.track];
    const bool starts_censored = p.samples.front().time_s - span.first_s <= options.censor_window_s;
    const bool ends_censored = span.last_s - p.samples.back().time_s <= options.censor_window_s;
    if (starts_censored) ++out.censored_track_ends;
    if (ends_censored && p.samples.size() > 1) ++out.censored_track_ends;
    const auto crosses_view_edge = [&](TrackEnd which) {
      if (walking_direction(p.samples, which, options.view_edge)) ++out.walking_track_ends;
      const bool edge = options.edge_censor && at_view_edge(map, areas[p.track], p.samples, which, options.view_edge);
      if (edge) ++out.edge_censored_track_ends;
      return edge;
    };
    if (!starts_censored && !crosses_view_edge(TrackEnd::kStart)) candidates.push_back(p.samples.front().position);
    if (p.samples.size() > 1 && !ends_censored && !crosses_view_edge(TrackEnd::kEnd))
      candidates.push_back(p.samples.back().position);
    stay_points(p.samples, options, candidates);
  }
  out.candidates = static_cast<int>(candidates.size());

  // 3. Destinations.
  // The core count grows with the recording: walk fragments lost mid-walk
  // pile up along the paths as the walks do, and a fixed count lets them
  // chain destinations together.
  out.core_count =
      std::max(options.min_cluster_count,
               static_cast<int>(std::ceil(options.core_share * static_cast<double>(candidates.size()) - 1e-9)));
  DestinationClusterOptions cluster_options;
  cluster_options.radius_m = options.cluster_radius_m;
  cluster_options.core_count = out.core_count;
  cluster_options.clustering = options.clustering;
  cluster_options.mixture = options.mixture;
  const CandidatePlaces places = cluster_destination_candidates(candidates, cluster_options);
  out.dbscan_clusters = places.dbscan_clusters;
  std::vector<LearnedDestination> clusters;
  for (const CandidatePlace& place : places.places) {
    LearnedDestination c;
    c.cluster_mean = place.mean;
    c.candidates = static_cast<int>(place.candidates.size());
    clusters.push_back(c);
  }
  if (options.clustering == Clustering::kDbscan) {
    // As first written: a cluster holds min_cluster_share of the clustered candidates.
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const LearnedDestination& c) {
                                    return c.candidates < options.min_cluster_share * places.clustered;
                                  }),
                   clusters.end());
  }
  for (LearnedDestination& c : clusters) {
    c.position = snap_to_free(map, c.cluster_mean);
  }
  if (options.clustering == Clustering::kGaussianMixture) {
    // A destination lies where at least min_cluster_share of the candidates
    // are, within visit_radius_m of it (a component spread between two
    // places has its mean where few are), and so many that the share is
    // not chance: two binomial standard deviations above it.
    const detail::RadiusIndex index(candidates, options.visit_radius_m);
    const double n = static_cast<double>(candidates.size()), share = options.min_cluster_share;
    const double needed = share * n + options.share_margin_sd * std::sqrt(share * (1.0 - share) * n);
    clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                  [&](const LearnedDestination& c) {
                                    return static_cast<double>(index.count_near(c.position)) < needed;
                                  }),
                   clusters.end());
  }
  std::stable_sort(clusters.begin(), clusters.end(), [](const LearnedDestination& a, const LearnedDestination& b) {
    return std::tie(b.candidates, a.cluster_mean.x_m, a.cluster_mean.y_m) <
           std::tie(a.candidates, b.cluster_mean.x_m, b.cluster_mean.y_m);
  });
  for (std::size_t d = 0; d < clusters.size(); ++d) clusters[d].name = "goal_" + std::to_string(d + 1);
  out.destinations = clusters;
  const std::size_t dest_count = clusters.size();
  out.walk_counts.assign(dest_count, std::vector<int>(dest_count, 0));
  if (dest_count == 0) return out;

  std::vector<Point2> node_positions;
  for (const GraphNode& n : map.nodes) node_positions.push_back(n.position);
  const RadiusIndex node_index(node_positions, options.match_candidate_radius_m);

  // 4. Visits and walks; 7. waits. A visit is a run of samples at one
  // destination that starts or ends the track or holds a stay; walking past
  // a destination on the way to another is not a visit.
  std::vector<double> waits;
  for (const Piece& p : pieces) {
    const std::vector<WalkSample>& s = p.samples;
    struct Visit {
      std::int32_t destination;
      std::size_t first, last;  // sample indices
    };
    std::vector<Visit> visits;
    std::size_t i = 0;
    while (i < s.size()) {
      const std::int32_t d = nearest_destination(out.destinations, s[i].position, options.visit_radius_m);
      std::size_t j = i + 1;
      while (j < s.size() && nearest_destination(out.destinations, s[j].position, options.visit_radius_m) == d) ++j;
      if (d >= 0) {
        bool real = i == 0 || j == s.size();
        if (!real) {
          std::vector<Point2> stays;
          stay_points(std::vector<WalkSample>(s.begin() + static_cast<std::ptrdiff_t>(i),
                                              s.begin() + static_cast<std::ptrdiff_t>(j)),
                      options, stays);
          real = !stays.empty();
        }
        if (real) {
          if (!visits.empty() && visits.back().destination == d) {
            visits.back().last = j - 1;  // back after a short excursion: the same visit
          } else {
            visits.push_back(Visit{d, i, j - 1});
          }
        }
      }
      i = j;
    }
    for (std::size_t v = 0; v < visits.size(); ++v) {
      const Visit& at = visits[v];
      const bool arrival_observed = at.first > 0;
      const bool departure_observed = at.last + 1 < s.size();
      const double wait_s = s[at.last].time_s - s[at.first].time_s;
      if (arrival_observed && departure_observed && wait_s >= options.min_dwell_s) waits.push_back(wait_s);
      if (v + 1 == visits.size()) break;
      const Visit& next = visits[v + 1];
      LearnedWalk w;
      w.track = p.track;
      w.from = at.destination;
      w.to = next.destination;
      w.start_s = s[at.last].time_s;
      w.end_s = s[next.first].time_s;
      std::vector<Point2> positions{out.destinations[static_cast<std::size_t>(w.from)].position};
      for (std::size_t k = at.last; k <= next.first; ++k) {
        positions.push_back(s[k].position);
        if (k > at.last) w.length_m += distance_m(s[k - 1].position, s[k].position);
      }
      positions.push_back(out.destinations[static_cast<std::size_t>(w.to)].position);
      w.nodes = match_to_graph(map, node_index, positions, options);
      out.walks.push_back(std::move(w));
    }
  }
  out.waits_seen = static_cast<int>(waits.size());

  // 5. Transitions.
  for (const LearnedWalk& w : out.walks)
    ++out.walk_counts[static_cast<std::size_t>(w.from)][static_cast<std::size_t>(w.to)];
  out.smoothing_alpha = options.smoothing == Smoothing::kLeaveOneOut ? leave_one_out_alpha(out.walk_counts) : 1.0;
  out.transition_counted = smoothed_transitions(out.walk_counts, out.smoothing_alpha);
  out.form = options.transitions;
  if (options.transitions == TransitionForm::kAuto) {
    out.prior_check = check_prior(out.walks, dest_count, out.smoothing_alpha, options);
    out.form = out.prior_check.chosen;
  }
  const auto written_form = [&](std::vector<std::vector<double>> p) {
    return out.form == TransitionForm::kBalanced && p.size() >= 2 ? balanced_transitions(std::move(p)) : p;
  };
  out.transition = written_form(out.transition_counted);

  // 6. Typical paths, per pair in (from, to) order.
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> by_pair;
  for (std::size_t i = 0; i < out.walks.size(); ++i) {
    if (out.walks[i].nodes.size() < 2) {
      ++out.unmatched_walks;
      continue;
    }
    by_pair[{out.walks[i].from, out.walks[i].to}].push_back(i);
  }
  std::vector<char> scratch(map.node_count(), 0);
  for (const auto& [pair, walk_ids] : by_pair) {
    // Greedy grouping in walk order; each group's route is its medoid.
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t w : walk_ids) {
      bool placed = false;
      for (std::vector<std::size_t>& g : groups) {
        if (route_overlap(map, out.walks[g.front()].nodes, out.walks[w].nodes, scratch) >= options.same_route_overlap) {
          g.push_back(w);
          placed = true;
          break;
        }
      }
      if (!placed) groups.push_back({w});
    }
    std::stable_sort(
        groups.begin(), groups.end(),
        [](const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) { return a.size() > b.size(); });
    for (std::size_t g = 0; g < groups.size() && static_cast<int>(g) < options.max_paths_per_pair; ++g) {
      const double share = static_cast<double>(groups[g].size()) / static_cast<double>(walk_ids.size());
      if (share < options.min_path_share) break;
      std::size_t medoid = groups[g].front();
      double best = -1.0;
      for (std::size_t a : groups[g]) {
        double sum = 0.0;
        for (std::size_t b : groups[g]) sum += route_overlap(map, out.walks[a].nodes, out.walks[b].nodes, scratch);
        if (sum > best + 1e-12) {
          best = sum;
          medoid = a;
        }
      }
      LearnedPath path;
      path.from = pair.first;
      path.to = pair.second;
      path.walks = static_cast<int>(groups[g].size());
      path.share = share;
      path.nodes = out.walks[medoid].nodes;
      path.points = node_route_polyline(map, path.nodes, /*robot=*/false);
      out.paths.push_back(std::move(path));
    }
  }

  // 7. Timing.
  std::vector<double> speeds;
  for (const LearnedWalk& w : out.walks) {
    if (w.end_s > w.start_s && w.length_m > 0.0) speeds.push_back(w.length_m / (w.end_s - w.start_s));
  }
  if (!speeds.empty()) {
    out.speed_mps = std::make_pair(std::max(0.05, quantile(speeds, options.speed_quantile_low)),
                                   std::max(0.05, quantile(speeds, options.speed_quantile_high)));
  }
  if (static_cast<int>(waits.size()) >= options.min_waits) {
    out.wait_s =
        std::make_pair(quantile(waits, options.wait_quantile_low), quantile(waits, options.wait_quantile_high));
  }

  // Held-out prediction: the first train_fraction of the walks by start time train.
  std::vector<std::size_t> order(out.walks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out.walks[a].start_s < out.walks[b].start_s; });
  const std::size_t train =
      static_cast<std::size_t>(std::floor(options.train_fraction * static_cast<double>(order.size())));
  std::vector<std::vector<int>> train_counts(dest_count, std::vector<int>(dest_count, 0));
  std::vector<std::pair<std::int32_t, std::int32_t>> test;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const LearnedWalk& w = out.walks[order[k]];
    if (k < train) {
      ++train_counts[static_cast<std::size_t>(w.from)][static_cast<std::size_t>(w.to)];
    } else {
      test.emplace_back(w.from, w.to);
    }
  }
  out.prediction.train_walks = static_cast<int>(train);
  double train_alpha = 1.0;
  out.prediction.test_walks = static_cast<int>(test.size());
  if (dest_count >= 2 && !test.empty()) {
    train_alpha = options.smoothing == Smoothing::kLeaveOneOut ? leave_one_out_alpha(train_counts) : 1.0;
    out.prediction.learned = mean_log_likelihood(written_form(smoothed_transitions(train_counts, train_alpha)), test);
    out.prediction.uniform = std::log(1.0 / static_cast<double>(dest_count - 1));
  }
  if (reference != nullptr && reference->destinations.size() >= 2) {
    auto nearest_reference = [&](Point2 p) {
      std::int32_t best = -1;
      double best_d = options.visit_radius_m;
      for (std::size_t r = 0; r < reference->destinations.size(); ++r) {
        const double d = distance_m(reference->destinations[r], p);
        if (d <= best_d) {
          best_d = d;
          best = static_cast<std::int32_t>(r);
        }
      }
      return best;
    };
    std::vector<std::pair<std::int32_t, std::int32_t>> ref_walks, same_walks;
    for (const auto& [a, b] : test) {
      const std::int32_t ra = nearest_reference(out.destinations[static_cast<std::size_t>(a)].position);
      const std::int32_t rb = nearest_reference(out.destinations[static_cast<std::size_t>(b)].position);
      if (ra < 0 || rb < 0 || ra == rb) continue;
      ref_walks.emplace_back(ra, rb);
      same_walks.emplace_back(a, b);
    }
    out.prediction.reference_walks = static_cast<int>(ref_walks.size());
    if (!ref_walks.empty()) {
      out.prediction.reference = mean_log_likelihood(reference->transition, ref_walks);
      out.prediction.learned_on_reference_walks =
          mean_log_likelihood(written_form(smoothed_transitions(train_counts, train_alpha)), same_walks);
    }
  }
  return out;
}

}  // namespace foresight
