#pragma once
// Particle filter on the topo-metric graph (dissertation 5.3, after Liao et
// al. 2003): the belief over the followed person's position when they may be
// out of view.
// The model, its parameters and costs: docs/following.md, "Particle filter specification".
// The map (and its person model) must outlive the filter and its copies.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/person_prediction.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::follow {

struct ParticleFilterOptions {
  std::size_t particle_count = 1000;
  double speed_mps = 0.0;  // estimated walking speed; <= 0: midpoint of the human range
  // Each particle walks at its own speed, drawn uniformly from the person
  // model's range when the particle is made (speed_mps <= 0 only): a
  // person's pace is a property of the person, not step noise, and a filter
  // whose particles all walk the mean pace runs ahead of a slow person
  // (off: the as-written filter; the learned variants' "pace" turns it on).
  bool speed_per_particle = false;
  double motion_sigma_fraction = 0.3;  // sigma of the step length, as a fraction of v * dt
  double detour_probability = 0.05;    // per step: leave the path / wander on
  double observation_sigma_m = 1.0;    // detection likelihood width
  double resample_threshold = 0.5;     // resample when N_eff < threshold * N
  int prediction_steps = 3;            // i of the i-steps-ahead prediction
  // Share of the particles the prediction moves ahead, drawn by weight
  // (systematic); in (0, 1], 1: every particle with its weight (the
  // learned variants' "lean" moves a quarter: the prediction is most of a step's cost).
  double prediction_sample = 1.0;
  // Recovery (see above): both 0 = off; else 0 < slow < fast <= 1.
  double recovery_alpha_slow = 0.0;
  double recovery_alpha_fast = 0.0;
};

// Whether (slow, fast) are valid recovery rates: both 0 (off), or 0 < slow < fast <= 1.
inline bool valid_recovery_rates(double slow, double fast) {
  return (slow == 0.0 && fast == 0.0) || (slow > 0.0 && slow < fast && fast <= 1.0);
}

struct Particle {
  std::int32_t path = -1;          // index into map.person.paths of the current (or last) leg
  std::int32_t destination = -1;   // index into map.destinations: walked to, or waited at
  std::int32_t path_index = 0;     // last node of the path passed: cumulative(path_index) <= along_m
  double along_m = 0.0;            // arc length along the path's node polyline
  NodeId node;                     // current graph node
  bool off_path = false;           // on a detour
  bool waiting = false;            // standing at `destination`
  bool finished = false;           // all legs done, stays at `destination`
  std::int32_t rejoin_index = -1;  // off path: path node index walked back to
  NodeId hop_from;                 // off path: last node reached
  NodeId hop_to;                   // off path: next node on the way back (invalid before the first move)
  double hop_progress_m = 0.0;     // off path: metres walked from hop_from toward hop_to
  double hop_length_m = 0.0;       // off path: length of the edge hop_from - hop_to
  std::int32_t wait_steps = 0;     // waiting: steps left before leaving
  std::int32_t legs = 0;           // legs started
  std::int32_t leg_steps = 0;      // steps walked since the current leg started
  double speed_mps = 0.0;          // its walking pace (ParticleFilterOptions::speed_per_particle)
};

// The filter's prediction (core/person_prediction.hpp).
using ParticlePrediction = PersonPrediction;

// One hypothesis about the person at the moment they are found (an assist
// session's hand-off, docs/assist.md): walking map.person.paths[path] and
// standing at its node path_index, or, with path < 0, waiting at
// `destination`. Weights need not be normalised.
struct LegHypothesis {
  std::int32_t path = -1;
  std::int32_t path_index = 0;
  std::int32_t destination = -1;  // waiting at it when path < 0
  double weight = 0.0;
};

// The map's person model as the filter walks it: human-passable adjacency,
// the typical paths' arc lengths and the leg tables. Built once per map (with
// the person model's validation) and shared, read only, by every filter on
// that map: training and the benchmarks start a filter per episode, and
// building these tables costs more than a short episode's updates.
struct ParticleFilterModel {
  struct HumanNeighbor {
    NodeId node;
    float length_m = 0.0F;
  };
  // std::invalid_argument (MapInvariantError for the person model) naming
  // what the filter cannot run on; `map` must outlive the model.
  static std::shared_ptr<const ParticleFilterModel> build(const CompiledMap& map);
  // Length of the human-passable edge from -> to (0 when from == to, +inf when none).
  float hop_length_m(NodeId from, NodeId to) const;
  // The neighbour of `from` a particle walks to on its way back to path node
  // `target`: of those strictly nearer the target (human distance), the one
  // that makes the way shortest; invalid when none is.
  NodeId next_hop(NodeId from, NodeId target) const;

