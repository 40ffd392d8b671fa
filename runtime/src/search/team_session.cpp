// Several robots, one search: the per-robot plan bookkeeping is
// SearchSession's (detail::RobotPlanState), the belief is shared or not by
// the method, and the coordinated method discounts the others' plans before
// a robot selects (docs/team-search.md).
#include "foresight/runtime/search/team_session.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"
#include "search/search_executor.hpp"

namespace foresight::search {
namespace {

constexpr const char* kSession = "TeamSession";

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw SessionError(kSession, field, what); }

// The looks a plan still has ahead: its planned rotations after the last
// node reached (and the one under way), the goal when it rotates there.
PlannedLooks looks_ahead(const detail::PlanExecutor& executor) {
  PlannedLooks looks;
  const std::vector<NodeId>& route = executor.plan().route;
  const std::size_t first =
      executor.rotation_steps_left() > 0 ? executor.reached_index() : executor.reached_index() + 1;
  for (std::size_t i = first; i < route.size(); ++i) {
    if (executor.rotates_at(i)) looks.rotation_nodes.push_back(route[i]);
  }
  return looks;
}

}  // namespace

const char* to_string(TeamMethod method) {
  switch (method) {
    case TeamMethod::kCoordinated:
      return "coordinated";
    case TeamMethod::kShared:
      return "shared";
    case TeamMethod::kIndependent:
      return "independent";
  }
  return "?";
}

TeamMethod team_method_from_string(std::string_view name) {
  for (const TeamMethod m : all_team_methods()) {
    if (name == to_string(m)) return m;
  }
  throw std::invalid_argument("unknown team method '" + std::string(name) +
                              "' (expected coordinated, shared, independent)");
}

std::vector<TeamMethod> all_team_methods() {
  return {TeamMethod::kCoordinated, TeamMethod::kShared, TeamMethod::kIndependent};
}

Belief discount_planned_looks(const PersonHmm& hmm, const CompiledMap& map, const Belief& belief,
                              const std::vector<PlannedLooks>& plans) {
  Belief out = belief;
  for (const PlannedLooks& plan : plans) {
    for (const NodeId node : plan.rotation_nodes) {
      const NegativeObservationUpdate u =
          hmm.observe_negative(out, map.visible_nodes[node.index()], map.nodes[node.index()].position);
      out = u.belief;
    }
  }
  return out;
}

struct TeamSession::State {
  struct Robot {
    TeamRobotId id = 0;
    detail::RobotPlanState plan;
    std::optional<detail::BeliefTracker> own;  // independent only
    Decision last;
  };

  State(const CompiledMap& m, PersonHmm h, const TeamSessionOptions& o)
      : map(&m),
        hmm(std::move(h)),
        options(o),
        dt_s(foresight::step_seconds(m.parameters)),
        rotation_steps(search::rotation_steps(m)),
        shared(hmm) {
    for (int i = 0; i < o.robots; ++i) add();
  }

  const CompiledMap* map;
  PersonHmm hmm;
  TeamSessionOptions options;
  double dt_s;
  int rotation_steps;
  detail::BeliefTracker shared;  // unused by independent robots
  std::vector<Robot> team;
  std::vector<TeamRobotId> ids;
  TeamRobotId next_id = 0;
  bool started = false;
  bool finished = false;
  std::int64_t step = 0;
  double last_elapsed_s = 0.0;

  TeamRobotId add() {
    Robot r{next_id++,
            detail::RobotPlanState(options.selector, options.switch_to_greedy_after_s, options.selector_options,
                                   options.arrival_tolerance_m),
            std::nullopt, Decision()};
    if (options.method == TeamMethod::kIndependent) r.own.emplace(hmm);
    team.push_back(std::move(r));
    ids.push_back(team.back().id);
    return team.back().id;
  }

  std::size_t index_of(TeamRobotId id) const {
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end()) fail("robot", "no robot " + std::to_string(id) + " in the team");
    return static_cast<std::size_t>(it - ids.begin());
  }

  detail::BeliefTracker& tracker(Robot& r) { return r.own ? *r.own : shared; }
  const Belief& belief_of(const Robot& r) const { return r.own ? r.own->belief() : shared.belief(); }

  // What robot `chooser` plans on: its belief, and under coordination the
  // shared one after the other robots' planned looks.
  Belief planning_belief(std::size_t chooser) const {
    if (options.method != TeamMethod::kCoordinated) return belief_of(team[chooser]);
    std::vector<PlannedLooks> plans;
    for (std::size_t j = 0; j < team.size(); ++j) {
      if (j != chooser && team[j].plan.has_plan()) plans.push_back(looks_ahead(team[j].plan.executor()));
    }
    return discount_planned_looks(hmm, *map, shared.belief(), plans);
  }

  std::vector<Decision> finish_all(const std::vector<Observation>& observations, GiveUpReason reason,
                                   std::optional<Point2> person) {
    finished = true;
    std::vector<Decision> out;
    for (std::size_t i = 0; i < team.size(); ++i) {
      Decision d = team[i].plan.finished_decision(*map, observations[i].pose.position(), step);
      d.reason = reason;
      d.person_visible = observations[i].person.has_value();
      d.person_position = person;
      team[i].last = d;
      out.push_back(std::move(d));
    }
    return out;
  }
};

TeamSession::TeamSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
TeamSession::TeamSession(TeamSession&&) noexcept = default;
TeamSession& TeamSession::operator=(TeamSession&&) noexcept = default;
TeamSession::~TeamSession() = default;

TeamSession TeamSession::create(const CompiledMap& map, const TeamSessionOptions& options) {
  detail::check_search_map(map, kSession);
  return create(map, detail::build_search_hmm(map, kSession), options);
}

