// The hand-offs between search and following (docs/assist.md).
#include "foresight/runtime/assist/belief_handoff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace foresight::assist {
namespace {

using follow::Particle;

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("belief hand-off: " + what); }

// The fine states near `z` with their detection likelihood, weighted by
// `prior(state)`; shared by both search -> follow variants.
// `states`: the HMM's fine_states() (default) or its chain's states.
template <typename Prior>
std::vector<follow::LegHypothesis> near_detection(const CompiledMap& map, const search::PersonHmm& hmm, Point2 z,
                                                  const HandoffOptions& options, Prior prior,
                                                  const std::vector<search::FineState>* of_states = nullptr) {
  const std::string problem = check_handoff_options(options);
  if (!problem.empty()) fail(problem);
  if (!std::isfinite(z.x_m) || !std::isfinite(z.y_m)) fail("the detection is not finite");
  const std::vector<search::FineState>& states = of_states != nullptr ? *of_states : hmm.fine_states();
  if (states.empty()) fail("the person model has no fine states (build the HMM with PersonHmm::build)");
  // Within the radius; else the nearest node that carries a fine state.
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const search::FineState& x : states)
    nearest_m = std::min(nearest_m, distance_m(map.nodes[x.node.index()].position, z));
  const double reach_m = std::max(options.radius_m, nearest_m);
  const double two_sigma2 = 2.0 * options.detection_sigma_m * options.detection_sigma_m;
  std::vector<follow::LegHypothesis> out;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const search::FineState& x = states[s];
    const double d = distance_m(map.nodes[x.node.index()].position, z);
    if (d > reach_m) continue;
    // exp(-(d² - d_min²) / 2σ²): relative to the nearest, so a detection far
    // from every path still leaves positive weights.
    const double likelihood = std::exp(-(d * d - nearest_m * nearest_m) / two_sigma2);
    const double w = prior(s, x) * likelihood;
    if (!(w > 0.0)) continue;
    follow::LegHypothesis h;
    h.path = x.path;
    h.path_index = x.path_index;
    h.destination = x.destination;
    h.weight = w;
    out.push_back(h);
  }
  return out;
}

// The node nearest to node `from` (Euclidean; the lowest id on ties) for
// which `wanted(k)` holds; `from` itself when none does.
template <typename Wanted>
std::size_t nearest_node_where(const CompiledMap& map, std::size_t from, Wanted wanted) {
  std::size_t best = from;
  double best_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (!wanted(k)) continue;
    const double d = distance_m(map.nodes[from].position, map.nodes[k].position);
    if (d < best_m) {
      best_m = d;
      best = k;
    }
  }
  return best;
}

// Adds `weight` to the wait at `destination` (path < 0) or to the walking
// states of (path, path_index), split evenly over the chain's speed classes
// (neither the particles nor H1 know the speed). False when there is none.
bool add_to_states(const search::FineChain& chain, std::int32_t path, std::int32_t path_index, std::int32_t destination,
                   double weight, search::FineBelief& b) {
  if (path < 0) {
    const int s = chain.waiting_state(destination);
    if (s >= 0) b[s] += weight;
    return s >= 0;
  }
  int found = 0;  // counted first: the weight is split over the classes that have a state
  for (int c = 0; c < chain.speed_class_count(); ++c) found += chain.walking_state(path, path_index, c) >= 0 ? 1 : 0;
  for (int c = 0; c < chain.speed_class_count(); ++c) {
    const int s = chain.walking_state(path, path_index, c);
    if (s >= 0) b[s] += weight / static_cast<double>(found);
  }
  return found > 0;
}

// The model's own shares of the fine states near the detection: a belief
// with no mass there (the search was wrong) still starts the filter.
std::vector<follow::LegHypothesis> model_shares(const CompiledMap& map, const search::PersonHmm& hmm, Point2 z,
                                                const HandoffOptions& options) {
  return near_detection(map, hmm, z, options, [](std::size_t, const search::FineState& x) { return x.mass; });
}

}  // namespace

std::string check_handoff_options(const HandoffOptions& o) {
  if (!(std::isfinite(o.detection_sigma_m) && o.detection_sigma_m > 0.0)) return "detection_sigma_m must be > 0";
  if (!(std::isfinite(o.radius_m) && o.radius_m > 0.0)) return "radius_m must be > 0";
  if (!(o.prior_mix >= 0.0 && o.prior_mix <= 1.0)) return "prior_mix must lie in [0, 1]";
  if (!(o.fine_filter_share >= 0.0 && o.fine_filter_share <= 1.0)) return "fine_filter_share must lie in [0, 1]";
  if (o.speed_classes < 1 || o.speed_classes > 64) return "speed_classes must lie in [1, 64]";
  return {};
}

