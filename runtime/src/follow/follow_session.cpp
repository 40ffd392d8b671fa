// The robot-side following API. The step logic is the simulated episode's
// (follow_simulation.cpp) with the simulator replaced by the robot's
// reports; both use the tracker and executor of follow_executor.hpp.
#include "foresight/runtime/follow/follow_session.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "follow/follow_executor.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::follow {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("follow session: " + what); }

bool is_visits_table(const std::string& name) { return name.size() > 7 && name.rfind("#visits") == name.size() - 7; }

}  // namespace

struct FollowSession::State {
  State(const CompiledMap& m, QTableFile t, const FollowSessionOptions& o)
      : map(&m),
        tables(std::move(t)),
        options(o),
        space(m),
        variant(FollowVariant::from_manifest(tables.manifest)),
        dt_s(foresight::step_seconds(m.parameters)),
        rotation_steps(std::max(1, search::rotation_steps(m))) {}

  std::shared_ptr<const CompiledMap> owned;  // set by load()
  const CompiledMap* map;
  QTableFile tables;
  FollowSessionOptions options;
  FollowActionSpace space;
  FollowVariant variant;
  double dt_s;
  int rotation_steps;
  std::optional<LearnedFollowPolicy> policy;
  std::optional<detail::FollowTracker> tracker;
  std::optional<detail::FollowExecutor> executor;
  bool first_update = true;
  double last_elapsed_s = 0.0;
  std::int64_t step = 0;
  std::vector<NodeId> view;
  std::vector<sim::Disc> no_obstacles;
};

FollowSession::FollowSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
FollowSession::FollowSession(FollowSession&&) noexcept = default;
FollowSession& FollowSession::operator=(FollowSession&&) noexcept = default;
FollowSession::~FollowSession() = default;

FollowSession FollowSession::create(const CompiledMap& map, QTableFile tables, const FollowSessionOptions& options) {
  std::unique_ptr<State> state;
  try {
    state = std::make_unique<State>(map, std::move(tables), options);
    check_follow_graph_fingerprint(state->tables.manifest, map);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  const double dt = state->dt_s;
  if (!(dt > 0.0) || !std::isfinite(dt)) fail("the step time node_spacing_m / speed_mps is not positive");
  for (const NamedQTable& t : state->tables.tables) {
    if (is_visits_table(t.name)) continue;
    bool known = false;
    for (const Destination& d : map.destinations) known = known || d.name == t.name;
    if (!known) fail("Q-table '" + t.name + "' names no destination of the map");
    try {
      LearnedFollowPolicy check(state->space, t.table, state->variant, find_visits_table(state->tables, t.name));
      (void)check;
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  return FollowSession(std::move(state));
}

FollowSession FollowSession::load(const std::string& compiled_map_path, const std::string& q_tables_path,
                                  const FollowSessionOptions& options) {
  auto map = std::make_shared<const CompiledMap>(load_artifact(compiled_map_path));
  FollowSession session = create(*map, load_q_tables(q_tables_path), options);
  session.state_->owned = std::move(map);
  return session;
}

void FollowSession::start(const std::string& start_destination) {
  State& s = *state_;
  std::int32_t index = -1;
  for (std::size_t d = 0; d < s.map->destinations.size(); ++d)
    if (s.map->destinations[d].name == start_destination) index = static_cast<std::int32_t>(d);
  const QTable* table = s.tables.find(start_destination);
  if (index < 0 || table == nullptr) fail("no Q-table for start destination '" + start_destination + "'");
  s.policy.emplace(s.space, *table, s.variant, find_visits_table(s.tables, start_destination));
  s.tracker.emplace(*s.map, s.space, index, detail::follow_filter_rng(s.options.seed),
                    s.policy->filter_options(s.options.filter));
  s.executor.emplace(s.rotation_steps, s.policy->converts_waits_to_observations());
  s.first_update = true;
  s.last_elapsed_s = 0.0;
  s.step = 0;
}

bool FollowSession::started() const { return state_->tracker.has_value(); }

FollowDecision FollowSession::update(const FollowObservation& o) {
  State& s = *state_;
  if (!s.tracker) throw std::logic_error("follow session: update() before start()");
  if (!std::isfinite(o.pose.x_m) || !std::isfinite(o.pose.y_m) || !std::isfinite(o.pose.heading_rad))
    fail("update: the robot pose is not finite");
  if (!std::isfinite(o.elapsed_s) || o.elapsed_s < 0.0) fail("update: elapsed_s must be finite and >= 0");
  if (!s.first_update && o.elapsed_s < s.last_elapsed_s - 1e-9) fail("update: elapsed_s went backwards");

  // Where the robot stands on the graph (the last node while it is off the map).
  NodeId robot = s.map->node_at(o.pose.x_m, o.pose.y_m);
  if (!robot.valid()) robot = s.tracker->context().robot_node;
  if (!robot.valid())
    fail("robot pose (" + std::to_string(o.pose.x_m) + ", " + std::to_string(o.pose.y_m) +
         ") is not on the mapped free space");

  // One filter step per step that passed (at least one after the first update).
  int passed = 0;
  if (!s.first_update) {
    const auto now_step = static_cast<std::int64_t>(std::llround(o.elapsed_s / s.dt_s));
    passed = static_cast<int>(std::max<std::int64_t>(1, now_step - s.step));
    s.tracker->skip(passed - 1);
    s.step += passed;
  }
  if (!o.person && !o.observed_nodes) {
    s.view = sim::nodes_in_view(o.pose, s.no_obstacles, *s.map,
                                o.rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone);
  }
  s.tracker->observe(robot, o.pose.position(), o.person, o.observed_nodes ? *o.observed_nodes : s.view);
  for (int i = 0; i < passed; ++i) s.executor->spend();
  s.first_update = false;
  s.last_elapsed_s = o.elapsed_s;

  const FollowContext& c = s.tracker->context();
  if (s.executor->decision_due(c)) s.tracker->acted(s.executor->start(s.policy->decide(c), c));
  const FollowAction& action = s.executor->current();

  FollowDecision d;
  d.kind = action.kind;
  d.robot_node = c.robot_node;
  d.goal_node = action.kind == FollowActionKind::kMove ? action.target : c.robot_node;
  d.goal_position = s.map->nodes[d.goal_node.index()].position;
  if (action.kind == FollowActionKind::kMove) d.path = edge_polyline(*s.map, action.edge, c.robot_node);
  d.person_visible = c.person_visible;
  d.prediction = c.prediction;
  d.step = s.step;
  return d;
}

double FollowSession::step_seconds() const { return state_->dt_s; }
int FollowSession::rotation_steps() const { return state_->rotation_steps; }
const CompiledMap& FollowSession::map() const { return *state_->map; }
const FollowVariant& FollowSession::variant() const { return state_->variant; }
const FollowContext& FollowSession::context() const {
  if (!state_->tracker) throw std::logic_error("follow session: context() before start()");
  return state_->tracker->context();
}

const GraphParticleFilter& FollowSession::filter() const {
  if (!state_->tracker) throw std::logic_error("follow session: filter() before start()");
  return state_->tracker->filter();
}

}  // namespace foresight::follow