TeamSession TeamSession::create(const CompiledMap& map, PersonHmm hmm, const TeamSessionOptions& options) {
  detail::check_search_setup(map, hmm, options.arrival_tolerance_m, options.switch_to_greedy_after_s,
                             options.max_duration_s, kSession);
  if (options.robots < 0) fail("options.robots", std::to_string(options.robots) + " must be >= 0");
  if (map.visible_nodes.size() != map.node_count()) fail("map", "the map has no visibility sets");
  return TeamSession(std::make_unique<State>(map, std::move(hmm), options));
}

TeamRobotId TeamSession::add_robot() { return state_->add(); }

void TeamSession::remove_robot(TeamRobotId id) {
  State& s = *state_;
  const std::size_t i = s.index_of(id);
  s.team.erase(s.team.begin() + static_cast<std::ptrdiff_t>(i));
  s.ids.erase(s.ids.begin() + static_cast<std::ptrdiff_t>(i));
}

const std::vector<TeamRobotId>& TeamSession::robots() const { return state_->ids; }

std::vector<Decision> TeamSession::step(const std::vector<Observation>& observations) {
  State& s = *state_;
  if (observations.size() != s.team.size()) {
    fail("observations",
         std::to_string(observations.size()) + " given, the team has " + std::to_string(s.team.size()) + " robots");
  }
  if (s.finished) {
    std::vector<Decision> out;
    for (const State::Robot& r : s.team) out.push_back(r.last);
    return out;
  }
  std::optional<std::int64_t> now_step;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const std::string who = std::string(kSession) + " robot " + std::to_string(s.ids[i]);
    check_observation(observations[i], *s.map, who, s.started ? std::optional<double>(s.last_elapsed_s) : std::nullopt);
    const auto k = static_cast<std::int64_t>(std::llround(observations[i].elapsed_s / s.dt_s));
    if (now_step && *now_step != k) {
      fail("observations[" + std::to_string(i) + "].elapsed_s",
           std::to_string(observations[i].elapsed_s) + " s is another step than observations[0]'s");
    }
    now_step = k;
  }
  const std::int64_t steps = now_step ? std::max<std::int64_t>(0, *now_step - s.step) : 1;
  s.step = now_step ? std::max(s.step, *now_step) : s.step + 1;
  s.started = true;
  if (!observations.empty()) s.last_elapsed_s = observations.front().elapsed_s;

  for (const Observation& o : observations) {
    if (o.person) return s.finish_all(observations, GiveUpReason::kNone, o.person);
  }
  if (!observations.empty() && observations.front().elapsed_s >= s.options.max_duration_s) {
    return s.finish_all(observations, GiveUpReason::kTimeLimit, std::nullopt);
  }

  // The beliefs: Eq. 32 once per step that passed, Eq. 33 for every robot's view.
  if (s.options.method != TeamMethod::kIndependent) s.shared.predict(s.hmm, steps);
  for (State::Robot& r : s.team) {
    if (r.own) r.own->predict(s.hmm, steps);
  }
  for (std::size_t i = 0; i < s.team.size(); ++i) {
    const Observation& o = observations[i];
    const Point2 p = o.pose.position();
    const sim::ViewMode mode = o.rotated_last_step ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
    s.tracker(s.team[i]).observe_negative(
        s.hmm, o.observed_nodes ? *o.observed_nodes : sim::nodes_in_view(o.pose, {}, *s.map, mode), p);
  }

  // The plans: progress for everyone, then the robots that need one select
  // in team order (each seeing the plans chosen before it).
  std::vector<bool> new_plan(s.team.size(), false);
  for (std::size_t i = 0; i < s.team.size(); ++i) {
    s.team[i].plan.progress(*s.map, observations[i].pose.position(), steps, observations[i].rotated_last_step);
  }
  const double time_s = static_cast<double>(s.step) * s.dt_s;
  for (std::size_t i = 0; i < s.team.size(); ++i) {
    State::Robot& r = s.team[i];
    if (!r.plan.needs_plan()) continue;
    const Point2 p = observations[i].pose.position();
    const Belief belief = s.planning_belief(i);
    r.plan.start(*s.map, r.plan.select(*s.map, s.hmm, belief, r.plan.plan_from(*s.map, p), time_s), s.rotation_steps,
                 p);
    new_plan[i] = true;
  }
  std::vector<Decision> out;
  out.reserve(s.team.size());
  for (std::size_t i = 0; i < s.team.size(); ++i) {
    s.team[i].last = s.team[i].plan.decision(*s.map, observations[i].pose.position(), new_plan[i], s.step);
    out.push_back(s.team[i].last);
  }
  return out;
}

const Belief& TeamSession::belief() const {
  const State& s = *state_;
  if (s.options.method == TeamMethod::kIndependent && !s.team.empty()) return s.belief_of(s.team.front());
  return s.shared.belief();
}
const Belief& TeamSession::belief(TeamRobotId id) const {
  return state_->belief_of(state_->team[state_->index_of(id)]);
}
const Decision& TeamSession::last_decision(TeamRobotId id) const { return state_->team[state_->index_of(id)].last; }
TeamMethod TeamSession::method() const { return state_->options.method; }
const TeamSessionOptions& TeamSession::options() const { return state_->options; }
const CompiledMap& TeamSession::map() const { return *state_->map; }
const PersonHmm& TeamSession::hmm() const { return state_->hmm; }
double TeamSession::step_seconds() const { return state_->dt_s; }
bool TeamSession::finished() const { return state_->finished; }

}  // namespace foresight::search
