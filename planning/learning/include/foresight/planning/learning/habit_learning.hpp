#pragma once
// Learning a person model from recorded walks (docs/habits.md): where people
// dwell (destinations), how often they walk from one to another
// (transitions), the routes they take (typical paths, map-matched onto the
// compiled graph) and how fast they walk and how long they wait.
//
// Method (every parameter in HabitOptions):
// 1. Tracks are cut where samples are more than `max_gap_s` apart.
// 2. Candidate places: the first and last sample of every track, and every
//    stay point (Li et al. 2008): a maximal run of samples within
//    `stay_radius_m` of the run's first sample lasting >= `min_dwell_s`
//    (the run's mean position). A track's first sample within
//    `censor_window_s` of its file's first sample, or its last within that
//    of the file's last, is censored (the recording cut the walk there) and
//    is no candidate.
// 3. Destinations: DBSCAN over the candidates (Ester et al. 1996), radius
//    `cluster_radius_m`, at least max(`min_cluster_count`, `core_share` of
//    the candidates) in a core point's neighbourhood; the core points' connected components come from
//    Boost.Graph. Clusters holding less than `min_cluster_share` of the
//    clustered candidates are dropped (a few people stopping mid-room to
//    let others pass are not a destination). Each cluster's mean is snapped to the nearest cell where the
//    person's disc is free and which reaches the graph. Named goal_1, goal_2,
//    ... by decreasing candidate count.
// 4. Visits: a sample within `visit_radius_m` of a destination is at it. A
//    run of samples at one destination is a visit when it starts or ends the
//    track or holds a stay point (walking past a destination on the way to
//    another is not a visit). A track's walks join its consecutive visits
//    to different destinations.
// 5. Transitions: counted walks with add-one smoothing,
//    P(b | a) = (C(a, b) + 1) / (sum_b' C(a, b') + D - 1), b != a; or
//    (kLeaveOneOut) with the pseudo-count that predicts the counted walks
//    best when each is left out (leave_one_out_alpha): few or changing
//    walks pull toward uniform, many consistent ones away from it.
//    kBalanced scales the smoothed matrix by Sinkhorn-Knopp to a doubly
//    stochastic one (every column also sums to 1): its stationary
//    distribution, the search's prior of where the person is, becomes
//    uniform, while the cross-ratios of where people go next stay the
//    counted ones. kCounted keeps the smoothed matrix. kAuto (the default)
//    picks between them on the walks themselves (PriorCheck): blocked
//    cross-validation by time of the counted prior against a uniform one.
//    On THÖR the counted prior misled searches out of sample, on stable
//    habits it is worth much (docs/habits.md).
// 6. Typical paths: each walk's samples are map-matched onto graph nodes,
//    with the cell -> node table (nearest node, the default) or with HMM map
//    matching (Newson & Krumm 2009; states = nodes
//    within `match_candidate_radius_m`, Gaussian emission `match_sigma_m`,
//    exponential transition on |sample step - graph distance| with scale
//    `match_beta_m`, Viterbi); repeated nodes collapse, gaps between non-adjacent nodes are
//    joined by the person's shortest walk, loops are cut. Walks of one pair whose node sequences overlap by
//    >= `same_route_overlap` (a node counts as shared when it is on the other
//    route or one human-passable edge from it) are one route; the
//    `max_paths_per_pair` most-walked routes with a share >= `min_path_share`
//    are kept, weighted by their walk counts.
// 7. Timing: walking speed per walk (length / duration), the
//    [speed_quantiles] range; waits are the times between arriving at and
//    leaving a destination inside one track (at least min_dwell_s; a shorter
//    visit is passing by), the [wait_quantiles] range,
//    when at least `min_waits` were seen (else the caller's default stays).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/learning/destination_clusters.hpp"
#include "foresight/planning/learning/gaussian_mixture.hpp"
#include "foresight/planning/learning/view_edge.hpp"
#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

// How transitions are smoothed (step 5).
enum class Smoothing { kAddOne, kLeaveOneOut };

// Whether the smoothed transitions are balanced to a uniform prior (step 5).
enum class TransitionForm { kAuto, kBalanced, kCounted };

// How a walk's samples become graph nodes (step 6).
enum class MapMatching { kNearest, kViterbi };

