#pragma once
// The two hand-offs of an assist session (docs/assist.md, Eq. H1 and H2):
// what search knew becomes the following particle filter's start when the
// person is found, and what following knew becomes the search's belief when
// the person is lost.
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "foresight/runtime/follow/particle_filter.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

namespace foresight::assist {

// What the follow -> re-find hand-off mixes with the filter's belief.
enum class RefindAlternative : std::uint8_t {
  // A fixed share ε of the occupation likelihood (Eq. H2). Default.
  kOccupation = 0,
  // The HMM run from the last sighting through the unseen steps (their
  // predictions and negative observations), weighted against the filter by
  // how well each explained not seeing the person (Eq. H2'). Measured, not
  // better (docs/assist.md, "What was tried").
  kTracked = 1,
  // That tracked HMM belief with the fixed share ε, the evidence not used (H2'').
  kTrackedFixed = 2,
};

// What the follow -> re-find hand-off hands over.
enum class RefindStates : std::uint8_t {
  // The filter's weight per graph node (Eq. H2); the search predicts it with
  // the lumped node chain, which forgets the leg and its direction.
  kNodes = 0,
  // The filter's weight per fine state (Eq. H2-legs): per leg and node of
  // it, or per wait; the search tracks the finer chain, which keeps them,
  // and a detection hands the fine belief straight to H1.
  kLegs = 1,
};

struct HandoffOptions {
  // Width of the detection likelihood exp(-d² / 2σ²) that weighs the fine
  // states by their node's distance d from the detection (the particle
  // filter's observation_sigma_m, 1 m).
  double detection_sigma_m = 1.0;
  // Fine states whose node lies farther than this from the detection are
  // left out (when none lies within it, those at the nearest such node).
  double radius_m = 3.0;
  // Follow -> search: ε, the prior probability that the filter is wrong
  // (kTracked) or the fixed share of the occupation likelihood (kOccupation).
  double prior_mix = 0.05;
  RefindAlternative alternative = RefindAlternative::kOccupation;
  RefindStates states = RefindStates::kLegs;  // chosen on the calibration seed (docs/assist.md)
  // kLegs: the share τ of the hand-over that comes from the exact forward
  // filter on the fine chain run through following, instead of the
  // particles (0: the particles alone).
  double fine_filter_share = 0.7;  // chosen on the calibration seed (docs/assist.md)
  // kLegs: the fine chain's walking speeds K (PersonHmm::build's
  // speed_classes); an assist session builds its HMM with it.
  int speed_classes = 5;  // chosen on the calibration seed (docs/assist.md)
};

// Search -> follow, Eq. H1: one hypothesis per fine state x of the HMM
// (hmm.fine_states()) near the detection z, weighted
//   w(x) = Bel(n_x) * mass(x) / Σ_{x' at n_x} mass(x') * exp(-|p(n_x) - z|² / 2σ²),
// with Bel the search belief predicted to the step of the detection: which
// leg of which typical path (or which wait) best explains where the person
// was found, given where the search believed them to be.
// std::invalid_argument for a belief of the wrong size, a model without
// fine states or bad options.
std::vector<follow::LegHypothesis> hypotheses_from_belief(const CompiledMap& map, const search::PersonHmm& hmm,
                                                          const search::Belief& belief, Point2 detection,
                                                          const HandoffOptions& options = {});

// Search -> follow from a search that tracks the finer chain (H1 with the
// fine belief itself): w(x) = Bel(x) * exp(-|p(n_x) - z|² / 2σ²), with Bel
// the fine belief predicted to the step of the detection; the leg and its
// direction come from the search, not from the model's shares at the node.
std::vector<follow::LegHypothesis> hypotheses_from_fine_belief(const CompiledMap& map, const search::PersonHmm& hmm,
                                                               const search::FineBelief& belief, Point2 detection,
                                                               const HandoffOptions& options = {});

// The baseline without a transfer: the same fine states, each weighted by
// the detection likelihood alone (a uniform guess over the legs and waits
// that pass near the detection).
std::vector<follow::LegHypothesis> hypotheses_uniform(const CompiledMap& map, const search::PersonHmm& hmm,
                                                      Point2 detection, const HandoffOptions& options = {});

// Follow -> search, Eq. H2 / H2': the filter's particle weights per node, F(i) =
// Σ_j w_j [node_j = i], mixed with an alternative belief A:
//   Bel_0 = (1 - ε') F + ε' A,   ε' = ε Z_A / (ε Z_A + (1 - ε) Z_F),
// where Z_F and Z_A are the filter's and the alternative's evidence for the
// observations since the last sighting (products of Σ Bel(i) p(not seen | i)
// over the unseen steps; pass their logarithms). kTracked: A is that
// tracked HMM belief; kOccupation: A is the occupation likelihood and ε' = ε
// (the evidence is not used); kTrackedFixed: A is the tracked belief and ε' = ε. Particle weight on a node the HMM
// gives no occupation (a detour off every typical path, where the HMM's belief could never leave) moves to the nearest
// node with one. Sums to 1; `alternative_weight`, when given, receives ε'.
search::Belief belief_from_filter(const follow::GraphParticleFilter& filter, const search::PersonHmm& hmm,
                                  const search::Belief& alternative, double log_evidence_filter,
                                  double log_evidence_alternative, const HandoffOptions& options = {},
                                  double* alternative_weight = nullptr);

// Follow -> search, Eq. H2-legs: the filter's particle weights per fine
// state of the HMM, mixed with its stationary masses μ:
//   Bel_0(x) = (1 - ε) Σ_j w_j [x_j = x] + ε μ(x),
// where particle j's state x_j is the wait at its destination (waiting or
// finished), or its path with the last node passed (off the path: the node
// it walks back to). ε = options.prior_mix; `alternative` is not used.
// A particle on a leg without states goes to the states at the nearest
// node that has any, by their masses. Sums to 1.
// With `fine_filter` (the exact forward filter on the fine chain, run
// through following) and τ = options.fine_filter_share:
//   Bel_0 = (1 - ε) [(1 - τ) Σ_j w_j [x_j = x] + τ F(x)] + ε μ(x).
search::FineBelief fine_belief_from_filter(const follow::GraphParticleFilter& filter, const search::PersonHmm& hmm,
                                           const HandoffOptions& options = {},
                                           const search::FineBelief* fine_filter = nullptr);

// The fine belief of leg hypotheses (H1's output): each hypothesis's weight
// on its fine state (FineChain::walking_state / waiting_state), normalised;
// the stationary masses when no hypothesis has a state and a weight.
search::FineBelief fine_belief_from_hypotheses(const search::PersonHmm& hmm,
                                               const std::vector<follow::LegHypothesis>& hypotheses);

// The fine forward filter's detection update: each state scaled by
// exp(-(d² - d_min²) / 2σ²), d its node's distance from the detection z
// (σ = options.detection_sigma_m), renormalised. When that leaves no mass,
// the model's states near z by their masses (as H1 without a belief).
search::FineBelief detection_update(const CompiledMap& map, const search::PersonHmm& hmm,
                                    const search::FineBelief& belief, Point2 detection,
                                    const HandoffOptions& options = {});

// Whether the options are usable (positive sigma and radius, mix in [0, 1]);
// the message names the field otherwise (empty when fine).
std::string check_handoff_options(const HandoffOptions& options);

}  // namespace foresight::assist
