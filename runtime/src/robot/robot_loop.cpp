#include "foresight/runtime/robot/robot_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <variant>

#include "foresight/runtime/assist/assist_session.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/person_model.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/follow/follow_session.hpp"
#include "foresight/runtime/robot/detection_range.hpp"
#include "foresight/runtime/robot/path_ahead.hpp"
#include "foresight/runtime/robot/step_clock.hpp"
#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"

namespace foresight::robot {

namespace {

constexpr const char* kLoop = "RobotLoop";
// A goal that moved less than this is the same goal (no new move_base goal).
constexpr double kSameGoalM = 0.05;
// An observe step counts as turned when the heading changed by at least this
// share of what turning at 2π / rotate_s for one step gives.
constexpr double kTurnedShare = 0.5;

using Session = std::variant<search::SearchSession, follow::FollowSession, assist::AssistSession>;

[[noreturn]] void fail(const std::string& field, const std::string& problem) {
  throw SessionError(kLoop, "options." + field, problem);
}

void check_options(const RobotLoopOptions& o) {
  if (!(o.standoff_m >= 0.0 && std::isfinite(o.standoff_m)))
    fail("standoff_m", std::to_string(o.standoff_m) + " must be >= 0 and finite");
  if (!(o.max_pose_age_s > 0.0)) fail("max_pose_age_s", std::to_string(o.max_pose_age_s) + " must be > 0");
  if (!(o.max_duration_s > 0.0)) fail("max_duration_s", std::to_string(o.max_duration_s) + " must be > 0");
  if (o.lost_after_s && !(*o.lost_after_s > 0.0))
    fail("lost_after_s", std::to_string(*o.lost_after_s) + " must be > 0");
  if (o.switch_to_greedy_after_s && !(*o.switch_to_greedy_after_s >= 0.0))
    fail("switch_to_greedy_after_s", std::to_string(*o.switch_to_greedy_after_s) + " must be >= 0");
}

Session make_session(const CompiledMap& map, const RobotLoopOptions& o, std::shared_ptr<const QTableFile> tables) {
  switch (o.session) {
    case SessionKind::kSearch: {
      search::SearchSessionOptions s;
      if (o.selector) s.selector = *o.selector;
      if (o.switch_to_greedy_after_s) s.switch_to_greedy_after_s = *o.switch_to_greedy_after_s;
      s.max_duration_s = o.max_duration_s;
      return search::SearchSession::create(map, s);
    }
    case SessionKind::kFollow: {
      follow::FollowSessionOptions f;
      f.seed = o.seed;
      f.max_duration_s = o.max_duration_s;
      if (o.lost_after_s) f.lost_after_s = *o.lost_after_s;
      return tables ? follow::FollowSession::create(map, std::move(tables), f) : follow::FollowSession::create(map, f);
    }
    case SessionKind::kAssist: {
      if (!tables) fail("policy_path", "an assist session needs Q-tables (.fsq)");
      assist::AssistSessionOptions a;
      if (o.selector) a.search.selector = *o.selector;
      if (o.switch_to_greedy_after_s) a.search.switch_to_greedy_after_s = *o.switch_to_greedy_after_s;
      a.follow.seed = o.seed;
      if (o.lost_after_s) a.lost_after_s = *o.lost_after_s;
      a.max_duration_s = o.max_duration_s;
      return assist::AssistSession::create(map, std::move(tables), a);
    }
  }
  fail("session", "unknown session kind");
}

bool finite_pose(const RobotPose& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.heading_rad);
}

bool finite_point(Point2 p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m); }

bool on_grid(const OccupancyGrid& g, Point2 world) {
  const CellCoord c = g.cell_of(world);  // also on a rotated map
  return g.in_bounds(c.x, c.y);
}

void particle_snapshot(const follow::GraphParticleFilter& filter, BeliefSnapshot& out) {
  out.particles.reserve(filter.size());
  for (const follow::Particle& p : filter.particles()) out.particles.push_back(filter.particle_position(p));
  out.particle_weights = filter.weights();
}

