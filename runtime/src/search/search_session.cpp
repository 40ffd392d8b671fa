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

constexpr const char* kSession = "SearchSession";

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw SessionError(kSession, field, what); }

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
        plan_state(o.selector, o.switch_to_greedy_after_s, o.selector_options, o.arrival_tolerance_m) {
    restart();
  }

  std::shared_ptr<const CompiledMap> owned;  // set by load()
  const CompiledMap* map;
  PersonHmm hmm;
  SearchSessionOptions options;  // as given, initial beliefs included (reset() starts from them again)
  double dt_s;
  int rotation_steps;
  detail::BeliefTracker tracker;
  detail::RobotPlanState plan_state;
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
    plan_state = detail::RobotPlanState(options.selector, options.switch_to_greedy_after_s, options.selector_options,
                                        options.arrival_tolerance_m);
    started = finished = false;
    step = 0;
    last_elapsed_s = 0.0;
    last = Decision();
  }

  // The last decision, ended: no route, the robot waits.
  Decision& finish(Point2 robot) {
    finished = true;
    last = plan_state.finished_decision(*map, robot, step);
    return last;
  }

  Decision decision(Point2 position, bool new_plan) const {
    return plan_state.decision(*map, position, new_plan, step);
  }
};

SearchSession::SearchSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
SearchSession::SearchSession(SearchSession&&) noexcept = default;
SearchSession& SearchSession::operator=(SearchSession&&) noexcept = default;
SearchSession::~SearchSession() = default;

SearchSession SearchSession::create(const CompiledMap& map, const SearchSessionOptions& options) {
  detail::check_search_map(map, kSession);
  return create(map, detail::build_search_hmm(map, kSession), options);
}

SearchSession SearchSession::create(const CompiledMap& map, PersonHmm hmm, const SearchSessionOptions& options) {
  detail::check_search_setup(map, hmm, options.arrival_tolerance_m, options.switch_to_greedy_after_s,
                             options.max_duration_s, kSession);
  const std::size_t n = map.node_count();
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
  s.plan_state.progress(*s.map, robot, steps, observation.rotated_last_step);
  bool new_plan = false;
  if (s.plan_state.needs_plan()) {
    const NodeId from = s.plan_state.plan_from(*s.map, robot);
    const double time_s = static_cast<double>(s.step) * s.dt_s;
    s.plan_state.start(*s.map, s.plan_state.select(*s.map, s.hmm, s.tracker.belief(), from, time_s, s.tracker.fine()),
                       s.rotation_steps, robot);
    new_plan = true;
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
