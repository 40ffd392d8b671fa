#include "foresight/runtime/follow/particle_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/false_negative_model.hpp"
#include "foresight/runtime/core/map_validation.hpp"
#include "foresight/runtime/core/polyline.hpp"

namespace foresight::follow {
namespace {

constexpr std::uint64_t kInitStream = 1;
constexpr std::uint64_t kMotionStream = 2;
constexpr std::uint64_t kResampleStream = 3;
constexpr std::uint64_t kPredictionStream = 4;
constexpr std::uint64_t kRecoveryStream = 5;

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument("GraphParticleFilter: " + what); }

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

GraphParticleFilter GraphParticleFilter::create(const CompiledMap& map, std::int32_t start_destination,
                                                const sim::Rng& rng, const ParticleFilterOptions& options,
                                                std::shared_ptr<const ParticleFilterModel> model) {
  if (map.node_count() == 0) invalid("the map has no graph nodes");
  const std::size_t d_count = map.destinations.size();
  if (d_count == 0) invalid("the map has no destinations");
  if (start_destination < 0 || static_cast<std::size_t>(start_destination) >= d_count) {
    invalid("start destination " + std::to_string(start_destination) + " is not one of the " + std::to_string(d_count) +
            " destinations");
  }
  GraphParticleFilter f = prepared(map, options, std::move(model));
  if (f.model_->leg_paths[static_cast<std::size_t>(start_destination)].empty()) {
    invalid("no typical path with positive transition probability leaves start destination " +
            std::to_string(start_destination));
  }
  Draws init_draws = f.seed_streams(rng);
  for (Particle& p : f.particles_) {
    p.destination = start_destination;
    p.node = map.destinations[static_cast<std::size_t>(start_destination)].node;
    p.waiting = true;
    p.speed_mps = f.draw_speed_mps(init_draws);
    f.start_leg(p, start_destination, init_draws);
  }
  return f;
}

GraphParticleFilter GraphParticleFilter::create_from(const CompiledMap& map,
                                                     const std::vector<LegHypothesis>& hypotheses, const sim::Rng& rng,
                                                     const ParticleFilterOptions& options,
                                                     std::shared_ptr<const ParticleFilterModel> model) {
  if (map.node_count() == 0) invalid("the map has no graph nodes");
  if (map.destinations.empty()) invalid("the map has no destinations");
  GraphParticleFilter f = prepared(map, options, std::move(model));
  const PersonModel& person = map.person;
  std::vector<double> cdf;
  double total = 0.0;
  for (std::size_t h = 0; h < hypotheses.size(); ++h) {
    const LegHypothesis& x = hypotheses[h];
    const std::string where = "hypothesis " + std::to_string(h) + ": ";
    if (!(std::isfinite(x.weight) && x.weight >= 0.0)) invalid(where + "weight must be finite and >= 0");
    if (x.path >= 0) {
      if (static_cast<std::size_t>(x.path) >= person.paths.size()) invalid(where + "path out of range");
      if (x.path_index < 0 || x.path_index >= f.path_size(x.path)) invalid(where + "path_index out of range");
    } else if (x.destination < 0 || static_cast<std::size_t>(x.destination) >= map.destinations.size()) {
      invalid(where + "destination out of range");
    }
    total += x.weight;
    cdf.push_back(total);
  }
  if (!(total > 0.0) || !std::isfinite(total)) invalid("no leg hypothesis has a positive weight");
  Draws init_draws = f.seed_streams(rng);
  // Systematic draw: one uniform offset, particles spread over the weights in order.
  const std::size_t count = f.particles_.size();
  const double offset = init_draws.rng.uniform01();
  const HumanParameters& human = person.human;
  std::size_t h = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double u = (offset + static_cast<double>(i)) / static_cast<double>(count) * total;
    while (h + 1 < cdf.size() && cdf[h] <= u) ++h;
    const LegHypothesis& x = hypotheses[h];
    Particle& p = f.particles_[i];
    p = Particle();
    p.speed_mps = f.draw_speed_mps(init_draws);
    if (x.path >= 0) {
      const TypicalPath& tp = person.paths[static_cast<std::size_t>(x.path)];
      p.path = x.path;
      p.destination = tp.to;
      p.path_index = x.path_index;
      p.along_m = f.cumulative_m(x.path, x.path_index);
      p.node = tp.nodes[static_cast<std::size_t>(x.path_index)];
      p.legs = 1;
      p.leg_steps = static_cast<std::int32_t>(std::floor(p.along_m / (p.speed_mps * f.dt_s_)));
    } else {
      // Found waiting: the rest of a wait caught at a random moment.
      p.destination = x.destination;
      p.node = map.destinations[static_cast<std::size_t>(x.destination)].node;
      p.waiting = true;
      const double wait_s = init_draws.rng.uniform01() * init_draws.rng.uniform(human.wait_min_s, human.wait_max_s);
      p.wait_steps = static_cast<std::int32_t>(std::ceil(wait_s / f.dt_s_));
      p.legs = 1;
      const int visits = human.visits;
      if (visits > 0 && p.legs >= visits) p.finished = true;
    }
  }
  return f;
}

