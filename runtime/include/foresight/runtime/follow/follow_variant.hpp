#pragma once
// How the learned follower is trained and run (docs/following.md,
// "Variants"): the dissertation's method as written, and the measured changes
// that make it work. Every variant keeps the core of chapter 5: the state of
// Eq. 30, the reward of Eq. 31, SARSA(λ), the wait / observe / move actions.
// A variant is stored in the Q-table file's manifest ("variant.*" keys), so a
// table is always run the way it was trained.
//
// The ablation chain (each name adds one change to the one before it):
//   dissertation  as written: Eq. 16 accumulating traces, s = (robot, predicted),
//                 the greedy action of the Q-table;
//   replacing     + replacing eligibility traces (a wait repeated in place is
//                 credited once, not up to 1 / (1 - γλ) times);
//   unstuck       + a guard: after `still_guard_steps` steps standing still
//                 while the prediction does not change, the robot takes the
//                 heuristic step instead of waiting on;
//   fallback      + in a state whose greedy action training tried fewer than
//                 `min_visits` times, the heuristic step;
//   trail         + the heuristic step trails the person (follow_heuristic.hpp)
//                 instead of heading for the prediction;
//   prior         + the heuristic step is the default action, in training (the
//                 action SARSA exploits) and on the robot; the Q-table overrides
//                 it where its greedy action is worth more than
//                 `override_margin` above the heuristic's;
//   sweep         + when the predicted destination has been searched (the
//                 robot stood there since the loss), the trail heuristic
//                 searches the other destinations, nearest to the last-seen
//                 node first: a filter whose particles all sit at one place
//                 learns nothing from not seeing the person there;
//   intercept     + the trail heuristic meets the person instead of trailing
//                 them where the robot is already nearer the confidently
//                 predicted destination (weight >= `intercept_confidence`)
//                 than they are: the foresight of chapter 5, as a rule;
//   recover       + the particle filter recovers when the observations are
//                 lately worse explained than usual (augmented MCL,
//                 particle_filter.hpp): particles are redrawn on other legs
//                 from the same start, where they stand, so a confidently
//                 wrong prediction gives way to where the person went;
//   pace          + each particle walks at its own pace, drawn from the
//                 person model's speed range (particle_filter.hpp): a slow
//                 person is no longer left behind by a filter whose
//                 particles all walk the mean pace;
//   lean          + the prediction moves a quarter of the particles, drawn
//                 by weight, instead of all of them (a step costs half);
//   relative      + the relative state (follow_relative_state.hpp) instead of
//                 (robot node, predicted node): tile-coded features of the
//                 robot's position relative to the person and the predicted
//                 destination, values linear in them, learned by SARSA(λ)
//                 with linear function approximation, over relative actions
//                 (follow_relative_actions.hpp: the rule's step, ahead to the
//                 predicted destination, hold); memory independent of
//                 the map. The rule is the action ties go to (no prior's
//                 margin); another action is trusted only where training
//                 took it min_visits times with each active feature;
//   pathcost      + the reward is the path: minus the metres of each move,
//                 minus R_max when the person is not met in time, undiscounted
//                 (γ = 1), so the return is the benchmark's measure (metres,
//                 a failure priced at R_max) instead of Eq. 31's nearness.
//   detour        + the trail heuristic drives to the predicted destination
//                 instead of trailing where the robot's way from the person
//                 to it is more than `detour_ratio` longer than theirs (the
//                 person took a passage the robot cannot drive: trailing them
//                 to its mouth and round again loses them);
//   guard         + a learned `hold` is taken only while the robot is nearer
//                 the predicted destination than the person (or where they
//                 were lost): behind them, holding lets them walk out of
//                 view and then turns into looking round in place;
//   price         + the path reward's failure costs `failure_walks` mean
//                 training walks instead of a fixed R_max in metres (200 m
//                 was chosen on data/follow, whose walks average 27.2 m: a
//                 building with walks twice as long makes a failure cheap);
//   scale         + the relative state's distance tiles are in units of the
//                 mean training walk (FollowFeatures' metre tiles were sized
//                 on data/follow's): on a longer floor they widen instead of
//                 saturating at 20 m / 40 m;
//   meet          + once the person is lost (and looked for where they were
//                 last seen), the trail heuristic heads for the first
//                 destination of the tour that maximises the probability of
//                 meeting them in time (follow_meeting.hpp: per particle its
//                 destination and remaining walk against the robot's drive),
//                 instead of the three-steps-ahead prediction and the sweep
//                 nearest the last-seen node; the detour heads there too;
//   trust         + the learned values choose only while the person is in
//                 view; lost, the rule's step (the meeting tour): the
//                 relative state describes the predicted destination, not
//                 the tour over all of them that the rule plans.
// Side changes on top of "meet" (docs/following-analysis.md):
//   weigh         the look round where the person was lost is kept only
//                 while it gives at least the tour's chance of meeting them
//                 (follow_meeting.hpp, look_round_pays): a person who walked
//                 on behind a wall or through a passage the robot cannot
//                 take is not in the 360° view, and every step spent
//                 turning is a step they gain.
//   sure          (on top of weigh) a learned hold is taken only where the
//                 predicted destination has the intercept confidence: the
//                 rule's own test for waiting for the person there.
//   coming        (on top of weigh) a learned hold in view is taken only
//                 while the person comes nearer (their walk to the robot's
//                 node shorter than a step ago); one walking away is trailed.
//   vouch         (on top of weigh) after training, each start's values are
//                 run against the rule alone on that start's own training
//                 walks (the path reward's return, kVouchEpisodesPerWalk
//                 seeded episodes each, follow_training.hpp) and dropped
//                 where the rule returns more (paired, one-sided 5 %): that
//                 start's visit counts are zeroed, so the robot takes the
//                 rule's step from it.
// Changes tried on top of the default and not kept (docs/following-analysis.md):
//   pursue        the trail heuristic, once the robot stands where the
//                 person was lost, drives on toward the filter's predicted
//                 node instead of looking round there for `search_steps`
//                 steps (a person lost round a corner walks on at the robot's
//                 pace: every step spent turning is a step they gain);
//                 the look round is left for where the prediction is reached.
// Changes tried on top of "replacing" and not kept (measured in results.md):
//   seen          the state also says whether the person is in view (2 N² states);
//   shaping       potential-based shaping (Ng et al. 1999): r + γΦ(s') − Φ(s)
//                 with Φ(s) = −A*(robot, predicted).
// "heuristic" is the reference row: the heuristic step alone, no Q-table.
// Explicit sets join change names with '+', e.g. "replacing+seen".
// "default" is the variant chosen on data/follow's training trajectories
// (scripts/reproduce-following.sh, docs/results.md).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "foresight/runtime/follow/particle_filter.hpp"

