// The robot-side search API. The step logic is the episode loop's
// (search_episode.cpp) with the simulator replaced by the robot's reports;
// both use the pieces in search_executor.hpp.
#include "foresight/runtime/search/search_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/polyline.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "search/search_executor.hpp"

namespace foresight::search {
namespace {

using detail::PlanExecutor;

constexpr const char* kSession = "SearchSession";

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw SessionError(kSession, field, what); }

double distance_to_polyline(Point2 p, const std::vector<Point2>& points) {
  const double s = nearest_arc_length(points, cumulative_lengths(points), p);
  return distance_m(p, point_at(points, cumulative_lengths(points), s));
}

// Marks the route nodes the robot at `p` has reached: the next node when
// within `tolerance_m`, and every node before the route edge (up to the
// next stop, measured along the edges' paths) nearest to the robot when
// that edge is within `corridor_m`. Stops where a rotation becomes due.
void advance_route(PlanExecutor& executor, const CompiledMap& map, Point2 p, double tolerance_m, double corridor_m) {
  const std::vector<NodeId>& route = executor.plan().route;
  auto at = [&](std::size_t i) { return map.nodes[route[i].index()].position; };
  while (executor.action() == PlanExecutor::Action::kDrive) {
    const std::size_t r = executor.reached_index();
    const std::size_t stop = executor.stop_index();
    std::size_t nearest = r;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = r; j < stop; ++j) {
      const double d = distance_to_polyline(p, node_route_polyline(map, {route[j], route[j + 1]}, /*robot=*/true));
      if (d < best - 1e-12) {
        best = d;
        nearest = j;
      }
    }
    if ((nearest > r && best <= corridor_m) || distance_m(p, at(r + 1)) <= tolerance_m) {
      executor.arrive();
      continue;
    }
    break;
  }
}

void check_map(const CompiledMap& map) {
  const std::size_t n = map.node_count();
  if (n == 0) fail("map", "the map has no graph nodes");
  if (map.adjacency.size() != n) fail("map", "the map has no adjacency lists (load it with load_artifact)");
  const double dt = foresight::step_seconds(map.parameters);
  if (!(dt > 0.0) || !std::isfinite(dt)) fail("map", "the step time node_spacing_m / speed_mps is not positive");
}

// A belief to start from: `size` entries, finite, non-negative, positive sum.
void check_initial_belief(const Eigen::VectorXd& b, std::size_t size, const char* field, const char* owner,
                          const char* what) {
  const std::string name = std::string("options.") + field;
  if (static_cast<std::size_t>(b.size()) != size) {
    fail(name, "has " + std::to_string(b.size()) + " entries, " + owner + " " + std::to_string(size) + " " + what);
  }
  if (!b.allFinite() || (b.array() < 0.0).any() || !(b.sum() > 0.0)) {
    fail(name, "must be finite and non-negative with a positive sum");
  }
}

}  // namespace

struct SearchSession::State {
  State(const CompiledMap& m, PersonHmm h, const SearchSessionOptions& o)
      : map(&m),
        hmm(std::move(h)),
        options(o),
        dt_s(foresight::step_seconds(m.parameters)),
        rotation_steps(search::rotation_steps(m)),
        tracker(hmm),
        source(o.selector, o.switch_to_greedy_after_s, o.selector_options) {
    restart();
  }

  std::shared_ptr<const CompiledMap> owned;  // set by load()
  const CompiledMap* map;
  PersonHmm hmm;
  SearchSessionOptions options;  // as given, initial beliefs included (reset() starts from them again)
  double dt_s;
  int rotation_steps;
  detail::BeliefTracker tracker;
  detail::PlanSource source;
  PlanExecutor executor;
  bool have_plan = false;
  bool started = false;
  bool finished = false;
  std::int64_t step = 0;
  double last_elapsed_s = 0.0;
  Decision last;

  // The state before the first step.
  void restart() {
    if (options.initial_belief) {
      tracker = detail::BeliefTracker(*options.initial_belief / options.initial_belief->sum());
    } else if (options.initial_fine_belief) {
      tracker = detail::BeliefTracker(hmm, *options.initial_fine_belief / options.initial_fine_belief->sum());
    } else {
      tracker = detail::BeliefTracker(hmm);
    }
    source = detail::PlanSource(options.selector, options.switch_to_greedy_after_s, options.selector_options);
    executor = PlanExecutor();
    have_plan = started = finished = false;
    step = 0;
    last_elapsed_s = 0.0;
    last = Decision();
  }