std::shared_ptr<const ParticleFilterModel> ParticleFilterModel::build(const CompiledMap& map) {
  if (map.node_count() == 0) invalid("the map has no graph nodes");
  auto m = std::make_shared<ParticleFilterModel>();
  m->map = &map;
  const std::size_t n = map.node_count();
  const std::size_t d_count = map.destinations.size();
  const PersonModel& person = map.person;
  const HumanParameters& human = person.human;
  if (!(std::isfinite(human.wait_min_s) && human.wait_min_s >= 0.0 && std::isfinite(human.wait_max_s) &&
        human.wait_max_s >= human.wait_min_s)) {
    invalid("human wait range must satisfy 0 <= wait_min_s <= wait_max_s");
  }
  // Destinations, transitions and typical paths: the map's rules, one copy
  // of them (map_validation.hpp); throws MapInvariantError.
  validate_person_model(map, person);

  // Human-passable adjacency, parallel edges merged (shortest kept), in CSR form.
  std::vector<std::vector<ParticleFilterModel::HumanNeighbor>> adjacency(n);
  for (const GraphEdge& e : map.edges) {
    if (!e.human_passable) continue;
    if (!e.u.valid() || !e.v.valid() || e.u.index() >= n || e.v.index() >= n) invalid("an edge has an invalid node");
    if (e.u == e.v) continue;
    const float len = static_cast<float>(e.length_m);
    adjacency[e.u.index()].push_back({e.v, len});
    adjacency[e.v.index()].push_back({e.u, len});
  }
  m->neighbor_offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    auto& list = adjacency[k];
    std::sort(list.begin(), list.end(),
              [](const ParticleFilterModel::HumanNeighbor& a, const ParticleFilterModel::HumanNeighbor& b) {
                return a.node.value != b.node.value ? a.node.value < b.node.value : a.length_m < b.length_m;
              });
    list.erase(std::unique(list.begin(), list.end(),
                           [](const ParticleFilterModel::HumanNeighbor& a,
                              const ParticleFilterModel::HumanNeighbor& b) { return a.node == b.node; }),
               list.end());
    m->neighbors.insert(m->neighbors.end(), list.begin(), list.end());
    m->neighbor_offset[k + 1] = m->neighbors.size();
  }

  if (map.human_distance_m.empty()) m->hop_memo = std::make_unique<ParticleFilterModel::HopMemo>();

  // Cumulative arc length along each typical path (validated above).
  m->path_offset.assign(person.paths.size() + 1, 0);
  for (std::size_t pi = 0; pi < person.paths.size(); ++pi) {
    const TypicalPath& path = person.paths[pi];
    double acc = 0.0;
    m->cumulative_m.push_back(0.0);
    m->path_nodes.insert(m->path_nodes.end(), path.nodes.begin(), path.nodes.end());
    for (std::size_t k = 1; k < path.nodes.size(); ++k) {
      const NodeId a = path.nodes[k - 1], b = path.nodes[k];
      if (a != b) acc += m->hop_length_m(a, b);  // joined: validate_person_model
      m->cumulative_m.push_back(acc);
    }
    m->path_offset[pi + 1] = m->cumulative_m.size();
  }

  // Leg tables: P(path) = transition[from][to] * weight / (sum of the pair's weights).
  m->leg_paths.assign(d_count, {});
  m->leg_cdf.assign(d_count, {});
  for (std::size_t from = 0; from < d_count; ++from) {
    double acc = 0.0;
    for (std::size_t to = 0; to < d_count; ++to) {
      const double t = person.transition[from][to];
      if (!(t > 0.0) || !std::isfinite(t)) continue;
      const std::vector<std::size_t> pair =
          person.paths_between(static_cast<std::int32_t>(from), static_cast<std::int32_t>(to));
      double pair_weight = 0.0;
      for (std::size_t i : pair) pair_weight += std::max(0.0, person.paths[i].weight);
      if (!(pair_weight > 0.0) || !std::isfinite(pair_weight)) continue;
      for (std::size_t i : pair) {
        const double w = std::max(0.0, person.paths[i].weight);
        if (!(w > 0.0)) continue;
        acc += t * w / pair_weight;
        m->leg_paths[from].push_back(static_cast<std::int32_t>(i));
        m->leg_cdf[from].push_back(acc);
      }
    }
  }
  return m;
}