void node_snapshot(const search::Belief& belief, BeliefSnapshot& out) {
  out.node_probability.assign(belief.data(), belief.data() + belief.size());
}

}  // namespace

struct RobotLoop::State {
  State(const CompiledMap& m, std::shared_ptr<const CompiledMap> own, RobotLoopOptions o, Session s)
      : map(&m),
        owned(std::move(own)),
        options(std::move(o)),
        session(std::move(s)),
        clock(foresight::step_seconds(m.parameters)) {
    range_m = m.parameters.robot.range_m;
    seen.assign(m.node_count(), 0);
    state.session = options.session;
  }

  const CompiledMap* map;                     // the map cut to the detection range
  std::shared_ptr<const CompiledMap> owned;   // that map when the loop made it, or load()'s
  std::shared_ptr<const CompiledMap> loaded;  // load()'s map, when the cut one is a copy
  RobotLoopOptions options;
  Session session;
  StepClock clock;
  double range_m = 0.0;

  // The robot's latest pose.
  bool have_pose = false;
  double pose_stamp_s = 0.0;
  RobotPose pose;

  // The period since the last step: what the detector looked at and saw.
  std::vector<std::uint8_t> seen;  // per node: in view at one of the period's looks
  std::vector<NodeId> seen_nodes;
  std::size_t looks = 0;
  std::optional<Point2> person;  // the latest detection of the period
  double person_stamp_s = -std::numeric_limits<double>::infinity();
  bool have_heading = false;
  double last_heading_rad = 0.0;
  double turned_rad = 0.0;  // the heading's change over the period

  // The last decision and the robot's progress along its path.
  Decision decision;
  std::size_t segment = 0;
  std::optional<Point2> last_person;  // the latest detection used in a step
  std::optional<RobotPose> last_goal;
  double last_step_s = 0.0;  // the last step() call's duration (for the timing)
  bool stepped_this_cycle = false;

  LoopState state;

  void mark_seen(const RobotPose& at, sim::ViewMode mode) {
    for (NodeId k : sim::nodes_in_view(at, {}, *map, mode)) {  // within the detection range: the map is cut to it
      if (seen[k.index()]) continue;
      seen[k.index()] = 1;
      seen_nodes.push_back(k);
    }
  }

  void clear_period() {
    for (NodeId k : seen_nodes) seen[k.index()] = 0;
    seen_nodes.clear();
    looks = 0;
    person.reset();
    person_stamp_s = -std::numeric_limits<double>::infinity();
    turned_rad = 0.0;
    have_heading = false;
  }

  Observation observation(double elapsed_s) {
    Observation o;
    o.pose = pose;
    o.elapsed_s = elapsed_s;
    o.rotated_last_step = decision.kind == DecisionKind::kObserve;
    if (looks == 0) {
      ++state.silent_steps;
      // A detector that speaks only when it sees someone: silence is a look from here.
      if (options.no_detections_means_nobody) mark_seen(pose, sim::ViewMode::kCone);
    }
    const bool looked = looks > 0 || options.no_detections_means_nobody;
    const double dt = clock.step_seconds();
    const double turn_per_step = kTwoPi * dt / std::max(map->parameters.robot.rotate_s, dt);
    if (o.rotated_last_step && looked && turned_rad >= kTurnedShare * turn_per_step) {
      mark_seen(pose, sim::ViewMode::kFullRotation);
    }
    o.person = person;
    std::vector<NodeId> nodes = seen_nodes;
    std::sort(nodes.begin(), nodes.end());
    o.observed_nodes = std::move(nodes);
    return o;
  }