  // The last decision, ended: no route, the robot waits.
  Decision& finish(Point2 robot) {
    finished = true;
    last = decision(robot, false);
    last.finished = true;
    last.kind = DecisionKind::kWait;
    last.route.clear();
    last.waypoints.clear();
    last.path.clear();
    last.stop = 0;
    return last;
  }

  NodeId last_reached() const { return have_plan ? executor.last_reached() : NodeId(); }

  Decision decision(Point2 robot, bool new_plan) const {
    Decision d;
    d.mode = SessionMode::kSearching;
    d.kind = DecisionKind::kWait;
    d.new_plan = new_plan;
    d.switched_to_greedy = source.switched_to_greedy();
    d.robot_node = detail::robot_node_at(*map, robot, last_reached());
    d.step = step;
    d.target_node = have_plan ? executor.goal() : NodeId();
    d.target_position = d.target_node.valid() ? map->nodes[d.target_node.index()].position : robot;
    if (!have_plan) return d;
    const PlanExecutor::Action action = executor.action();
    if (action == PlanExecutor::Action::kRotate) d.kind = DecisionKind::kObserve;
    if (action == PlanExecutor::Action::kDrive) d.kind = DecisionKind::kMove;
    const std::size_t next = executor.reached_index() + 1;
    const std::vector<NodeId>& route = executor.plan().route;
    if (next < route.size()) {
      d.route.assign(route.begin() + static_cast<std::ptrdiff_t>(next), route.end());
      d.waypoints = detail::route_positions(*map, executor.plan(), next, route.size() - 1);
    }
    if (action == PlanExecutor::Action::kDrive) {
      d.stop = executor.stop_index() - next;
      d.path = detail::route_path(*map, executor.plan(), executor.reached_index(), executor.stop_index(), robot).points;
    }
    return d;
  }
};

SearchSession::SearchSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
SearchSession::SearchSession(SearchSession&&) noexcept = default;
SearchSession& SearchSession::operator=(SearchSession&&) noexcept = default;
SearchSession::~SearchSession() = default;

SearchSession SearchSession::create(const CompiledMap& map, const SearchSessionOptions& options) {
  check_map(map);
  PersonHmm hmm = [&] {
    try {
      return PersonHmm::build(map, map.person);
    } catch (const std::invalid_argument& e) {
      fail("map.person", std::string("the person model does not fit the map: ") + e.what());
    }
  }();
  return create(map, std::move(hmm), options);
}

SearchSession SearchSession::create(const CompiledMap& map, PersonHmm hmm, const SearchSessionOptions& options) {
  check_map(map);
  const std::size_t n = map.node_count();
  if (hmm.node_count() != n) {
    fail("hmm", "the HMM has " + std::to_string(hmm.node_count()) + " nodes, the map " + std::to_string(n));
  }
  if (!(options.arrival_tolerance_m > 0.0) || !std::isfinite(options.arrival_tolerance_m)) {
    fail("options.arrival_tolerance_m", "must be positive and finite");
  }
  if (std::isnan(options.switch_to_greedy_after_s)) fail("options.switch_to_greedy_after_s", "is NaN");
  if (!(options.max_duration_s > 0.0)) fail("options.max_duration_s", "must be > 0");
  if (options.initial_belief && options.initial_fine_belief) {
    fail("options.initial_belief", "give initial_belief or initial_fine_belief, not both");
  }
  if (options.initial_belief) check_initial_belief(*options.initial_belief, n, "initial_belief", "the map", "nodes");
  if (options.initial_fine_belief) {
    check_initial_belief(*options.initial_fine_belief, hmm.fine_chain().state_count(), "initial_fine_belief", "the HMM",
                         "fine states");
  }
  return SearchSession(std::make_unique<State>(map, std::move(hmm), options));
}

SearchSession SearchSession::load(const std::string& artifact_path, const SearchSessionOptions& options) {
  auto map = std::make_shared<const CompiledMap>(load_artifact(artifact_path));
  SearchSession session = create(*map, options);
  session.state_->owned = std::move(map);
  return session;
}