float ParticleFilterModel::hop_length_m(NodeId from, NodeId to) const {
  if (from == to) return 0.0F;
  for (std::size_t i = neighbor_offset[from.index()]; i < neighbor_offset[from.index() + 1]; ++i) {
    if (neighbors[i].node == to) return neighbors[i].length_m;
  }
  return kUnreachable;
}

GraphParticleFilter GraphParticleFilter::prepared(const CompiledMap& map, const ParticleFilterOptions& options,
                                                  std::shared_ptr<const ParticleFilterModel> model) {
  GraphParticleFilter f;
  f.map_ = &map;
  f.options_ = options;
  const std::size_t n = map.node_count();
  f.node_count_ = n;
  if (options.particle_count == 0) invalid("particle_count must be at least 1");
  if (!(std::isfinite(options.motion_sigma_fraction) && options.motion_sigma_fraction >= 0.0)) {
    invalid("motion_sigma_fraction must be finite and >= 0");
  }
  if (!(options.detour_probability >= 0.0 && options.detour_probability <= 1.0)) {
    invalid("detour_probability must lie in [0, 1]");
  }
  if (!finite_positive(options.observation_sigma_m)) invalid("observation_sigma_m must be > 0");
  if (!(options.resample_threshold >= 0.0 && options.resample_threshold <= 1.0)) {
    invalid("resample_threshold must lie in [0, 1]");
  }
  if (options.prediction_steps < 0) invalid("prediction_steps must be >= 0");
  if (!(options.prediction_sample > 0.0 && options.prediction_sample <= 1.0)) {
    invalid("prediction_sample must lie in (0, 1]");
  }
  if (!valid_recovery_rates(options.recovery_alpha_slow, options.recovery_alpha_fast)) {
    invalid("recovery_alpha_slow and recovery_alpha_fast must both be 0 (off) or satisfy 0 < slow < fast <= 1");
  }
  if (!std::isfinite(options.speed_mps)) invalid("speed_mps must be finite");

  const HumanParameters& human = map.person.human;
  f.dt_s_ = step_seconds(map.parameters);
  if (!finite_positive(f.dt_s_)) invalid("step_seconds(map.parameters) must be > 0");
  f.speed_mps_ = options.speed_mps > 0.0 ? options.speed_mps : 0.5 * (human.speed_min_mps + human.speed_max_mps);
  if (!finite_positive(f.speed_mps_)) invalid("the estimated speed (human speed range midpoint) must be > 0");
  if (!model) model = ParticleFilterModel::build(map);
  if (model->map != &map) invalid("the filter model was built for another map");
  f.model_ = std::move(model);
  const std::size_t count = options.particle_count;
  f.particles_.resize(count);
  f.weights_.assign(count, 1.0 / static_cast<double>(count));
  f.last_update_n_eff_ = static_cast<double>(count);
  f.scratch_particles_.resize(count);
  f.scratch_touched_.reserve(count);
  f.scratch_weights_.reserve(count);
  f.scratch_node_weight_.assign(n, 0.0);
  f.scratch_in_view_.assign(n, 0);
  return f;
}

GraphParticleFilter::Draws GraphParticleFilter::seed_streams(const sim::Rng& rng) {
  motion_ = Draws(rng.split(kMotionStream));
  resample_rng_ = rng.split(kResampleStream);
  prediction_seed_ = rng.split(kPredictionStream).seed();
  recovery_ = Draws(rng.split(kRecoveryStream));
  return Draws(rng.split(kInitStream));
}

void GraphParticleFilter::set_speed_mps(double speed_mps) {
  if (!finite_positive(speed_mps)) throw std::invalid_argument("GraphParticleFilter: speed_mps must be > 0");
  speed_mps_ = speed_mps;
  for (Particle& p : particles_) p.speed_mps = speed_mps;
}

double GraphParticleFilter::draw_speed_mps(Draws& draws) const {
  const HumanParameters& human = map_->person.human;
  if (!options_.speed_per_particle || options_.speed_mps > 0.0 || !(human.speed_max_mps > human.speed_min_mps))
    return speed_mps_;
  return draws.rng.uniform(human.speed_min_mps, human.speed_max_mps);
}

// ---------------------------------------------------------------- motion

