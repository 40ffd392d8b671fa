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
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::follow {
namespace {

constexpr const char* kSession = "FollowSession";

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw SessionError(kSession, field, what); }

// The node a hypothesis stands at; invalid for indices out of range.
NodeId hypothesis_node(const CompiledMap& map, const LegHypothesis& h) {
  if (h.path >= 0) {
    if (static_cast<std::size_t>(h.path) >= map.person.paths.size()) return NodeId();
    const std::vector<NodeId>& nodes = map.person.paths[static_cast<std::size_t>(h.path)].nodes;
    return h.path_index >= 0 && static_cast<std::size_t>(h.path_index) < nodes.size()
               ? nodes[static_cast<std::size_t>(h.path_index)]
               : NodeId();
  }
  return h.destination >= 0 && static_cast<std::size_t>(h.destination) < map.destinations.size()
             ? map.destinations[static_cast<std::size_t>(h.destination)].node
             : NodeId();
}

bool is_visits_table(const std::string& name) { return name.size() > 7 && name.rfind("#visits") == name.size() - 7; }

// The tables of a session without a learned policy: none, and the
// "heuristic" variant in the manifest.
QTableFile heuristic_tables(const CompiledMap& map) {
  QTableFile file;
  file.manifest = FollowVariant::named("heuristic").to_manifest();
  file.manifest["graph_fingerprint"] = follow_graph_fingerprint(map);
  return file;
}

// Where a person just seen at z may be on their walk (FollowSession::start_at).
std::vector<LegHypothesis> hypotheses_near(const CompiledMap& map, Point2 z) {
  constexpr double kRadiusM = 3.0, kSigmaM = 1.0;  // HandoffOptions' defaults
  struct Place {
    LegHypothesis h;
    double d_m;
  };
  std::vector<Place> places;
  for (std::size_t p = 0; p < map.person.paths.size(); ++p) {
    const std::vector<NodeId>& nodes = map.person.paths[p].nodes;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {  // the last node is the arrival: waiting there
      LegHypothesis h;
      h.path = static_cast<std::int32_t>(p);
      h.path_index = static_cast<std::int32_t>(i);
      h.destination = map.person.paths[p].to;
      places.push_back({h, distance_m(map.nodes[nodes[i].index()].position, z)});
    }
  }
  for (std::size_t d = 0; d < map.destinations.size(); ++d) {
    LegHypothesis h;
    h.destination = static_cast<std::int32_t>(d);
    places.push_back({h, distance_m(map.nodes[map.destinations[d].node.index()].position, z)});
  }
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const Place& p : places) nearest_m = std::min(nearest_m, p.d_m);
  const double reach_m = std::max(kRadiusM, nearest_m);
  std::vector<LegHypothesis> out;
  for (Place& p : places) {
    if (p.d_m > reach_m) continue;
    p.h.weight = std::exp(-(p.d_m * p.d_m - nearest_m * nearest_m) / (2.0 * kSigmaM * kSigmaM));
    out.push_back(p.h);
  }
  return out;
}

}  // namespace

struct FollowSession::State {
  State(const CompiledMap& m, std::shared_ptr<const QTableFile> t, const FollowSessionOptions& o)
      : map(&m),
        shared_tables(std::move(t)),
        tables(*shared_tables),
        options(o),
        space(m),
        variant(FollowVariant::from_manifest(tables.manifest)),
        dt_s(foresight::step_seconds(m.parameters)),
        rotation_steps(std::max(1, search::rotation_steps(m))) {}

  std::shared_ptr<const CompiledMap> owned;  // set by load()
  const CompiledMap* map;
  std::shared_ptr<const QTableFile> shared_tables;  // read only, shared by copies of a robot's sessions
  const QTableFile& tables;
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
  double start_elapsed_s = 0.0;      // the observation clock at start (not 0 when step() started the session)
  double last_seen_s = 0.0;          // the last detection (the start when none)
  std::optional<Decision> finished;  // once given up
  std::int64_t step = 0;
  std::vector<NodeId> view;
  std::vector<sim::Disc> no_obstacles;
  std::int32_t table_destination = -1;  // the destination whose Q-table the policy uses