namespace foresight::follow {

enum class FollowReward : std::uint8_t {
  kEq31 = 0,  // Eq. 31: R_max for a meeting by a shorter path than direct following, else -A*(x_r, x_D) - v A*(x_r,
              // x_pred) - C
  kPath = 1,  // -C per step (metres driven), -R_max when the episode ends unmet
};

enum class FollowHeuristic : std::uint8_t {
  kPrediction = 0,  // toward the predicted node, then the predicted destination
  kTrail = 1,       // follow_heuristic.hpp: trail, search where last seen, then the prediction
};

struct FollowVariant {
  std::string name = "dissertation";
  // Learning.
  bool replacing_traces = false;
  bool seen_in_state = false;
  bool potential_shaping = false;
  // Deciding.
  int still_guard_steps = 0;  // 0: no guard
  int min_visits = 0;         // 0: no fallback
  FollowHeuristic heuristic = FollowHeuristic::kPrediction;
  int search_steps = 0;               // trail: steps out of view to look round where last seen
  bool heuristic_prior = false;       // the heuristic is the default action (training and run time)
  double override_margin = 0.0;       // Q(s, greedy) - Q(s, heuristic) above this overrides (prior only)
  bool heuristic_only = false;        // reference: never use the Q-table
  bool search_destinations = false;   // trail: a searched predicted destination sends the robot to the others
  double intercept_confidence = 0.0;  // trail: meet rather than trail above this destination weight (0: never)
  bool pursue = false;                // trail: drive on toward the prediction where the person was lost
  double detour_ratio = 0.0;          // trail: intercept when the robot's way is this much longer (0: never)
  bool meet_tour = false;             // trail, lost: the destination tour of follow_meeting.hpp ("meet")
  bool weigh_look = false;            // meet: look round only where it beats the tour (look_round_pays, "weigh")
  bool sure_hold = false;             // relative: hold only at the intercept confidence ("sure")
  bool coming_hold = false;           // relative: hold in view only for a person who comes nearer ("coming")
  bool vouch_values = false;          // relative: per start, values only where they beat the rule in training ("vouch")
  bool values_in_view_only = false;   // relative: the learned actions only while the person is in view ("trust")
  bool hold_guard = false;            // relative: hold only while nearer the predicted destination than the person
  // "price": a failure costs this many mean training walks (0: R_max in metres).
  double failure_walks = 0.0;
  // "scale": the relative state's distances are tiled in units of the mean
  // training walk; training sets walk_m (0 until then: metres).
  bool walk_scaled_features = false;
  double walk_m = 0.0;
  // What FollowFeatures divides the metres by: walk_m / kReferenceWalkM, or 1.
  double feature_scale() const;
  // The filter's recovery (particle_filter.hpp, ParticleFilterOptions): 0, 0 = off.
  double recovery_alpha_slow = 0.0;
  double recovery_alpha_fast = 0.0;
  bool speed_per_particle = false;  // "pace"
  double prediction_sample = 1.0;   // "lean": share of the particles the prediction moves
  // The relative state and actions, values linear in tile-coded features.
  bool relative_state = false;
  FollowReward reward = FollowReward::kEq31;
  double gamma = 0.0;  // the discount the variant learns with; 0: the learner's (--gamma overrides)

  // `base` with this variant's filter settings (the recovery).
  ParticleFilterOptions filter_options(ParticleFilterOptions base) const;

  // The named variants: the ablation chain, the side changes, "heuristic", "default".
  static std::vector<std::string> names();
  // std::invalid_argument for an unknown name.
  static FollowVariant named(const std::string& name);

  // "variant.*" manifest entries, and back; a manifest without them is the
  // dissertation's variant (tables trained before variants existed).
  // from_manifest throws std::invalid_argument naming a malformed key.
  std::map<std::string, std::string> to_manifest() const;
  static FollowVariant from_manifest(const std::map<std::string, std::string>& manifest);
};

// The name of the default variant.
const char* default_follow_variant();

}  // namespace foresight::follow
