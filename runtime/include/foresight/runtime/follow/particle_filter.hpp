#pragma once
// Particle filter on the topo-metric graph (dissertation 5.3, after Liao et
// al. 2003): the belief over the followed person's position when they may be
// out of view.
// The model, its parameters and costs: docs/following.md, "Particle filter specification".
// The map (and its person model) must outlive the filter and its copies.
#include <cstddef>
#include <cstdint>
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
  double speed_mps = 0.0;              // estimated walking speed; <= 0: midpoint of the human range
  double motion_sigma_fraction = 0.3;  // sigma of the step length, as a fraction of v * dt
  double detour_probability = 0.05;    // per step: leave the path / wander on
  double observation_sigma_m = 1.0;    // detection likelihood width
  double resample_threshold = 0.5;     // resample when N_eff < threshold * N
  int prediction_steps = 3;            // i of the i-steps-ahead prediction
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

class GraphParticleFilter {
 public:
  // A ready filter for a person starting at destination `start_destination`
  // (index into map.destinations), or std::invalid_argument naming the
  // problem (bad start, options, person model or typical path). Random draws
  // come from streams split from `rng`.
  static GraphParticleFilter create(const CompiledMap& map, std::int32_t start_destination, const sim::Rng& rng,
                                    const ParticleFilterOptions& options = {});
  // A filter for a person found on their way: particles drawn from the
  // hypotheses by weight (systematic draw from the init stream). A walking
  // particle has walked along_m / (speed * dt) steps of its leg; a waiting
  // one waits the rest of a wait caught at a random moment, U(0, 1) * wait_s.
  // std::invalid_argument for an index out of range, a negative or
  // non-finite weight, or no positive weight.
  static GraphParticleFilter create_from(const CompiledMap& map, const std::vector<LegHypothesis>& hypotheses,
                                         const sim::Rng& rng, const ParticleFilterOptions& options = {});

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
  struct HumanNeighbor {
    NodeId node;
    float length_m = 0.0F;
  };

  // The random stream of one propagation, with the spare normal of the polar method.
  struct Draws {
    explicit Draws(sim::Rng r) : rng(r) {}
    double normal() { return normals.next(rng); }
    sim::Rng rng;
    PolarNormalSampler normals;
  };

  GraphParticleFilter() = default;
  // Checks the options and the person model and builds the tables; the
  // particles are default-constructed, uniformly weighted.
  static GraphParticleFilter prepared(const CompiledMap& map, const ParticleFilterOptions& options);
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
  NodeId next_hop(NodeId from, NodeId target) const;
  // Length of the human-passable edge from -> to (0 when from == to, +inf when none).
  float hop_length_m(NodeId from, NodeId to) const;
  NodeId nearest_path_node(const Particle& p) const;
  double cumulative_m(std::int32_t path, std::int32_t index) const {
    return cumulative_m_[path_offset_[static_cast<std::size_t>(path)] + static_cast<std::size_t>(index)];
  }
  std::int32_t path_size(std::int32_t path) const {
    return static_cast<std::int32_t>(path_offset_[static_cast<std::size_t>(path) + 1] -
                                     path_offset_[static_cast<std::size_t>(path)]);
  }
  double step_sample_m(Draws& draws) const;
  float human_distance_m(NodeId a, NodeId b) const { return map_->human_distance(a, b); }
  // `likelihood_scale`: the factor the update divided out of every weight
  // (1, or the detection's shift), so that sum * scale is its mean likelihood.
  void finish_update(double likelihood_scale);
  void resample();
  ParticlePrediction cluster(const std::vector<Particle>& particles, int steps);

  const CompiledMap* map_ = nullptr;
  ParticleFilterOptions options_;
  std::size_t node_count_ = 0;
  double dt_s_ = 0.0;
  double speed_mps_ = 0.0;

  // Human-passable adjacency (CSR).
  std::vector<std::size_t> neighbor_offset_;
  std::vector<HumanNeighbor> neighbors_;
  // Per path: cumulative arc length at each node (flat, offsets per path).
  std::vector<std::size_t> path_offset_;
  std::vector<double> cumulative_m_;
  // Per destination: the leg table (paths and their cumulative probabilities).
  std::vector<std::vector<std::int32_t>> leg_paths_;
  std::vector<std::vector<double>> leg_cdf_;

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
  std::vector<double> scratch_node_weight_;
  std::vector<std::uint8_t> scratch_in_view_;
};

}  // namespace foresight::follow