  bool learned() const { return !tables.tables.empty(); }
  // Destination d can start the policy: it has a Q-table (any, without a learned policy).
  bool has_table(std::size_t d) const { return !learned() || tables.find(map->destinations[d].name) != nullptr; }
  void use_table(std::int32_t d) {
    table_destination = d;
    if (!learned()) {
      policy.emplace(space, variant);
      return;
    }
    const std::string& name = map->destinations[static_cast<std::size_t>(d)].name;
    policy.emplace(space, *tables.find(name), variant, find_visits_table(tables, name));
  }
  void restart_clock() {
    executor.emplace(rotation_steps, policy->converts_waits_to_observations());
    first_update = true;
    last_elapsed_s = 0.0;
    start_elapsed_s = 0.0;
    last_seen_s = 0.0;
    finished.reset();
    step = 0;
  }
  // The policy follows the person's leg: when most of the filter's weight is
  // on legs from (or waiting at) another destination with a Q-table, its
  // table is used from now on (a person who walks on after arriving).
  void follow_leg() {
    const GraphParticleFilter& f = tracker->filter();
    std::vector<double> origin(map->destinations.size(), 0.0);
    const auto& particles = f.particles();
    const auto& weights = f.weights();
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const Particle& p = particles[i];
      // A finished person stays: their last leg's origin keeps its table.
      const bool at_destination = (p.waiting && !p.finished) || p.path < 0;
      const std::int32_t o = at_destination ? p.destination : map->person.paths[static_cast<std::size_t>(p.path)].from;
      if (o >= 0) origin[static_cast<std::size_t>(o)] += weights[i];
    }
    const auto best = static_cast<std::int32_t>(std::max_element(origin.begin(), origin.end()) - origin.begin());
    if (learned() && best != table_destination && origin[static_cast<std::size_t>(best)] > 0.5 &&
        has_table(static_cast<std::size_t>(best)))
      use_table(best);
  }
};

FollowSession::FollowSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
FollowSession::FollowSession(FollowSession&&) noexcept = default;
FollowSession& FollowSession::operator=(FollowSession&&) noexcept = default;
FollowSession::~FollowSession() = default;

FollowSession FollowSession::create(const CompiledMap& map, QTableFile tables, const FollowSessionOptions& options) {
  return create(map, std::make_shared<const QTableFile>(std::move(tables)), options);
}

FollowSession FollowSession::create(const CompiledMap& map, std::shared_ptr<const QTableFile> tables,
                                    const FollowSessionOptions& options) {
  if (!tables) fail("tables", "no Q-tables");
  if (!(options.max_duration_s > 0.0)) fail("options.max_duration_s", "must be > 0");
  if (!(options.lost_after_s > 0.0)) fail("options.lost_after_s", "must be > 0");
  std::unique_ptr<State> state;
  try {
    state = std::make_unique<State>(map, std::move(tables), options);
    check_follow_graph_fingerprint(state->tables.manifest, map);
  } catch (const std::invalid_argument& e) {
    fail("tables", e.what());
  }
  const double dt = state->dt_s;
  if (!(dt > 0.0) || !std::isfinite(dt)) fail("map", "the step time node_spacing_m / speed_mps is not positive");
  for (const NamedQTable& t : state->tables.tables) {
    if (is_visits_table(t.name)) continue;
    bool known = false;
    for (const Destination& d : map.destinations) known = known || d.name == t.name;
    if (!known) fail("tables", "Q-table '" + t.name + "' names no destination of the map");
    try {
      LearnedFollowPolicy check(state->space, t.table, state->variant, find_visits_table(state->tables, t.name));
      (void)check;
    } catch (const std::invalid_argument& e) {
      fail("tables", e.what());
    }
  }
  return FollowSession(std::move(state));
}

FollowSession FollowSession::create(const CompiledMap& map, const FollowSessionOptions& options) {
  return create(map, heuristic_tables(map), options);
}

FollowSession FollowSession::load(const std::string& artifact_path, const std::string& q_tables_path,
                                  const FollowSessionOptions& options) {
  auto map = std::make_shared<const CompiledMap>(load_artifact(artifact_path));
  FollowSession session =
      q_tables_path.empty() ? create(*map, options) : create(*map, load_q_tables(q_tables_path), options);
  session.state_->owned = std::move(map);
  return session;
}