std::int32_t GraphParticleFilter::draw_leg(std::int32_t from_destination, Draws& draws) const {
  const auto& paths = model_->leg_paths[static_cast<std::size_t>(from_destination)];
  const auto& cdf = model_->leg_cdf[static_cast<std::size_t>(from_destination)];
  if (paths.empty()) return -1;
  const double u = draws.rng.uniform01() * cdf.back();
  std::size_t pick = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
  pick = std::min(pick, paths.size() - 1);
  return paths[pick];
}

void GraphParticleFilter::start_leg(Particle& p, std::int32_t from_destination, Draws& draws) const {
  const int visits = map_->person.human.visits;
  if (model_->leg_paths[static_cast<std::size_t>(from_destination)].empty() || (visits > 0 && p.legs >= visits)) {
    p.waiting = true;
    p.finished = true;
    return;
  }
  const std::int32_t path = draw_leg(from_destination, draws);
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(path)];
  p.path = path;
  p.destination = tp.to;
  p.path_index = 0;
  p.along_m = 0.0;
  p.node = tp.nodes.front();
  p.off_path = false;
  p.waiting = false;
  p.finished = false;
  p.rejoin_index = -1;
  p.wait_steps = 0;
  p.leg_steps = 0;
  ++p.legs;
}

void GraphParticleFilter::redraw_leg(Particle& p, Draws& draws) const {
  if (p.path < 0) return;
  const std::int32_t from = map_->person.paths[static_cast<std::size_t>(p.path)].from;
  const std::int32_t path = draw_leg(from, draws);
  if (path < 0) return;
  const NodeId here = p.node;
  const std::int32_t legs = p.legs, leg_steps = p.leg_steps;
  const double speed_mps = p.speed_mps;
  const double walked_m = static_cast<double>(leg_steps) * speed_mps * dt_s_;
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(path)];
  // Where it stands, on the new leg: the leg's node nearest (human distance)
  // its node; of passes equally near, the one nearest the metres walked.
  std::int32_t nearest = 0;
  float nearest_m = kUnreachable;
  double schedule_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < tp.nodes.size(); ++k) {
    const float d_m = human_distance_m(here, tp.nodes[k]);
    const double off_m = std::abs(cumulative_m(path, static_cast<std::int32_t>(k)) - walked_m);
    if (d_m < nearest_m || (d_m == nearest_m && off_m < schedule_m)) {
      nearest_m = d_m;
      schedule_m = off_m;
      nearest = static_cast<std::int32_t>(k);
    }
  }
  p = Particle();
  p.path = path;
  p.destination = tp.to;
  p.legs = legs;
  p.leg_steps = leg_steps;
  p.speed_mps = speed_mps;
  walk_on_path(p, cumulative_m(path, nearest));
  if (nearest + 1 >= path_size(path)) arrive(p, draws);
}

double GraphParticleFilter::step_sample_m(const Particle& p, Draws& draws) const {
  const double mean = p.speed_mps * dt_s_;
  const double sigma = options_.motion_sigma_fraction * mean;
  if (!(sigma > 0.0)) return mean;
  return mean + sigma * draws.normal();
}

NodeId GraphParticleFilter::nearest_path_node(const Particle& p) const {
  const double* cumulative = path_cumulative_m(p.path);
  std::int32_t k = p.path_index;
  if (k + 1 < path_size(p.path)) {
    const double a = cumulative[k], b = cumulative[k + 1];
    if (p.along_m - a > 0.5 * (b - a)) ++k;
  }
  return path_nodes(p.path)[k];
}

void GraphParticleFilter::walk_on_path(Particle& p, double s_m) const {
  const std::int32_t size = path_size(p.path);
  const double* cumulative = path_cumulative_m(p.path);
  std::int32_t k = p.path_index;
  if (s_m > 0.0) {
    const double along_m = std::min(p.along_m + s_m, cumulative[size - 1]);
    p.along_m = along_m;
    // The nodes passed: a step passes none, one or two about equally often,
    // which no branch predicts; so two tests without a branch, then the loop
    // for the rare longer step (the same test as `while (passes(k)) ++k`).
    auto passes = [&](std::int32_t j) {
      return static_cast<std::int32_t>(j + 1 < size) &
             static_cast<std::int32_t>(cumulative[std::min(j + 1, size - 1)] <= along_m);
    };
    k += passes(k);
    k += passes(k);
    while (k + 1 < size && cumulative[k + 1] <= along_m) ++k;
    p.path_index = k;
  }
  // nearest_path_node, with the path's tables at hand (the filter's most frequent step).
  if (k + 1 < size && p.along_m - cumulative[k] > 0.5 * (cumulative[k + 1] - cumulative[k])) ++k;
  p.node = path_nodes(p.path)[k];
}