void SearchSession::reset() { state_->restart(); }

Decision SearchSession::step(const Observation& observation) {
  State& s = *state_;
  if (s.finished) return s.last;
  check_observation(observation, *s.map, kSession, s.started ? std::optional<double>(s.last_elapsed_s) : std::nullopt);
  const RobotPose& pose = observation.pose;

  const auto now_step = static_cast<std::int64_t>(std::llround(observation.elapsed_s / s.dt_s));
  const std::int64_t steps = std::max<std::int64_t>(0, now_step - s.step);
  s.step = std::max(s.step, now_step);
  s.started = true;
  s.last_elapsed_s = observation.elapsed_s;
  const Point2 robot = pose.position();

  if (observation.person) {
    Decision& d = s.finish(robot);
    d.person_visible = true;
    d.person_position = observation.person;
    return d;
  }
  if (observation.elapsed_s >= s.options.max_duration_s) {
    s.finish(robot).reason = GiveUpReason::kTimeLimit;
    return s.last;
  }

  // The belief: Eq. 32 once per step that passed, Eq. 33 over the nodes in view.
  s.tracker.predict(s.hmm, steps);
  const sim::ViewMode mode = observation.rotated_last_step ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
  if (observation.observed_nodes) {
    s.tracker.observe_negative(s.hmm, *observation.observed_nodes, robot);
  } else {
    s.tracker.observe_negative(s.hmm, sim::nodes_in_view(pose, {}, *s.map, mode), robot);
  }

  // The plan: rotation and waiting steps done, route nodes reached.
  const double corridor_m = std::max(s.options.arrival_tolerance_m, s.map->parameters.graph.node_spacing_m);
  if (s.have_plan) {
    for (std::int64_t i = 0; i < steps; ++i) {
      const PlanExecutor::Action action = s.executor.action();
      if (action == PlanExecutor::Action::kDrive && s.executor.plan().drive_steps > 0) {
        s.executor.spend_drive_step();  // a plan for a few driving steps (one-step's time step)
        continue;
      }
      const bool spent = action == PlanExecutor::Action::kWait ||
                         (action == PlanExecutor::Action::kRotate && observation.rotated_last_step);
      if (!spent) break;
      s.executor.spend_step();
    }
    advance_route(s.executor, *s.map, robot, s.options.arrival_tolerance_m, corridor_m);
  }
  bool new_plan = false;
  if (!s.have_plan || s.executor.done()) {
    const NodeId from = detail::robot_node_at(*s.map, robot, s.last_reached());
    const double time_s = static_cast<double>(s.step) * s.dt_s;
    s.executor = PlanExecutor(s.source.select(*s.map, s.hmm, s.tracker.belief(), from, time_s, s.tracker.fine()),
                              s.rotation_steps);
    s.have_plan = true;
    new_plan = true;
    advance_route(s.executor, *s.map, robot, s.options.arrival_tolerance_m, corridor_m);
  }
  s.last = s.decision(robot, new_plan);
  return s.last;
}

const Belief& SearchSession::belief() const { return state_->tracker.belief(); }
const FineBelief* SearchSession::fine_belief() const { return state_->tracker.fine(); }
const Decision& SearchSession::last_decision() const { return state_->last; }
const CompiledMap& SearchSession::map() const { return *state_->map; }
const PersonHmm& SearchSession::hmm() const { return state_->hmm; }
SelectorKind SearchSession::kind() const { return state_->options.selector; }
const SearchSessionOptions& SearchSession::options() const { return state_->options; }
double SearchSession::step_seconds() const { return state_->dt_s; }
int SearchSession::rotation_steps() const { return state_->rotation_steps; }
bool SearchSession::finished() const { return state_->finished; }

RobotPose drive_toward(const RobotPose& pose, const Decision& decision, double distance_m) {
  RobotPose out = pose;
  if (decision.kind != DecisionKind::kMove || decision.path.size() < 2) return out;
  const std::vector<Point2> ahead(decision.path.begin() + 1, decision.path.end());
  detail::drive_along(out, ahead, ahead.size() - 1, distance_m);
  return out;
}

}  // namespace foresight::search
