#pragma once
// Choosing where to search next (dissertation 6.4). One interface, four
// implementations: `limited` (HMM-based simulations, Eq. 34-35, Algorithm 2),
// `full` (Eq. 36-39: observations along the path, repetition factor alpha,
// intermediate 360° observations at intersections with c = 2), and the
// baselines `greedy` (nearest unvisited destination, then start over) and
// `one-step` (one step toward the most likely node, Goldhoorn et al. 2017).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/pomcp_planner.hpp"
#include "foresight/runtime/search/selector_tables.hpp"

namespace foresight::search {

// kPomcp: the POMCP baseline (pomcp_planner.hpp), not among the four default methods.
enum class SelectorKind { kGreedy, kOneStep, kLimited, kFull, kPomcp };

const char* to_string(SelectorKind kind);  // "greedy", "one-step", "limited", "full", "pomcp"
// Parses those names; throws std::invalid_argument naming the bad one.
SelectorKind selector_from_string(std::string_view name);

// What the robot does next: drive `route` (robot-passable edges, without
// re-planning midway, 6.4.2), doing a full rotation at each node listed in
// `rotate_at` when it gets there (the full version's intermediate
// observations) and at the goal if `rotate_at_goal`.
struct SearchPlan {
  std::vector<NodeId> route;      // robot's current node first, goal last; size 1 = stay
  std::vector<NodeId> rotate_at;  // intermediate route nodes with a 360° observation
  bool rotate_at_goal = true;
  double score = 0.0;  // the selector's l_k of the goal (0 for baselines)
  // > 0: select again after this many driving steps, wherever the robot is
  // (one-step's "for one time step"); 0: drive to the goal.
  int drive_steps = 0;

  NodeId goal() const { return route.empty() ? NodeId() : route.back(); }
};

struct SearchContext {
  const CompiledMap& map;
  const PersonHmm& hmm;
  const Belief& belief;  // current, after this step's negative observation
  NodeId robot_node;
  double time_s = 0.0;  // since the search started
  // A search that tracks the finer chain (hmm.fine_chain(), docs/assist.md,
  // H2-legs): its belief over fine states, of which `belief` is the lumping.
  // The selectors then predict the fine belief and score its lumpings.
  const FineBelief* fine_belief = nullptr;
};

// Where one-step-to-estimation steers (docs/finding.md, "Readings of
// one-step"). 6.5.1: "infer the currently most likely location of the user
// and move the robot toward that location for one time step"; 6.3 defines the
// most likely location as "the node with the highest probability".
enum class OneStepTarget : std::uint8_t {
  kNode = 0,             // the node with the highest probability (6.3; the default)
  kNeighbourhood = 1,    // the node whose belief plus its human-graph neighbours' is highest
  kOffDestinations = 2,  // the most likely node that is not a destination (where the person waits)
};
const char* to_string(OneStepTarget target);

// How far one-step drives toward its target before it selects again.
enum class OneStepMove : std::uint8_t {
  kTimeStep = 0,  // one time step, speed x dt along the route (6.5.1: "for one time step")
  kEdge = 1,      // to the next graph node on the route (stopping there)
};
const char* to_string(OneStepMove move);
// "time-step", "edge"; throws std::invalid_argument otherwise.
OneStepMove one_step_move_from_string(const std::string& name);
// "node", "neighbourhood", "off-destinations"; throws std::invalid_argument otherwise.
OneStepTarget one_step_target_from_string(const std::string& name);

struct SelectorOptions {
  double rotation_gain_c = 2.0;  // Eq. 39's c (full version)
  OneStepTarget one_step_target = OneStepTarget::kNode;
  OneStepMove one_step_move = OneStepMove::kTimeStep;
  PomcpOptions pomcp;
  // Optional: `limited` and `full`'s tables, built once for the map and
  // model the selectors run on (selector_tables.hpp); without them each
  // selector builds its own on its first decision. Same decisions either way.
  std::shared_ptr<const SelectorTables> tables;
};

class SearchSelector {
 public:
  virtual ~SearchSelector() = default;
  virtual SelectorKind kind() const = 0;
  // Not const: greedy remembers visited destinations. One selector per episode.
  virtual SearchPlan select(const SearchContext& context) = 0;
};

std::unique_ptr<SearchSelector> make_selector(SelectorKind kind, const SelectorOptions& options = {});

// Robot steps to drive `distance_m` (one step = robot.speed_mps * step_seconds,
// i.e. one node spacing): ceil, at least 1 for a positive distance.
int robot_steps_for(const CompiledMap& map, double distance_m);

// ---------------------------------------------------------------------------
// The clock and the scoring behind `limited` and `full`, exposed for the
// episode loop, tests and pictures (render --belief colours nodes by l_k).
// The interpretations: docs/finding.md, "Selector specification".

// Steps of one 360° observation: ceil(robot.rotate_s / dt), dt = step_seconds;
// 0 when rotate_s is 0.
int rotation_steps(const CompiledMap& map);

// Step index at which the robot reaches each node of `route` (element 0 is 0):
// robot_steps_for(cumulative route length), driving without stops.
std::vector<int> route_arrival_steps(const CompiledMap& map, const std::vector<NodeId>& route);

// Eq. 37-38, the repetition reduction factor of one path: the number of nodes
// observed for the first time divided by the number of observations counted
// with repetitions, over the intermediate steps' observed sets Q (one vector
// per step; a node listed twice in one set counts twice). 1 when nothing is
// observed (no repetitions).
double repetition_factor(const std::vector<std::vector<NodeId>>& observed_per_step);

// How `limited` or `full` scores one node k as the next search location.
struct CandidateScore {
  NodeId node;
  bool candidate = false;         // robot-reachable and not the robot's own node
  double distance_m = 0.0;        // robot distance n_r -> k (+inf when unreachable)
  int drive_steps = 0;            // J: steps to drive there
  int arrival_step = 0;           // time index of the goal term: J, plus rotation delays (full)
  double goal_term = 0.0;         // Σ_{i∈O_k} Bel_{t+arrival}(i)   (Eq. 34 / first term of Eq. 36)
  double path_term = 0.0;         // α/(J-1) Σ_δ Σ_{i∈Q} Bel_{t+δ}(i)  (full only; 0 when J = 1)
  double alpha = 1.0;             // Eq. 37 (full only)
  double score = 0.0;             // l_k = goal_term + path_term
  std::vector<NodeId> route;      // full: robot_route(n_r, k); limited: left empty
  std::vector<NodeId> rotate_at;  // full: intermediate nodes where Eq. 39 chose a rotation
};

// l_k for every node (result[k].node == k; non-candidates have score 0).
// `kind` must be kLimited or kFull (std::invalid_argument otherwise).
std::vector<CandidateScore> score_candidates(const SearchContext& context, SelectorKind kind,
                                             const SelectorOptions& options = {});

}  // namespace foresight::search