NodeId ParticleFilterModel::next_hop(NodeId from, NodeId target) const {
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from.value)) << 32) |
                            static_cast<std::uint32_t>(target.value);
  if (hop_memo) {
    const std::lock_guard<std::mutex> lock(hop_memo->mutex);
    const auto it = hop_memo->hops.find(key);
    if (it != hop_memo->hops.end()) return it->second;
  }
  NodeId best;
  float best_m = kUnreachable;
  // Only a neighbour strictly nearer the target: with zero-length edges
  // (coincident nodes on real maps) two neighbours can tie and a particle
  // would hop between them for ever without walking a metre.
  // The target's row (distances are symmetric): one row per target, not one per node.
  const DistanceRow to_target = map->human_distances_from(target);
  const float from_m = to_target[from];
  for (std::size_t i = neighbor_offset[from.index()]; i < neighbor_offset[from.index() + 1]; ++i) {
    if (!(to_target[neighbors[i].node] < from_m)) continue;
    const float m = neighbors[i].length_m + to_target[neighbors[i].node];
    if (m < best_m) {
      best_m = m;
      best = neighbors[i].node;
    }
  }
  if (hop_memo) {
    const std::lock_guard<std::mutex> lock(hop_memo->mutex);
    if (hop_memo->hops.size() < HopMemo::kMaxEntries) hop_memo->hops.emplace(key, best);
  }
  return best;
}

namespace {

// Back on the path at its rejoin node.
void rejoin(Particle& p, double along_m) {
  p.off_path = false;
  p.path_index = p.rejoin_index;
  p.along_m = along_m;
  p.rejoin_index = -1;
  p.hop_to = NodeId();
  p.hop_progress_m = 0.0;
}

}  // namespace

void GraphParticleFilter::walk_off_path(Particle& p, double s_m) const {
  if (!(s_m > 0.0)) return;
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(p.path)];
  const NodeId target = tp.nodes[static_cast<std::size_t>(p.rejoin_index)];
  while (true) {
    if (p.hop_from == target) {
      rejoin(p, cumulative_m(p.path, p.rejoin_index));
      walk_on_path(p, s_m);
      return;
    }
    if (!p.hop_to.valid()) {
      p.hop_to = next_hop(p.hop_from, target);
      if (!p.hop_to.valid()) {  // cannot happen on a consistent map: give up the detour
        rejoin(p, cumulative_m(p.path, p.rejoin_index));
        walk_on_path(p, 0.0);
        return;
      }
      p.hop_progress_m = 0.0;
      p.hop_length_m = hop_length_m(p.hop_from, p.hop_to);
    }
    const double need = p.hop_length_m - p.hop_progress_m;
    if (s_m < need) {
      p.hop_progress_m += s_m;
      break;
    }
    s_m -= need;
    p.hop_from = p.hop_to;
    p.hop_to = NodeId();
    p.hop_progress_m = 0.0;
    if (!(s_m > 0.0) && p.hop_from != target) break;
  }
  p.node = p.hop_to.valid() && 2.0 * p.hop_progress_m > p.hop_length_m ? p.hop_to : p.hop_from;
}

void GraphParticleFilter::leave_path(Particle& p, Draws& draws) const {
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(p.path)];
  const NodeId here = nearest_path_node(p);
  // Index of `here` on the path (path_index or the one after).
  std::int32_t j = p.path_index;
  if (tp.nodes[static_cast<std::size_t>(j)] != here) ++j;
  if (j + 1 >= path_size(p.path)) return;
  const NodeId next = tp.nodes[static_cast<std::size_t>(j) + 1];
  const std::size_t begin = model_->neighbor_offset[here.index()], end = model_->neighbor_offset[here.index() + 1];
  std::int64_t count = 0;
  for (std::size_t i = begin; i < end; ++i) count += model_->neighbors[i].node != next ? 1 : 0;
  if (count == 0) return;
  std::int64_t pick = draws.rng.uniform_int(0, count - 1);
  NodeId chosen;
  for (std::size_t i = begin; i < end; ++i) {
    if (model_->neighbors[i].node == next) continue;
    if (pick-- == 0) {
      chosen = model_->neighbors[i].node;
      break;
    }
  }
  p.off_path = true;
  p.rejoin_index = j + 1;
  p.hop_from = chosen;
  p.hop_to = NodeId();
  p.hop_progress_m = 0.0;
  p.node = chosen;
}