void FollowSession::start(const std::string& start_destination) {
  State& s = *state_;
  std::int32_t index = -1;
  for (std::size_t d = 0; d < s.map->destinations.size(); ++d)
    if (s.map->destinations[d].name == start_destination) index = static_cast<std::int32_t>(d);
  if (index < 0 || !s.has_table(static_cast<std::size_t>(index))) {
    fail("start_destination", "no Q-table for start destination '" + start_destination + "'");
  }
  s.use_table(index);
  s.tracker.emplace(*s.map, s.space, index, detail::follow_filter_rng(s.options.seed),
                    s.policy->filter_options(s.options.filter));
  s.restart_clock();
}

void FollowSession::start_from(const std::vector<LegHypothesis>& hypotheses) {
  State& s = *state_;
  // The policy: the Q-table of the leg origin with the most weight.
  std::vector<double> origin_weight(s.map->destinations.size(), 0.0);
  for (const LegHypothesis& h : hypotheses) {
    const std::int32_t origin = h.path >= 0 && static_cast<std::size_t>(h.path) < s.map->person.paths.size()
                                    ? s.map->person.paths[static_cast<std::size_t>(h.path)].from
                                    : h.destination;
    if (origin >= 0 && static_cast<std::size_t>(origin) < origin_weight.size() && h.weight > 0.0)
      origin_weight[static_cast<std::size_t>(origin)] += h.weight;
  }
  std::int32_t best = -1;
  for (std::size_t d = 0; d < origin_weight.size(); ++d) {
    if (origin_weight[d] > 0.0 && s.has_table(d) &&
        (best < 0 || origin_weight[d] > origin_weight[static_cast<std::size_t>(best)]))
      best = static_cast<std::int32_t>(d);
  }
  // The node the person was found at: that of the heaviest hypothesis.
  const LegHypothesis* heaviest = nullptr;
  for (const LegHypothesis& h : hypotheses)
    if (heaviest == nullptr || h.weight > heaviest->weight) heaviest = &h;
  if (heaviest == nullptr || !(heaviest->weight > 0.0)) fail("hypotheses", "no hypothesis has a positive weight");
  const NodeId found = hypothesis_node(*s.map, *heaviest);  // invalid when out of range (create_from throws)
  // No weighted origin has a table (a person waiting where no walk starts,
  // e.g. a destination nobody leaves): the table of the destination nearest
  // to where they were found.
  if (best < 0 && found.valid()) {
    float best_m = kUnreachable;
    for (std::size_t d = 0; d < s.map->destinations.size(); ++d) {
      if (!s.has_table(d)) continue;
      const NodeId dn = s.map->destinations[d].node;
      const float m = s.map->human_distance(found, dn);
      if (best < 0 || m < best_m) {
        best_m = m;
        best = static_cast<std::int32_t>(d);
      }
    }
  }
  if (best < 0) fail("hypotheses", "no destination has a Q-table");
  s.use_table(best);
  GraphParticleFilter filter = [&] {
    try {
      return GraphParticleFilter::create_from(*s.map, hypotheses, detail::follow_filter_rng(s.options.seed),
                                              s.policy->filter_options(s.options.filter));
    } catch (const std::invalid_argument& e) {
      fail("hypotheses", e.what());
    }
  }();
  s.tracker.emplace(*s.map, s.space, std::move(filter), found);
  s.restart_clock();
}

void FollowSession::start_at(Point2 detection) {
  if (!std::isfinite(detection.x_m) || !std::isfinite(detection.y_m)) fail("detection", "is not finite");
  const std::vector<LegHypothesis> hypotheses = hypotheses_near(*state_->map, detection);
  if (hypotheses.empty()) fail("map.person", "the map has no destinations or typical paths to start from");
  start_from(hypotheses);
}

bool FollowSession::started() const { return state_->tracker.has_value(); }

void FollowSession::reset() {
  State& s = *state_;
  s.tracker.reset();
  s.executor.reset();
  s.policy.reset();
  s.table_destination = -1;
  s.first_update = true;
  s.last_elapsed_s = s.start_elapsed_s = s.last_seen_s = 0.0;
  s.finished.reset();
  s.step = 0;
}