  void step(double now_s) {
    const double elapsed_s = clock.elapsed_s(now_s);
    Observation o = observation(elapsed_s);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      decision = std::visit([&](auto& s) { return s.step(o); }, session);
      segment = 0;
      if (o.person) {
        last_person = o.person;
        state.found = true;
        state.person = o.person;
      }
      ++state.steps_taken;
    } catch (const SessionError&) {
      // The session goes on from the step before; the step's time is spent all the same.
      state.rejected.add(RejectedInput::kRefusedBySession);
    }
    last_step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stepped_this_cycle = true;
    clock.step_taken(now_s);
    clear_period();
    const Decision& d = decision;
    state.kind = d.kind;
    state.mode = d.mode;
    state.finished = d.finished;
    state.reason = d.reason;
    state.person_visible = d.person_visible;
    state.step = d.step;
    state.robot_node = d.robot_node;
    state.target_node = d.target_node;
  }

  LoopOutput output() {
    LoopOutput out;
    out.has_pose = true;
    out.stepped = stepped_this_cycle;
    out.pose = pose;
    const Point2 here = pose.position();
    if (decision.kind == DecisionKind::kMove && decision.path.size() >= 2) {
      segment = nearest_segment_from(decision.path, segment, here);
      out.path = path_from(decision.path, segment, here);
      // Following the person just seen: stop short of them (never while searching,
      // where a stale sighting would keep the robot from its search location).
      if (decision.mode == SessionMode::kFollowing && decision.person_position) {
        out.path = cut_at_standoff(out.path, *decision.person_position, options.standoff_m);
      }
    } else {
      out.path = {here};
    }
    if (out.path.size() >= 2) {
      const Point2 a = out.path[out.path.size() - 2], b = out.path.back();
      out.goal = RobotPose{b.x_m, b.y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
    }
    out.goal_changed = out.goal.has_value() != last_goal.has_value() ||
                       (out.goal && distance_m(out.goal->position(), last_goal->position()) > kSameGoalM);
    if (out.goal_changed) last_goal = out.goal;
    if (decision.kind == DecisionKind::kObserve && !decision.finished) {
      out.turn_rate_radps = kTwoPi / std::max(map->parameters.robot.rotate_s, 1e-9);
    }
    return out;
  }

  void restart() {
    std::visit([](auto& s) { s.reset(); }, session);
    clock.restart();
    clear_period();
    decision = Decision{};
    segment = 0;
    last_person.reset();
    last_goal.reset();
    LoopState fresh;  // the counters stay: they are about the inputs, not the session
    fresh.session = options.session;
    fresh.rejected = state.rejected;
    fresh.timing = state.timing;
    fresh.resets = state.resets + 1;
    fresh.silent_steps = state.silent_steps;
    fresh.stamp_s = state.stamp_s;
    state = fresh;
  }
};

RobotLoop::RobotLoop(std::unique_ptr<State> state) : state_(std::move(state)) {}
RobotLoop::RobotLoop(RobotLoop&&) noexcept = default;
RobotLoop& RobotLoop::operator=(RobotLoop&&) noexcept = default;
RobotLoop::~RobotLoop() = default;

RobotLoop RobotLoop::create(const CompiledMap& map, const RobotLoopOptions& options,
                            std::shared_ptr<const QTableFile> tables) {
  check_options(options);
  const double range_m = effective_detection_range_m(map, options.detection_range_m);
  std::shared_ptr<const CompiledMap> cut;
  if (range_m < map.parameters.robot.range_m)
    cut = std::make_shared<const CompiledMap>(with_detection_range(map, range_m));
  const CompiledMap& used = cut ? *cut : map;
  Session session = make_session(used, options, std::move(tables));
  return RobotLoop(std::make_unique<State>(used, std::move(cut), options, std::move(session)));
}

RobotLoop RobotLoop::load(const RobotLoopOptions& options) {
  check_options(options);
  auto map = std::make_shared<const CompiledMap>(load_artifact(options.artifact_path));
  std::shared_ptr<const QTableFile> tables;
  if (!options.policy_path.empty()) tables = std::make_shared<const QTableFile>(load_q_tables(options.policy_path));
  RobotLoop loop = create(*map, options, std::move(tables));
  loop.state_->loaded = std::move(map);
  return loop;
}

void RobotLoop::add_pose(double stamp_s, const RobotPose& pose) {
  State& s = *state_;
  if (!finite_pose(pose) || !std::isfinite(stamp_s)) {
    s.state.rejected.add(RejectedInput::kNonFinite);
    return;
  }
  if (s.have_pose && stamp_s < s.pose_stamp_s) return;  // an older pose than the one we have
  s.have_pose = true;
  s.pose_stamp_s = stamp_s;
  s.pose = pose;
}