  const CompiledMap* map = nullptr;
  std::vector<std::size_t> neighbor_offset;          // CSR over neighbors
  std::vector<HumanNeighbor> neighbors;              // parallel edges merged (shortest kept), ascending node id
  std::vector<std::size_t> path_offset;              // per path: its entries in cumulative_m
  std::vector<double> cumulative_m;                  // arc length at each node of each path
  std::vector<NodeId> path_nodes;                    // each path's nodes, beside cumulative_m (one load per step)
  std::vector<std::vector<std::int32_t>> leg_paths;  // per destination: the paths of its legs
  std::vector<std::vector<double>> leg_cdf;          // and their cumulative probabilities

  // next_hop's answers on a map without dense distance tables, where each
  // costs a Dijkstra row of the target (the rows' cache holds fewer rows than
  // a large floor's paths have nodes): (from, target) -> hop, shared by the
  // filters of every thread. Bounded; an answer is the same computed or kept.
  struct HopMemo {
    static constexpr std::size_t kMaxEntries = std::size_t{1} << 20;
    std::mutex mutex;
    std::unordered_map<std::uint64_t, NodeId> hops;
  };
  std::unique_ptr<HopMemo> hop_memo;  // null on maps with dense tables
};

class GraphParticleFilter {
 public:
  // A ready filter for a person starting at destination `start_destination`
  // (index into map.destinations), or std::invalid_argument naming the
  // problem (bad start, options, person model or typical path). Random draws
  // come from streams split from `rng`.
  // `model` (ParticleFilterModel::build of the same map) saves building it.
  static GraphParticleFilter create(const CompiledMap& map, std::int32_t start_destination, const sim::Rng& rng,
                                    const ParticleFilterOptions& options = {},
                                    std::shared_ptr<const ParticleFilterModel> model = nullptr);
  // A filter for a person found on their way: particles drawn from the
  // hypotheses by weight (systematic draw from the init stream). A walking
  // particle has walked along_m / (speed * dt) steps of its leg; a waiting
  // one waits the rest of a wait caught at a random moment, U(0, 1) * wait_s.
  // std::invalid_argument for an index out of range, a negative or
  // non-finite weight, or no positive weight.
  static GraphParticleFilter create_from(const CompiledMap& map, const std::vector<LegHypothesis>& hypotheses,
                                         const sim::Rng& rng, const ParticleFilterOptions& options = {},
                                         std::shared_ptr<const ParticleFilterModel> model = nullptr);

  // Moves every particle one step of dt_s().
  void predict();
  // The person was detected at `position`.
  void update_detection(Point2 position);
  // The person was not detected; `view_nodes` are the graph nodes currently
  // in the robot's view, `robot_position` where the robot stands.
  void update_no_detection(const std::vector<NodeId>& view_nodes, Point2 robot_position);

  // Heaviest-cluster node after `steps` (>= 0) steps without observations
  // and the predicted final destination; options().prediction_steps by default.
  ParticlePrediction predict_ahead(int steps);
  ParticlePrediction predict_ahead() { return predict_ahead(options_.prediction_steps); }
  // Destination with the largest total weight (see above), and that weight.
  std::int32_t predicted_destination(double* weight = nullptr) const;
  // The metres the particles heading to `destination` have still to walk on
  // their typical path (weighted mean; 0 for those waiting there; an off-path
  // particle counts the rest of its path from its rejoin node plus the rest
  // of the hop it is on), 0 when none is. O(N).
  double remaining_walk_m(std::int32_t destination) const;
  // The same for one particle: the metres it has still to walk to its
  // destination (0 when waiting or finished there). O(1).
  double remaining_walk_m(const Particle& particle) const;

  // The estimated walking speed may be refined by the caller (> 0).
  void set_speed_mps(double speed_mps);
  double speed_mps() const { return speed_mps_; }

  const std::vector<Particle>& particles() const { return particles_; }
  const std::vector<double>& weights() const { return weights_; }
  std::size_t size() const { return particles_.size(); }
  // 1 / sum w^2 of the current weights (N right after a resampling).
  double effective_sample_size() const;
  // N_eff computed by the last update, before any resampling (N before the first update).
  double last_update_effective_sample_size() const { return last_update_n_eff_; }
  // The mean likelihood Σ_i w_i p(z | x_i) of the last update's observation
  // (the filter's evidence for it; 1 before the first update).
  double last_update_likelihood() const { return last_update_likelihood_; }
  std::size_t resample_count() const { return resample_count_; }
  // Particles redrawn by the recovery so far.
  std::size_t injected_count() const { return injected_count_; }
  std::int64_t step_count() const { return step_count_; }
  // Weight per graph node (node_count() entries, sums to 1).
  std::vector<double> node_histogram() const;
  // Metric position of a particle (its point on the path or on the hop).
  Point2 particle_position(const Particle& particle) const;
  double dt_s() const { return dt_s_; }
  const ParticleFilterOptions& options() const { return options_; }
  const CompiledMap& map() const { return *map_; }