void GraphParticleFilter::wander(Particle& p, Draws& draws) const {
  const NodeId here = p.node;
  const std::size_t begin = model_->neighbor_offset[here.index()], end = model_->neighbor_offset[here.index() + 1];
  if (begin == end) return;
  const auto pick = static_cast<std::size_t>(draws.rng.uniform_int(0, static_cast<std::int64_t>(end - begin) - 1));
  p.hop_from = model_->neighbors[begin + pick].node;
  p.hop_to = NodeId();
  p.hop_progress_m = 0.0;
  p.node = p.hop_from;
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(p.path)];
  if (p.hop_from == tp.nodes[static_cast<std::size_t>(p.rejoin_index)]) {
    rejoin(p, cumulative_m(p.path, p.rejoin_index));
    p.node = p.hop_from;
  }
}

void GraphParticleFilter::arrive(Particle& p, Draws& draws) const {
  const HumanParameters& human = map_->person.human;
  p.waiting = true;
  p.off_path = false;
  p.node = map_->destinations[static_cast<std::size_t>(p.destination)].node;
  const double wait_s = draws.rng.uniform(human.wait_min_s, human.wait_max_s);
  p.wait_steps = static_cast<std::int32_t>(std::ceil(wait_s / dt_s_));
  const int visits = human.visits;
  if (visits > 0 && p.legs >= visits) p.finished = true;
}

void GraphParticleFilter::move(Particle& p, Draws& draws) const {
  if (p.finished) return;
  if (p.waiting) {
    if (p.wait_steps > 0) {
      --p.wait_steps;
      return;
    }
    start_leg(p, p.destination, draws);
    if (p.finished) return;
  }
  ++p.leg_steps;
  const bool detour = options_.detour_probability > 0.0 && draws.rng.bernoulli(options_.detour_probability);
  if (p.off_path) {
    if (detour) {
      wander(p, draws);  // may land back on the path
    } else {
      walk_off_path(p, step_sample_m(p, draws));
    }
  } else {
    if (detour) leave_path(p, draws);
    if (!p.off_path) walk_on_path(p, step_sample_m(p, draws));
  }
  if (!p.off_path && p.along_m >= cumulative_m(p.path, path_size(p.path) - 1)) arrive(p, draws);
}

void GraphParticleFilter::predict() {
  for (Particle& p : particles_) move(p, motion_);
  ++step_count_;
}

// ---------------------------------------------------------------- observation

void GraphParticleFilter::update_detection(Point2 position) {
  const double inv_two_sigma2 = 1.0 / (2.0 * options_.observation_sigma_m * options_.observation_sigma_m);
  // Squared distances into the weights' scale: subtracting the smallest keeps
  // the nearest particle's factor at 1 (no underflow of every weight).
  // Particles gather on few nodes: each node's distance and factor is
  // computed once (the numbers a per-particle loop computes).
  scratch_touched_.clear();
  double min_d2 = std::numeric_limits<double>::infinity();
  for (const Particle& p : particles_) {
    const std::size_t k = p.node.index();
    if (scratch_in_view_[k] != 0) continue;
    scratch_in_view_[k] = 1;
    scratch_touched_.push_back(static_cast<std::int32_t>(k));
    const Point2 q = map_->nodes[k].position;
    const double dx = q.x_m - position.x_m, dy = q.y_m - position.y_m;
    scratch_node_weight_[k] = dx * dx + dy * dy;
    min_d2 = std::min(min_d2, scratch_node_weight_[k]);
  }
  for (const std::int32_t k : scratch_touched_) {
    double& factor = scratch_node_weight_[static_cast<std::size_t>(k)];
    factor = std::exp(-(factor - min_d2) * inv_two_sigma2);
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) weights_[i] *= scratch_node_weight_[particles_[i].node.index()];
  clear_touched();
  finish_update(std::exp(-min_d2 * inv_two_sigma2));
}

void GraphParticleFilter::clear_touched() {
  for (const std::int32_t k : scratch_touched_) {
    scratch_node_weight_[static_cast<std::size_t>(k)] = 0.0;
    scratch_in_view_[static_cast<std::size_t>(k)] = 0;
  }
  scratch_touched_.clear();
}

void GraphParticleFilter::update_no_detection(const std::vector<NodeId>& view_nodes, Point2 robot_position) {
  // Marks: 1 in view, 2 in view with its factor computed (once per node, on
  // the first particle there).
  for (NodeId k : view_nodes) {
    if (k.valid() && k.index() < node_count_) scratch_in_view_[k.index()] = 1;
  }
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const std::size_t k = particles_[i].node.index();
    if (scratch_in_view_[k] == 0) continue;
    if (scratch_in_view_[k] == 1) {
      scratch_node_weight_[k] =
          false_negative_probability(map_->parameters, distance_m(map_->nodes[k].position, robot_position));
      scratch_in_view_[k] = 2;
    }
    weights_[i] *= scratch_node_weight_[k];
  }
  for (NodeId k : view_nodes) {
    if (!k.valid() || k.index() >= node_count_) continue;
    scratch_in_view_[k.index()] = 0;
    scratch_node_weight_[k.index()] = 0.0;
  }
  finish_update(1.0);
}