std::vector<follow::LegHypothesis> hypotheses_from_belief(const CompiledMap& map, const search::PersonHmm& hmm,
                                                          const search::Belief& belief, Point2 detection,
                                                          const HandoffOptions& options) {
  if (static_cast<std::size_t>(belief.size()) != map.node_count() || hmm.node_count() != map.node_count()) {
    fail("the belief (" + std::to_string(belief.size()) + ") and the HMM (" + std::to_string(hmm.node_count()) +
         ") must have one entry per map node (" + std::to_string(map.node_count()) + ")");
  }
  // Σ of the fine masses at each node: occupation likelihood times its total.
  std::vector<double> node_mass(map.node_count(), 0.0);
  for (const search::FineState& x : hmm.fine_states()) node_mass[x.node.index()] += x.mass;
  std::vector<follow::LegHypothesis> out =
      near_detection(map, hmm, detection, options, [&](std::size_t, const search::FineState& x) {
        const double at_node = node_mass[x.node.index()];
        return at_node > 0.0 ? belief[static_cast<Eigen::Index>(x.node.index())] * x.mass / at_node : 0.0;
      });
  // A belief with no mass near the detection (the search was wrong): the
  // model's own shares there, so the filter still starts.
  if (out.empty()) out = model_shares(map, hmm, detection, options);
  return out;
}

std::vector<follow::LegHypothesis> hypotheses_from_fine_belief(const CompiledMap& map, const search::PersonHmm& hmm,
                                                               const search::FineBelief& belief, Point2 detection,
                                                               const HandoffOptions& options) {
  if (static_cast<std::size_t>(belief.size()) != hmm.fine_chain().state_count()) {
    fail("the fine belief (" + std::to_string(belief.size()) + ") must have one entry per fine state (" +
         std::to_string(hmm.fine_chain().state_count()) + ")");
  }
  std::vector<follow::LegHypothesis> out = near_detection(
      map, hmm, detection, options,
      [&](std::size_t s, const search::FineState&) { return belief[static_cast<Eigen::Index>(s)]; },
      &hmm.fine_chain().states());
  if (out.empty()) out = model_shares(map, hmm, detection, options);
  return out;
}

search::FineBelief fine_belief_from_filter(const follow::GraphParticleFilter& filter, const search::PersonHmm& hmm,
                                           const HandoffOptions& options, const search::FineBelief* fine_filter) {
  const std::string problem = check_handoff_options(options);
  if (!problem.empty()) fail(problem);
  const search::FineChain& chain = hmm.fine_chain();
  if (chain.empty()) fail("the person model has no fine states (build the HMM with PersonHmm::build)");
  const CompiledMap& map = filter.map();
  if (map.node_count() != hmm.node_count()) fail("the filter and the HMM are not on the same map");
  const double mix = options.prior_mix;
  search::FineBelief b = mix * chain.stationary();
  double particles_share = 1.0 - mix;
  if (fine_filter != nullptr) {
    if (static_cast<std::size_t>(fine_filter->size()) != chain.state_count())
      fail("the fine filter has the wrong size");
    const double sum = fine_filter->sum();
    if (sum > 0.0 && std::isfinite(sum)) {
      const double tau = options.fine_filter_share;
      b += (1.0 - mix) * tau / sum * *fine_filter;
      particles_share = (1.0 - mix) * (1.0 - tau);
    }
  }
  // Per node, the fine states there, for particles no state explains.
  std::vector<std::vector<int>> at_node;
  const std::vector<Particle>& particles = filter.particles();
  const std::vector<double>& weights = filter.weights();
  for (std::size_t j = 0; j < particles.size(); ++j) {
    const Particle& p = particles[j];
    const double w = particles_share * weights[j];
    if (!(w > 0.0)) continue;
    if (add_to_states(chain, p.waiting || p.finished ? -1 : p.path,
                      p.off_path ? p.rejoin_index : p.path_index,  // off the path: it walks back to rejoin there
                      p.destination, w, b)) {
      continue;
    }
    // No state for this leg (a path of zero weight): the states at the
    // nearest node that has any, by their stationary shares.
    if (at_node.empty()) {
      at_node.resize(map.node_count());
      for (std::size_t k = 0; k < chain.state_count(); ++k)
        at_node[chain.states()[k].node.index()].push_back(static_cast<int>(k));
    }
    std::size_t node = p.node.valid() && p.node.index() < map.node_count() ? p.node.index() : 0;
    if (at_node[node].empty()) node = nearest_node_where(map, node, [&](std::size_t k) { return !at_node[k].empty(); });
    double mass = 0.0;
    for (int k : at_node[node]) mass += chain.states()[static_cast<std::size_t>(k)].mass;
    for (int k : at_node[node]) b[k] += w * chain.states()[static_cast<std::size_t>(k)].mass / mass;
  }
  const double sum = b.sum();
  if (!(sum > 0.0) || !std::isfinite(sum)) return chain.stationary();
  return b / sum;
}