struct HabitOptions {
  double max_gap_s = 5.0;
  // Track ends this close to their file's first or last sample are censored.
  double censor_window_s = 1.0;
  double stay_radius_m = 0.5;
  double min_dwell_s = 2.0;
  double cluster_radius_m = 1.0;
  int min_cluster_count = 3;
  // A core point's neighbourhood holds at least max(min_cluster_count,
  // ceil(core_share * candidates)) candidates (step 3).
  // 0.02: the smallest share at which every cell of the calibration on
  // simulated walks with track loss holds (scripts/calibrate-habit-clusters.sh).
  double core_share = 0.02;
  // kGaussianMixture: DBSCAN's clusters split by a mixture chosen by BIC,
  // and a destination needs min_cluster_share of all N candidates within
  // visit_radius_m, plus share_margin_sd binomial standard deviations
  // (sqrt(share (1 - share) N): in a short recording 2 % is a few
  // candidates, which tracker noise gathers anywhere). kDbscan: the
  // clusters as they are, each holding min_cluster_share of the clustered
  // candidates (the method as first written).
  Clustering clustering = Clustering::kGaussianMixture;
  GaussianMixtureOptions mixture;
  double min_cluster_share = 0.02;
  double share_margin_sd = 2.0;
  // Track ends where the person walked out of (or into) the recorded area
  // are no candidates (view_edge.hpp); false keeps them (the ablation).
  bool edge_censor = true;
  ViewEdgeOptions view_edge;
  double visit_radius_m = 1.0;
  // Nearest by default: on the round-trip test (tests/tools/learn_habits_cli_test.cpp)
  // both recover every typical path and nearest lies closer to them (docs/habits.md).
  MapMatching map_matching = MapMatching::kNearest;
  Smoothing smoothing = Smoothing::kAddOne;
  // kAuto: counted when the counted prior predicts held-out walks' ends
  // better than a uniform one (PriorCheck), else balanced.
  TransitionForm transitions = TransitionForm::kAuto;
  int prior_check_blocks = 5;             // blocks of the walks by start time
  double prior_check_guard_s = 5.0;       // walks this close to a held-out block are not learned from (groups)
  double match_sigma_m = 0.75;            // Viterbi emission sigma (about half a node spacing)
  double match_beta_m = 1.0;              // Viterbi transition scale
  double match_candidate_radius_m = 2.0;  // Viterbi candidate nodes around a sample
  double same_route_overlap = 0.7;
  int max_paths_per_pair = 3;
  double min_path_share = 0.1;
  double speed_quantile_low = 0.1, speed_quantile_high = 0.9;
  double wait_quantile_low = 0.1, wait_quantile_high = 0.9;
  int min_waits = 3;
  // Held-out prediction: walks sorted by start time, the first share trains.
  double train_fraction = 0.7;
};

struct LearnedDestination {
  std::string name;
  Point2 position;      // snapped to a free cell
  Point2 cluster_mean;  // before snapping
  int candidates = 0;   // track ends and stay points in the cluster
};

// One walk between two learned destinations.
struct LearnedWalk {
  std::size_t track = 0;  // index into the recording's tracks
  std::int32_t from = -1, to = -1;
  double start_s = 0.0, end_s = 0.0;
  double length_m = 0.0;
  std::vector<NodeId> nodes;  // map-matched, simple, from `from`'s node to `to`'s
};

struct LearnedPath {
  std::int32_t from = -1, to = -1;
  int walks = 0;       // walks that took this route
  double share = 0.0;  // of the pair's walks
  std::vector<NodeId> nodes;
  std::vector<Point2> points;  // the route's walkable polyline (edge paths)
};

// Mean log-likelihood of the next destination over the held-out walks.
struct PredictionScore {
  int train_walks = 0, test_walks = 0;
  double learned = 0.0;  // transitions learned from the training walks
  double uniform = 0.0;  // log 1 / (D - 1)
  // Against a hand-written model (ReferenceHabits): the held-out walks whose
  // two ends lie within visit_radius_m of two different reference
  // destinations, scored by both models.
  int reference_walks = 0;
  double reference = 0.0;
  double learned_on_reference_walks = 0.0;
};