void GraphParticleFilter::finish_update(double likelihood_scale) {
  const std::size_t count = particles_.size();
  double sum = 0.0;
  for (double w : weights_) sum += w;
  // The weights summed to 1 before the update: their sum now, times the
  // factor the update divided out, is its mean likelihood.
  const double likelihood = sum * likelihood_scale;
  last_update_likelihood_ = likelihood;
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    std::fill(weights_.begin(), weights_.end(), 1.0 / static_cast<double>(count));
  } else {
    const double inv = 1.0 / sum;
    for (double& w : weights_) w *= inv;
  }
  last_update_n_eff_ = effective_sample_size();
  double inject = 0.0;
  if (options_.recovery_alpha_fast > 0.0 && std::isfinite(likelihood)) {
    if (w_slow_ <= 0.0) w_slow_ = w_fast_ = likelihood;
    w_slow_ += options_.recovery_alpha_slow * (likelihood - w_slow_);
    w_fast_ += options_.recovery_alpha_fast * (likelihood - w_fast_);
    if (w_slow_ > 0.0) inject = std::max(0.0, 1.0 - w_fast_ / w_slow_);
  }
  if (inject > 0.0) {
    resample();
    for (Particle& p : particles_) {
      if (!(recovery_.rng.uniform01() < inject)) continue;
      redraw_leg(p, recovery_);
      ++injected_count_;
    }
    w_slow_ = w_fast_ = 0.0;
    return;
  }
  if (!(last_update_n_eff_ < options_.resample_threshold * static_cast<double>(count))) return;
  resample();
}

void GraphParticleFilter::resample() {
  const std::size_t count = particles_.size();
  // Low-variance (systematic) resampling: one uniform offset, N equally spaced pointers.
  const double step = 1.0 / static_cast<double>(count);
  const double u0 = resample_rng_.uniform01() * step;
  std::size_t i = 0;
  double c = weights_[0];
  for (std::size_t m = 0; m < count; ++m) {
    const double target = u0 + static_cast<double>(m) * step;
    while (target > c && i + 1 < count) c += weights_[++i];
    scratch_particles_[m] = particles_[i];
  }
  particles_.swap(scratch_particles_);
  std::fill(weights_.begin(), weights_.end(), step);
  ++resample_count_;
}

double GraphParticleFilter::effective_sample_size() const {
  double s2 = 0.0;
  for (double w : weights_) s2 += w * w;
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

// ---------------------------------------------------------------- prediction

ParticlePrediction GraphParticleFilter::predict_ahead(int steps) {
  if (steps < 0) throw std::invalid_argument("GraphParticleFilter::predict_ahead: steps must be >= 0");
  Draws draws(sim::derive_seed(prediction_seed_, static_cast<std::uint64_t>(step_count_)));
  const std::size_t count = particles_.size();
  const auto sample =
      options_.prediction_sample >= 1.0
          ? count
          : std::max<std::size_t>(
                1, static_cast<std::size_t>(std::lround(options_.prediction_sample * static_cast<double>(count))));
  if (sample == count) {
    std::copy(particles_.begin(), particles_.end(), scratch_particles_.begin());
    scratch_weights_.assign(weights_.begin(), weights_.end());
  } else {
    // A systematic draw by weight, as resample() does: the copies carry the
    // belief with equal weights, and moving fewer of them is cheaper.
    const double step = 1.0 / static_cast<double>(sample);
    const double u0 = draws.rng.uniform01() * step;
    std::size_t i = 0;
    double c = weights_[0];
    for (std::size_t m = 0; m < sample; ++m) {
      const double target = u0 + static_cast<double>(m) * step;
      while (target > c && i + 1 < count) c += weights_[++i];
      scratch_particles_[m] = particles_[i];
    }
    scratch_weights_.assign(sample, step);
  }
  for (int s = 0; s < steps; ++s) {
    for (std::size_t m = 0; m < sample; ++m) move(scratch_particles_[m], draws);
  }
  return cluster(scratch_particles_, scratch_weights_, steps);
}

ParticlePrediction GraphParticleFilter::cluster(const std::vector<Particle>& particles,
                                                const std::vector<double>& weights, int steps) {
  // Only the nodes holding a copy are candidates: O(N particles), whatever the map's size.
  scratch_touched_.clear();
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const std::size_t k = particles[i].node.index();
    if (scratch_in_view_[k] == 0) {
      scratch_in_view_[k] = 1;
      scratch_touched_.push_back(static_cast<std::int32_t>(k));
    }
    scratch_node_weight_[k] += weights[i];
  }
  ParticlePrediction out;
  out.steps = steps;
  double best = -1.0;
  for (const std::int32_t k : scratch_touched_) {
    if (!(scratch_node_weight_[static_cast<std::size_t>(k)] > 0.0)) continue;
    double score = scratch_node_weight_[static_cast<std::size_t>(k)];
    for (std::size_t i = model_->neighbor_offset[static_cast<std::size_t>(k)];
         i < model_->neighbor_offset[static_cast<std::size_t>(k) + 1]; ++i) {
      score += scratch_node_weight_[model_->neighbors[i].node.index()];
    }
    // As a scan in ascending node order: the lowest id wins ties.
    if (score > best || (score == best && k < out.node.value)) {
      best = score;
      out.node = NodeId(k);
    }
  }
  clear_touched();
  out.cluster_weight = std::max(0.0, best);
  out.destination = predicted_destination(&out.destination_weight);
  if (out.destination >= 0) out.destination_node = map_->destinations[static_cast<std::size_t>(out.destination)].node;
  return out;
}