 private:
  // The random stream of one propagation, with the spare normal of the polar method.
  struct Draws {
    explicit Draws(sim::Rng r) : rng(r) {}
    // Seeded in place: a generator's state is 2.5 KB, not worth a copy per prediction.
    explicit Draws(std::uint64_t seed) : rng(seed) {}
    double normal() { return normals.next(rng); }
    sim::Rng rng;
    PolarNormalSampler normals;
  };

  GraphParticleFilter() = default;
  // Checks the options and the person model and builds the tables; the
  // particles are default-constructed, uniformly weighted.
  static GraphParticleFilter prepared(const CompiledMap& map, const ParticleFilterOptions& options,
                                      std::shared_ptr<const ParticleFilterModel> model);
  // Splits the streams off `rng`; returns the init stream's draws.
  Draws seed_streams(const sim::Rng& rng);

  void start_leg(Particle& p, std::int32_t from_destination, Draws& draws) const;
  // A typical path of a leg from `from_destination` (the leg table's draw); -1 when there is none.
  std::int32_t draw_leg(std::int32_t from_destination, Draws& draws) const;
  // Recovery: `p` on a newly drawn leg from its leg's start, where it stands.
  void redraw_leg(Particle& p, Draws& draws) const;
  void move(Particle& p, Draws& draws) const;
  void walk_on_path(Particle& p, double s_m) const;
  void walk_off_path(Particle& p, double s_m) const;
  void arrive(Particle& p, Draws& draws) const;
  void leave_path(Particle& p, Draws& draws) const;
  void wander(Particle& p, Draws& draws) const;
  NodeId next_hop(NodeId from, NodeId target) const { return model_->next_hop(from, target); }
  float hop_length_m(NodeId from, NodeId to) const { return model_->hop_length_m(from, to); }
  NodeId nearest_path_node(const Particle& p) const;
  double cumulative_m(std::int32_t path, std::int32_t index) const { return path_cumulative_m(path)[index]; }
  // A path's arc lengths and nodes (ParticleFilterModel), indexed by path node.
  const double* path_cumulative_m(std::int32_t path) const {
    return model_->cumulative_m.data() + model_->path_offset[static_cast<std::size_t>(path)];
  }
  const NodeId* path_nodes(std::int32_t path) const {
    return model_->path_nodes.data() + model_->path_offset[static_cast<std::size_t>(path)];
  }
  std::int32_t path_size(std::int32_t path) const {
    return static_cast<std::int32_t>(model_->path_offset[static_cast<std::size_t>(path) + 1] -
                                     model_->path_offset[static_cast<std::size_t>(path)]);
  }
  double step_sample_m(const Particle& p, Draws& draws) const;
  // A particle's pace: drawn from the human speed range, or the estimate.
  double draw_speed_mps(Draws& draws) const;
  float human_distance_m(NodeId a, NodeId b) const { return map_->human_distance(a, b); }
  // `likelihood_scale`: the factor the update divided out of every weight
  // (1, or the detection's shift), so that sum * scale is its mean likelihood.
  void finish_update(double likelihood_scale);
  void resample();
  // Zeroes the per-node scratch at the nodes in scratch_touched_, and empties it.
  void clear_touched();
  // The first weights.size() of `particles`, with those weights.
  ParticlePrediction cluster(const std::vector<Particle>& particles, const std::vector<double>& weights, int steps);

  const CompiledMap* map_ = nullptr;
  ParticleFilterOptions options_;
  std::size_t node_count_ = 0;
  double dt_s_ = 0.0;
  double speed_mps_ = 0.0;

  std::shared_ptr<const ParticleFilterModel> model_;

  std::vector<Particle> particles_;
  std::vector<double> weights_;
  Draws motion_{sim::Rng(0)};
  sim::Rng resample_rng_{0};
  std::uint64_t prediction_seed_ = 0;
  std::int64_t step_count_ = 0;
  std::size_t resample_count_ = 0;
  Draws recovery_{sim::Rng(0)};
  double w_slow_ = 0.0, w_fast_ = 0.0;
  std::size_t injected_count_ = 0;
  double last_update_n_eff_ = 0.0;
  double last_update_likelihood_ = 1.0;

  // Scratch (sized at create(), reused).
  std::vector<Particle> scratch_particles_;
  std::vector<double> scratch_node_weight_;  // all 0 between uses
  std::vector<std::uint8_t>
      scratch_in_view_;  // per node: in view (updates) or holding a copy (cluster); all 0 between uses
  std::vector<std::int32_t> scratch_touched_;
  std::vector<double> scratch_weights_;  // the prediction's copies' weights
};

}  // namespace foresight::follow