// TransitionForm::kAuto's evidence. The walks are cut into `blocks` equal
// spans of start time; each block's walks are scored by the stationary
// distribution pi of the smoothed transitions counted from the other walks
// (less those starting within prior_check_guard_s of the block): the mean
// of log pi(to) over every scored walk, against log 1/D. The counted prior
// is kept when it scores higher; with fewer than two walks per block, or
// fewer than two blocks with walks, the check is not made and the
// transitions are balanced (a prior from so little is not to be trusted).
struct PriorCheck {
  bool made = false;
  int blocks = 0;
  int scored_walks = 0;
  double counted = 0.0;  // mean log pi(to)
  double uniform = 0.0;  // log 1 / D
  TransitionForm chosen = TransitionForm::kBalanced;
};

// A hand-written person model to compare the learned one with.
struct ReferenceHabits {
  std::vector<Point2> destinations;
  std::vector<std::vector<double>> transition;  // rows sum to 1
};

struct LearnedHabits {
  std::vector<LearnedDestination> destinations;
  std::vector<std::vector<double>> transition;          // D x D, rows sum to 1 (diagonal 0): what the scenario gets
  std::vector<std::vector<double>> transition_counted;  // the smoothed counts before balancing
  std::vector<std::vector<int>> walk_counts;            // D x D
  double smoothing_alpha = 1.0;                         // the pseudo-count used
  std::vector<LearnedPath> paths;
  std::vector<LearnedWalk> walks;
  std::optional<std::pair<double, double>> speed_mps;  // none without a walk
  std::optional<std::pair<double, double>> wait_s;     // none with fewer than min_waits waits
  int waits_seen = 0;
  int tracks = 0;                    // after cutting at gaps
  int candidates = 0;                // candidate places
  int censored_track_ends = 0;       // track starts and ends cut by the recording (no candidates)
  int edge_censored_track_ends = 0;  // starts and ends at the edge of the recorded area (no candidates)
  int walking_track_ends = 0;        // of the ends not cut by the recording: walking (view_edge.hpp's first rule)
  int dbscan_clusters = 0;           // before the mixtures split them
  int core_count = 0;                // DBSCAN's core count used: max(min_cluster_count, ceil(core_share * candidates))
  int unmatched_walks = 0;           // walks that could not be mapped onto the graph
  PredictionScore prediction;
  PriorCheck prior_check;                           // how kAuto chose (made = false otherwise)
  TransitionForm form = TransitionForm::kBalanced;  // what `transition` is: kBalanced or kCounted
};

// Throws std::invalid_argument naming a bad option. A recording with no
// destination found gives an empty result (no destinations), not an error.
LearnedHabits learn_habits(const CompiledMap& map, const WalkRecording& recording, const HabitOptions& options = {},
                           const ReferenceHabits* reference = nullptr);

// Mean held-out log-likelihood of `transition` on walks given by
// destination index pairs (entries with from/to < 0 are skipped; a zero
// probability is floored at 1e-9).
double mean_log_likelihood(const std::vector<std::vector<double>>& transition,
                           const std::vector<std::pair<std::int32_t, std::int32_t>>& walks);

// Smoothed transitions from walk counts: P(b | a) = (C(a, b) + alpha) /
// (sum_b' C(a, b') + alpha (D - 1)); alpha = 1 is add-one (the rule above).
std::vector<std::vector<double>> smoothed_transitions(const std::vector<std::vector<int>>& counts, double alpha = 1.0);

// The pseudo-count of kLeaveOneOut: the alpha of kSmoothingGrid whose
// leave-one-out log-likelihood of the counted walks is highest (closed form
// for a Dirichlet-multinomial: each walk a -> b scored by
// (C(a, b) - 1 + alpha) / (N(a) - 1 + alpha (D - 1))); ties and rows with a
// single walk go to the larger alpha. 1 with fewer than two destinations.
double leave_one_out_alpha(const std::vector<std::vector<int>>& counts);
inline constexpr double kSmoothingGrid[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0};

// Sinkhorn-Knopp: rows and columns of `p` (square, zero diagonal) scaled
// alternately until every row and column sums to 1 within 1e-12 (at most
// 10000 sweeps; rows are normalised last, so they sum to 1 exactly). The
// result's stationary distribution is uniform, and its cross-ratios
// p_ab p_ce / (p_ae p_cb) are p's. Converges when every off-diagonal entry
// is > 0, as in smoothed_transitions' output; with zeros it may stop at the
// sweep limit, still row-stochastic.
// Throws std::invalid_argument for a non-square matrix or a row without
// positive off-diagonal entries.
std::vector<std::vector<double>> balanced_transitions(std::vector<std::vector<double>> p);

}  // namespace foresight