std::int32_t GraphParticleFilter::predicted_destination(double* weight) const {
  // On the stack for the usual few destinations: no allocation in a step.
  constexpr std::size_t kOnStack = 64;
  const std::size_t d_count = map_->destinations.size();
  std::array<double, kOnStack> stack;
  std::vector<double> heap(d_count > kOnStack ? d_count : 0, 0.0);
  double* per_destination = d_count > kOnStack ? heap.data() : stack.data();
  std::fill(per_destination, per_destination + d_count, 0.0);
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const std::int32_t d = particles_[i].destination;
    if (d >= 0) per_destination[static_cast<std::size_t>(d)] += weights_[i];
  }
  const double* best = std::max_element(per_destination, per_destination + d_count);
  if (weight != nullptr) *weight = *best;
  return static_cast<std::int32_t>(best - per_destination);
}

double GraphParticleFilter::remaining_walk_m(std::int32_t destination) const {
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Particle& p = particles_[i];
    if (p.destination != destination) continue;
    weight += weights_[i];
    sum += weights_[i] * remaining_walk_m(p);
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

double GraphParticleFilter::remaining_walk_m(const Particle& p) const {
  if (p.waiting || p.finished || p.path < 0) return 0.0;
  const double end_m = cumulative_m(p.path, path_size(p.path) - 1);
  double left_m = end_m - p.along_m;
  if (p.off_path) left_m = end_m - cumulative_m(p.path, p.rejoin_index) + (p.hop_length_m - p.hop_progress_m);
  return std::max(0.0, left_m);
}

// ---------------------------------------------------------------- accessors

std::vector<double> GraphParticleFilter::node_histogram() const {
  std::vector<double> out(node_count_, 0.0);
  for (std::size_t i = 0; i < particles_.size(); ++i) out[particles_[i].node.index()] += weights_[i];
  return out;
}

Point2 GraphParticleFilter::particle_position(const Particle& p) const {
  // `along_m` metres from node `from` along the (shortest human) edge to `to`.
  auto along_edge = [&](NodeId from, NodeId to, double along_m) {
    const std::vector<Point2> polyline = edge_polyline(*map_, human_edge_between(*map_, from, to), from);
    if (polyline.empty()) return map_->nodes[from.index()].position;
    return point_at(polyline, cumulative_lengths(polyline), along_m);
  };
  if (p.off_path) {
    if (!p.hop_to.valid() || !(p.hop_length_m > 0.0)) return map_->nodes[p.hop_from.index()].position;
    return along_edge(p.hop_from, p.hop_to, std::clamp(p.hop_progress_m, 0.0, p.hop_length_m));
  }
  if (p.path < 0) return map_->nodes[p.node.index()].position;
  const TypicalPath& tp = map_->person.paths[static_cast<std::size_t>(p.path)];
  const std::int32_t k = p.path_index;
  const NodeId a = tp.nodes[static_cast<std::size_t>(k)];
  if (p.waiting || k + 1 >= path_size(p.path)) return map_->nodes[(p.waiting ? p.node : a).index()].position;
  const double s0 = cumulative_m(p.path, k), s1 = cumulative_m(p.path, k + 1);
  return along_edge(a, tp.nodes[static_cast<std::size_t>(k) + 1], std::clamp(p.along_m - s0, 0.0, s1 - s0));
}

}  // namespace foresight::follow