void RobotLoop::add_detections(double stamp_s, const RobotPose& robot_at_stamp, const std::vector<Point2>& people) {
  State& s = *state_;
  const bool finite =
      std::isfinite(stamp_s) && finite_pose(robot_at_stamp) && std::all_of(people.begin(), people.end(), finite_point);
  if (!finite) {
    s.state.rejected.add(RejectedInput::kNonFinite);
    return;
  }
  const Point2 reference = s.last_person.value_or(robot_at_stamp.position());
  std::optional<Point2> nearest;
  for (Point2 p : people) {
    if (!on_grid(s.map->grid, p)) {
      s.state.rejected.add(RejectedInput::kOutsideMap);
      continue;
    }
    if (!nearest || distance_m(p, reference) < distance_m(*nearest, reference)) nearest = p;
  }
  ++s.looks;
  s.mark_seen(robot_at_stamp, sim::ViewMode::kCone);
  if (nearest && stamp_s >= s.person_stamp_s) {
    s.person = nearest;
    s.person_stamp_s = stamp_s;
  }
}

void RobotLoop::reject(RejectedInput input) { state_->state.rejected.add(input); }

LoopOutput RobotLoop::tick(double now_s) {
  State& s = *state_;
  s.stepped_this_cycle = false;
  s.last_step_s = 0.0;
  if (!std::isfinite(now_s)) {
    s.state.rejected.add(RejectedInput::kNonFinite);
    return {};
  }
  s.state.stamp_s = now_s;
  const StepClock::Tick tick = s.clock.tick(now_s);
  if (tick == StepClock::Tick::kJumpedBack) {
    // Poses and looks from before the jump belong to another time line.
    s.state.rejected.add(RejectedInput::kTimeBackwards);
    s.have_pose = false;
    s.clear_period();
    return {};
  }
  if (!s.have_pose) return {};
  if (now_s - s.pose_stamp_s > s.options.max_pose_age_s) {
    s.state.rejected.add(RejectedInput::kStaleTransform);
    return {};
  }
  if (s.have_heading) s.turned_rad += std::abs(angle_remainder_rad(s.pose.heading_rad - s.last_heading_rad));
  s.have_heading = true;
  s.last_heading_rad = s.pose.heading_rad;
  if (tick == StepClock::Tick::kStepDue) {
    s.step(now_s);
    s.have_heading = true;  // the next period turns from here
    s.last_heading_rad = s.pose.heading_rad;
  }
  s.state.elapsed_s = s.clock.elapsed_s(now_s);
  return s.output();
}

void RobotLoop::record_cycle(double cycle_s) {
  State& s = *state_;
  s.state.timing.add(cycle_s, s.stepped_this_cycle ? s.last_step_s : 0.0, s.stepped_this_cycle);
}

void RobotLoop::reset() { state_->restart(); }

const LoopState& RobotLoop::state() const { return state_->state; }
const Decision& RobotLoop::decision() const { return state_->decision; }
const CompiledMap& RobotLoop::map() const { return *state_->map; }
const RobotLoopOptions& RobotLoop::options() const { return state_->options; }
double RobotLoop::step_seconds() const { return state_->clock.step_seconds(); }
double RobotLoop::detection_range_m() const { return state_->range_m; }

BeliefSnapshot RobotLoop::belief() const {
  BeliefSnapshot out;
  const Session& session = state_->session;
  if (const auto* search = std::get_if<search::SearchSession>(&session)) {
    node_snapshot(search->belief(), out);
  } else if (const auto* follow = std::get_if<follow::FollowSession>(&session)) {
    if (follow->started()) particle_snapshot(follow->filter(), out);
  } else if (const auto* assist = std::get_if<assist::AssistSession>(&session)) {
    if (const search::Belief* b = assist->search_belief()) node_snapshot(*b, out);
    if (const follow::GraphParticleFilter* f = assist->filter()) particle_snapshot(*f, out);
  }
  return out;
}

}  // namespace foresight::robot
