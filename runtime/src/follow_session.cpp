#include "foresight/runtime/follow/follow_session.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "foresight/runtime/artifact.hpp"
#include "foresight/runtime/follow/follow_context.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight {

struct FollowSession::State {
  State(CompiledMap m, QTableFile t, const FollowSessionOptions& o)
      : map(std::move(m)), tables(std::move(t)), options(o), space(map) {}

  CompiledMap map;
  QTableFile tables;
  FollowSessionOptions options;
  FollowActionSpace space;
  std::optional<GraphParticleFilter> filter;
  std::optional<LearnedFollowPolicy> policy;
  FollowContext context;
  bool first_step = true;
  int rotation_steps_left = 0;  // of the observation in progress (as the simulation runs it)
  std::vector<NodeId> view;
  std::vector<sim::Disc> no_obstacles;
};

FollowSession FollowSession::load(const std::string& compiled_map_path, const std::string& q_tables_path,
                                  const FollowSessionOptions& options) {
  return FollowSession(load_artifact(compiled_map_path), load_q_tables(q_tables_path), options);
}

FollowSession::FollowSession(CompiledMap map, QTableFile tables, const FollowSessionOptions& options)
    : state_(std::make_unique<State>(std::move(map), std::move(tables), options)) {
  try {
    check_follow_graph_fingerprint(state_->tables.manifest, state_->map);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("follow session: ") + e.what());
  }
  for (const NamedQTable& t : state_->tables.tables) {
    bool known = false;
    for (const Destination& d : state_->map.destinations) known = known || d.name == t.name;
    if (!known) throw std::invalid_argument("follow session: Q-table '" + t.name + "' names no destination of the map");
    LearnedFollowPolicy check(state_->space, t.table);  // throws when the layout does not match
    (void)check;
  }
}

FollowSession::FollowSession(FollowSession&&) noexcept = default;
FollowSession& FollowSession::operator=(FollowSession&&) noexcept = default;
FollowSession::~FollowSession() = default;

void FollowSession::start(const std::string& start_destination) {
  State& s = *state_;
  std::int32_t index = -1;
  for (std::size_t d = 0; d < s.map.destinations.size(); ++d)
    if (s.map.destinations[d].name == start_destination) index = static_cast<std::int32_t>(d);
  const QTable* table = s.tables.find(start_destination);
  if (index < 0 || table == nullptr)
    throw std::invalid_argument("follow session: no Q-table for start destination '" + start_destination + "'");
  s.filter = GraphParticleFilter::create(s.map, index, sim::Rng(s.options.seed), s.options.filter);
  s.policy.emplace(s.space, *table);
  s.context = FollowContext{};
  s.context.last_seen_node = s.map.destinations[static_cast<std::size_t>(index)].node;
  s.first_step = true;
  s.rotation_steps_left = 0;
}

bool FollowSession::started() const { return state_->filter.has_value(); }

FollowDecision FollowSession::step(const sim::RobotPose& robot, const std::optional<Point2>& person, bool rotating) {
  State& s = *state_;
  if (!s.filter) throw std::logic_error("follow session: step() before start()");
  const NodeId here = s.map.node_at(robot.x_m, robot.y_m);
  if (here.valid()) {
    s.context.robot_node = here;
  } else if (!s.context.robot_node.valid()) {
    throw std::invalid_argument("follow session: robot pose (" + std::to_string(robot.x_m) + ", " +
                                std::to_string(robot.y_m) + ") is not on the mapped free space");
  }
  s.context.robot_position = robot.position();
  if (!s.first_step) {
    s.filter->predict();
    ++s.context.step;
  }
  s.first_step = false;
  s.context.person_visible = person.has_value();
  s.context.person_node = NodeId();
  if (person) {
    s.context.person_node = s.map.node_at(person->x_m, person->y_m);
    if (s.context.person_node.valid()) s.context.last_seen_node = s.context.person_node;
    s.filter->update_detection(*person);
  } else {
    s.view = sim::nodes_in_view(robot, s.no_obstacles, s.map,
                                rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone);
    s.filter->update_no_detection(s.view, robot.position());
  }
  s.context.prediction = s.filter->predict_ahead();
  FollowAction action;
  if (s.rotation_steps_left > 0 && !s.context.person_visible) {
    --s.rotation_steps_left;  // the rotation goes on until done or the person is seen
    action = FollowAction::observe();
  } else {
    s.rotation_steps_left = 0;
    action = effective_action(s.policy->decide(s.context), s.context.previous, s.context.person_visible);
    if (action.kind == FollowActionKind::kObserve) s.rotation_steps_left = std::max(0, rotation_steps() - 1);
  }
  s.context.previous = action;

  FollowDecision d;
  d.kind = action.kind;
  d.robot_node = s.context.robot_node;
  d.goal_node = action.kind == FollowActionKind::kMove ? action.target : s.context.robot_node;
  d.goal_position = s.map.nodes[d.goal_node.index()].position;
  d.person_visible = s.context.person_visible;
  d.prediction = s.context.prediction;
  return d;
}

double FollowSession::step_seconds() const { return foresight::step_seconds(state_->map.parameters); }
int FollowSession::rotation_steps() const { return search::rotation_steps(state_->map); }
const CompiledMap& FollowSession::map() const { return state_->map; }
const GraphParticleFilter& FollowSession::filter() const {
  if (!state_->filter) throw std::logic_error("follow session: filter() before start()");
  return *state_->filter;
}

}  // namespace foresight