search::FineBelief fine_belief_from_hypotheses(const search::PersonHmm& hmm,
                                               const std::vector<follow::LegHypothesis>& hypotheses) {
  const search::FineChain& chain = hmm.fine_chain();
  search::FineBelief b = search::FineBelief::Zero(static_cast<Eigen::Index>(chain.state_count()));
  for (const follow::LegHypothesis& h : hypotheses) {
    if (h.weight > 0.0 && std::isfinite(h.weight))
      add_to_states(chain, h.path, h.path_index, h.destination, h.weight, b);
  }
  const double sum = b.sum();
  if (!(sum > 0.0) || !std::isfinite(sum)) return chain.stationary();
  return b / sum;
}

search::FineBelief detection_update(const CompiledMap& map, const search::PersonHmm& hmm,
                                    const search::FineBelief& belief, Point2 detection, const HandoffOptions& options) {
  const std::string problem = check_handoff_options(options);
  if (!problem.empty()) fail(problem);
  const search::FineChain& chain = hmm.fine_chain();
  if (static_cast<std::size_t>(belief.size()) != chain.state_count()) fail("the fine belief has the wrong size");
  if (!std::isfinite(detection.x_m) || !std::isfinite(detection.y_m)) fail("the detection is not finite");
  const std::vector<search::FineState>& states = chain.states();
  // The likelihood per node (many states share one), relative to the
  // nearest node that carries a state.
  std::vector<double> likelihood(map.node_count(), -1.0);
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const search::FineState& x : states) {
    double& d2 = likelihood[x.node.index()];
    if (d2 >= 0.0) continue;
    const double d = distance_m(map.nodes[x.node.index()].position, detection);
    d2 = d * d;
    nearest2 = std::min(nearest2, d2);
  }
  const double two_sigma2 = 2.0 * options.detection_sigma_m * options.detection_sigma_m;
  for (double& l : likelihood) {
    if (l >= 0.0) l = std::exp(-(l - nearest2) / two_sigma2);
  }
  search::FineBelief b(belief.size());
  for (std::size_t s = 0; s < states.size(); ++s) {
    b[static_cast<Eigen::Index>(s)] = belief[static_cast<Eigen::Index>(s)] * likelihood[states[s].node.index()];
  }
  const double sum = b.sum();
  if (sum > std::numeric_limits<double>::min() && std::isfinite(sum)) return b / sum;
  return fine_belief_from_hypotheses(hmm, model_shares(map, hmm, detection, options));
}

std::vector<follow::LegHypothesis> hypotheses_uniform(const CompiledMap& map, const search::PersonHmm& hmm,
                                                      Point2 detection, const HandoffOptions& options) {
  return near_detection(map, hmm, detection, options, [](std::size_t, const search::FineState&) { return 1.0; });
}

search::Belief belief_from_filter(const follow::GraphParticleFilter& filter, const search::PersonHmm& hmm,
                                  const search::Belief& alternative, double log_evidence_filter,
                                  double log_evidence_alternative, const HandoffOptions& options,
                                  double* alternative_weight) {
  const std::string problem = check_handoff_options(options);
  if (!problem.empty()) fail(problem);
  const std::vector<double> histogram = filter.node_histogram();
  if (histogram.size() != hmm.node_count()) fail("the filter and the HMM are not on the same map");
  const search::Belief& occupation = hmm.occupation_likelihood();
  const bool tracked = options.alternative == RefindAlternative::kTracked;
  const bool tracked_belief = tracked || options.alternative == RefindAlternative::kTrackedFixed;
  const search::Belief& other = tracked_belief ? alternative : occupation;
  if (static_cast<std::size_t>(other.size()) != histogram.size()) fail("the alternative belief has the wrong size");
  // ε' from the prior ε and the evidence ratio, in logs (the products are tiny).
  double mix = options.prior_mix;
  if (tracked && mix > 0.0 && mix < 1.0) {
    const double log_odds = std::log(mix / (1.0 - mix)) + log_evidence_alternative - log_evidence_filter;
    mix = std::isfinite(log_odds) ? 1.0 / (1.0 + std::exp(-log_odds)) : (log_odds > 0.0 ? 1.0 : 0.0);
  }
  if (alternative_weight != nullptr) *alternative_weight = mix;
  const CompiledMap& map = filter.map();
  search::Belief b = mix * other;
  for (std::size_t i = 0; i < histogram.size(); ++i) {
    if (!(histogram[i] > 0.0)) continue;
    const auto occupied = [&](std::size_t k) { return occupation[static_cast<Eigen::Index>(k)] > 0.0; };
    const std::size_t to = occupied(i) ? i : nearest_node_where(map, i, occupied);
    b[static_cast<Eigen::Index>(to)] += (1.0 - mix) * histogram[i];
  }
  const double sum = b.sum();
  if (!(sum > 0.0) || !std::isfinite(sum)) return occupation;
  return b / sum;
}

}  // namespace foresight::assist