Decision FollowSession::step(const Observation& o) {
  State& s = *state_;
  if (s.finished) return *s.finished;
  check_observation(o, *s.map, kSession, s.first_update ? std::nullopt : std::optional<double>(s.last_elapsed_s));
  if (!s.tracker) {
    // Nobody to follow yet: wait for the first detection, then start there.
    if (!o.person) {
      Decision d;
      d.mode = SessionMode::kFollowing;
      d.robot_node = s.map->node_at(o.pose.x_m, o.pose.y_m);
      d.target_node = d.robot_node;
      d.target_position = o.pose.position();
      return d;
    }
    start_at(*o.person);
    s.start_elapsed_s = o.elapsed_s;  // the filter's steps count from here
  }

  // Where the robot stands on the graph (the last node while it is off the map).
  NodeId robot = s.map->node_at(o.pose.x_m, o.pose.y_m);
  if (!robot.valid()) robot = s.tracker->context().robot_node;
  if (!robot.valid())
    fail("observation.pose",
         "(" + std::to_string(o.pose.x_m) + ", " + std::to_string(o.pose.y_m) + ") is not on the mapped free space");

  // One filter step per step that passed (at least one after the first update).
  int passed = 0;
  if (!s.first_update) {
    const auto now_step = static_cast<std::int64_t>(std::llround((o.elapsed_s - s.start_elapsed_s) / s.dt_s));
    passed = static_cast<int>(std::max<std::int64_t>(1, now_step - s.step));
    s.tracker->skip(passed - 1);
    s.step += passed;
  }
  if (!o.person && !o.observed_nodes) {
    s.view = sim::nodes_in_view(o.pose, s.no_obstacles, *s.map,
                                o.rotated_last_step ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone);
  }
  s.tracker->observe(robot, o.pose.position(), o.person, o.observed_nodes ? *o.observed_nodes : s.view);
  for (int i = 0; i < passed; ++i) s.executor->spend();
  s.first_update = false;
  s.last_elapsed_s = o.elapsed_s;
  if (o.person) s.last_seen_s = o.elapsed_s;

  const FollowContext& c = s.tracker->context();
  if (s.executor->decision_due(c)) {
    s.follow_leg();
    s.tracker->acted(s.executor->start(s.policy->decide(c), c));
  }
  const FollowAction& action = s.executor->current();

  Decision d;
  d.mode = SessionMode::kFollowing;
  d.kind = action.kind == FollowActionKind::kMove      ? DecisionKind::kMove
           : action.kind == FollowActionKind::kObserve ? DecisionKind::kObserve
                                                       : DecisionKind::kWait;
  d.robot_node = c.robot_node;
  d.target_node = action.kind == FollowActionKind::kMove ? action.target : c.robot_node;
  d.target_position = s.map->nodes[d.target_node.index()].position;
  if (action.kind == FollowActionKind::kMove) {
    // From where the robot stands, then along the edge beyond its node.
    d.path = edge_polyline(*s.map, action.edge, c.robot_node);
    if (!d.path.empty()) d.path.front() = o.pose.position();
    d.route = {d.target_node};
    d.waypoints = {d.target_position};
  }
  d.person_visible = c.person_visible;
  d.person_position = o.person;
  d.prediction = c.prediction;
  d.step = s.step;
  const bool out_of_time = o.elapsed_s >= s.options.max_duration_s;
  if (out_of_time || o.elapsed_s - s.last_seen_s >= s.options.lost_after_s) {
    d.finished = true;
    d.reason = out_of_time ? GiveUpReason::kTimeLimit : GiveUpReason::kPersonLost;
    d.kind = DecisionKind::kWait;
    d.target_node = c.robot_node;
    d.target_position = s.map->nodes[c.robot_node.index()].position;
    d.route.clear();
    d.waypoints.clear();
    d.path.clear();
    s.finished = d;
  }
  return d;
}

double FollowSession::step_seconds() const { return state_->dt_s; }
int FollowSession::rotation_steps() const { return state_->rotation_steps; }
const CompiledMap& FollowSession::map() const { return *state_->map; }
const FollowVariant& FollowSession::variant() const { return state_->variant; }
const FollowSessionOptions& FollowSession::options() const { return state_->options; }
const FollowContext& FollowSession::context() const {
  if (!state_->tracker) throw std::logic_error("FollowSession: context() before start()");
  return state_->tracker->context();
}

const GraphParticleFilter& FollowSession::filter() const {
  if (!state_->tracker) throw std::logic_error("FollowSession: filter() before start()");
  return state_->tracker->filter();
}

}  // namespace foresight::follow
