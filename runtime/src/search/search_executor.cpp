#include "search/search_executor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "foresight/runtime/core/edge_path.hpp"
#include "foresight/runtime/core/graph_route.hpp"
#include "foresight/runtime/core/polyline.hpp"
#include "foresight/runtime/core/session_error.hpp"

namespace foresight::search::detail {

namespace {

bool has_robot_edge(const CompiledMap& map, std::size_t k) {
  if (k >= map.adjacency.size()) return false;
  for (const Neighbor& nb : map.adjacency[k]) {
    if (map.edges[nb.edge.index()].robot_passable) return true;
  }
  return false;
}

// The node nearest to `position` by Euclidean distance, among those with a
// robot-passable edge when `robot_edge`; invalid when there is none.
NodeId nearest_node(const CompiledMap& map, Point2 position, bool robot_edge) {
  NodeId nearest;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (robot_edge && !has_robot_edge(map, k)) continue;
    const Point2 q = map.nodes[k].position;
    const double d = std::hypot(q.x_m - position.x_m, q.y_m - position.y_m);
    if (d < best) {
      best = d;
      nearest = NodeId(static_cast<std::int32_t>(k));
    }
  }
  return nearest;
}

}  // namespace

NodeId robot_node_at(const CompiledMap& map, Point2 position, NodeId fallback) {
  const std::size_t n = map.node_count();
  const NodeId here = map.node_at(position.x_m, position.y_m);
  const bool here_ok = here.valid() && here.index() < n;
  const bool fallback_ok = fallback.valid() && fallback.index() < n;
  if (here_ok) {
    if (fallback_ok && here != fallback && !std::isfinite(map.robot_distance(fallback, here))) return fallback;
    if (fallback_ok || has_robot_edge(map, here.index())) return here;
    const NodeId drivable = nearest_node(map, position, /*robot_edge=*/true);
    return drivable.valid() ? drivable : here;
  }
  if (fallback_ok) return fallback;
  return nearest_node(map, position, /*robot_edge=*/false);
}

BeliefTracker::BeliefTracker(const PersonHmm& hmm, FineBelief fine) : tracks_fine_(true), fine_(std::move(fine)) {
  hmm.fine_chain().lump_into(fine_, belief_);
}

void BeliefTracker::predict(const PersonHmm& hmm, std::int64_t steps) {
  if (tracks_fine_) {
    for (std::int64_t i = 0; i < steps; ++i) {
      hmm.fine_chain().predict_into(fine_, fine_next_);
      fine_.swap(fine_next_);
    }
    if (steps > 0) hmm.fine_chain().lump_into(fine_, belief_);
    return;
  }
  for (std::int64_t i = 0; i < steps; ++i) belief_ = hmm.predict(belief_);
}

void BeliefTracker::observe_negative(const PersonHmm& hmm, const std::vector<NodeId>& observed_nodes,
                                     Point2 robot_position) {
  if (observed_nodes.empty()) return;
  if (tracks_fine_) {
    fine_ = hmm.fine_chain().observe_negative(fine_, observed_nodes, robot_position);
    hmm.fine_chain().lump_into(fine_, belief_);
    return;
  }
  // A degenerate update returns the prior itself, so the assignment is right either way.
  belief_ = hmm.observe_negative(belief_, observed_nodes, robot_position).belief;
}

PlanSource::PlanSource(SelectorKind kind, double switch_to_greedy_after_s, const SelectorOptions& options)
    : kind_(kind),
      switch_after_s_(switch_to_greedy_after_s),
      options_(options),
      selector_(make_selector(kind, options)) {}

SearchPlan PlanSource::select(const CompiledMap& map, const PersonHmm& hmm, const Belief& belief, NodeId robot_node,
                              double time_s, const FineBelief* fine_belief) {
  if (!switched_ && kind_ != SelectorKind::kGreedy && time_s >= switch_after_s_) {
    switched_ = true;
    selector_ = make_selector(SelectorKind::kGreedy, options_);
  }
  const SearchContext context{map, hmm, belief, robot_node, time_s, fine_belief};
  return selector_->select(context);
}

PlanExecutor::PlanExecutor(SearchPlan plan, int rotation_steps)
    : plan_(std::move(plan)), rotation_steps_(std::max(0, rotation_steps)), drive_steps_left_(plan_.drive_steps) {
  if (plan_.route.empty()) {
    wait_left_ = 1;
    return;
  }
  enter(0);
}

bool PlanExecutor::rotates_at(std::size_t route_index) const {
  if (route_index >= plan_.route.size()) return false;
  if (route_index + 1 == plan_.route.size() && plan_.rotate_at_goal) return true;
  const NodeId node = plan_.route[route_index];
  return std::find(plan_.rotate_at.begin(), plan_.rotate_at.end(), node) != plan_.rotate_at.end();
}

void PlanExecutor::enter(std::size_t route_index) {
  reached_ = route_index;
  rotation_left_ = rotates_at(route_index) ? rotation_steps_ : 0;
  wait_left_ = 0;
  if (plan_.route.size() == 1 && rotation_left_ == 0) wait_left_ = 1;
}

PlanExecutor::Action PlanExecutor::action() const {
  if (rotation_left_ > 0) return Action::kRotate;
  if (wait_left_ > 0) return Action::kWait;
  if (plan_.drive_steps > 0 && drive_steps_left_ <= 0) return Action::kDone;
  if (reached_ + 1 < plan_.route.size()) return Action::kDrive;
  return Action::kDone;
}

NodeId PlanExecutor::last_reached() const { return plan_.route.empty() ? NodeId() : plan_.route[reached_]; }

std::size_t PlanExecutor::stop_index() const {
  if (plan_.route.empty() || rotation_left_ > 0) return reached_;
  for (std::size_t j = reached_ + 1; j < plan_.route.size(); ++j) {
    if (rotates_at(j) && rotation_steps_ > 0) return j;
  }
  return plan_.route.size() - 1;
}

void PlanExecutor::arrive() {
  assert(action() == Action::kDrive);
  enter(reached_ + 1);
}

void PlanExecutor::spend_drive_step() {
  if (plan_.drive_steps > 0 && drive_steps_left_ > 0) --drive_steps_left_;
}

void PlanExecutor::spend_step() {
  if (rotation_left_ > 0) {
    --rotation_left_;
  } else if (wait_left_ > 0) {
    --wait_left_;
  }
}

std::size_t drive_along(sim::RobotPose& pose, const std::vector<Point2>& waypoints, std::size_t stop, double distance_m,
                        double* driven_m) {
  std::size_t reached = 0;
  double left = std::max(0.0, distance_m);
  double driven = 0.0;
  const std::size_t last = std::min(stop + 1, waypoints.size());
  for (std::size_t i = 0; i < last; ++i) {
    const double dx = waypoints[i].x_m - pose.x_m, dy = waypoints[i].y_m - pose.y_m;
    const double d = std::hypot(dx, dy);
    if (d > 0.0 && left > 0.0) pose.heading_rad = std::atan2(dy, dx);
    if (d <= left + 1e-12) {
      pose.x_m = waypoints[i].x_m;
      pose.y_m = waypoints[i].y_m;
      left = std::max(0.0, left - d);
      driven += d;
      ++reached;
      continue;
    }
    pose.x_m += dx * (left / d);
    pose.y_m += dy * (left / d);
    driven += left;
    break;
  }
  if (driven_m) *driven_m = driven;
  return reached;
}

std::vector<Point2> route_positions(const CompiledMap& map, const SearchPlan& plan, std::size_t first,
                                    std::size_t last) {
  std::vector<Point2> out;
  for (std::size_t i = first; i <= last && i < plan.route.size(); ++i) {
    out.push_back(map.nodes[plan.route[i].index()].position);
  }
  return out;
}

RoutePath route_path(const CompiledMap& map, const SearchPlan& plan, std::size_t reached, std::size_t last,
                     Point2 robot) {
  RoutePath out;
  out.points.push_back(robot);
  if (reached >= last || last >= plan.route.size()) return out;
  double arc = 0.0;
  for (std::size_t i = reached; i < last; ++i) {
    const NodeId a = plan.route[i], b = plan.route[i + 1];
    const std::vector<Point2> edge = edge_polyline(map, robot_edge_between(map, a, b), a);
    const std::vector<Point2> piece =
        edge.empty() ? std::vector<Point2>{map.nodes[a.index()].position, map.nodes[b.index()].position} : edge;
    const std::vector<double> cumulative = cumulative_lengths(piece);
    // On the first edge the robot is somewhere along the path already.
    const double from_m = i == reached ? nearest_arc_length(piece, cumulative, robot) : 0.0;
    if (i == reached && from_m <= 0.0 && distance_m(robot, piece.front()) > 1e-6) {
      // Not on the first edge yet (re-selected between nodes): reach its start first.
      arc += distance_m(robot, piece.front());
      out.points.push_back(piece.front());
    }
    Point2 previous = out.points.back();
    for (std::size_t k = 1; k < piece.size(); ++k) {
      if (cumulative[k] <= from_m) continue;
      arc += distance_m(previous, piece[k]);
      out.points.push_back(piece[k]);
      previous = piece[k];
    }
    if (out.points.size() == 1) {  // already at b
      out.points.push_back(piece.back());
      arc += distance_m(robot, piece.back());
    }
    out.node_arc_m.push_back(arc);
  }
  return out;
}

namespace {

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

double corridor_m(const CompiledMap& map, double tolerance_m) {
  return std::max(tolerance_m, map.parameters.graph.node_spacing_m);
}

}  // namespace

void RobotPlanState::progress(const CompiledMap& map, Point2 robot, std::int64_t steps, bool rotated_last_step) {
  if (!have_plan_) return;
  for (std::int64_t i = 0; i < steps; ++i) {
    const PlanExecutor::Action action = executor_.action();
    if (action == PlanExecutor::Action::kDrive && executor_.plan().drive_steps > 0) {
      executor_.spend_drive_step();  // a plan for a few driving steps (one-step's time step)
      continue;
    }
    const bool spent =
        action == PlanExecutor::Action::kWait || (action == PlanExecutor::Action::kRotate && rotated_last_step);
    if (!spent) break;
    executor_.spend_step();
  }
  advance_route(executor_, map, robot, tolerance_m_, corridor_m(map, tolerance_m_));
}

NodeId RobotPlanState::plan_from(const CompiledMap& map, Point2 robot) const {
  return robot_node_at(map, robot, have_plan_ ? executor_.last_reached() : NodeId());
}

void RobotPlanState::start(const CompiledMap& map, SearchPlan plan, int rotation_steps, Point2 robot) {
  executor_ = PlanExecutor(std::move(plan), rotation_steps);
  have_plan_ = true;
  advance_route(executor_, map, robot, tolerance_m_, corridor_m(map, tolerance_m_));
}

Decision RobotPlanState::finished_decision(const CompiledMap& map, Point2 robot, std::int64_t step) const {
  Decision d = decision(map, robot, false, step);
  d.finished = true;
  d.kind = DecisionKind::kWait;
  d.route.clear();
  d.waypoints.clear();
  d.path.clear();
  d.stop = 0;
  return d;
}

Decision RobotPlanState::decision(const CompiledMap& map, Point2 robot, bool new_plan, std::int64_t step) const {
  Decision d;
  d.mode = SessionMode::kSearching;
  d.kind = DecisionKind::kWait;
  d.new_plan = new_plan;
  d.switched_to_greedy = source_.switched_to_greedy();
  d.robot_node = plan_from(map, robot);
  d.step = step;
  d.target_node = have_plan_ ? executor_.goal() : NodeId();
  d.target_position = d.target_node.valid() ? map.nodes[d.target_node.index()].position : robot;
  if (!have_plan_) return d;
  const PlanExecutor::Action action = executor_.action();
  if (action == PlanExecutor::Action::kRotate) d.kind = DecisionKind::kObserve;
  if (action == PlanExecutor::Action::kDrive) d.kind = DecisionKind::kMove;
  const std::size_t next = executor_.reached_index() + 1;
  const std::vector<NodeId>& route = executor_.plan().route;
  if (next < route.size()) {
    d.route.assign(route.begin() + static_cast<std::ptrdiff_t>(next), route.end());
    d.waypoints = route_positions(map, executor_.plan(), next, route.size() - 1);
  }
  if (action == PlanExecutor::Action::kDrive) {
    d.stop = executor_.stop_index() - next;
    d.path = route_path(map, executor_.plan(), executor_.reached_index(), executor_.stop_index(), robot).points;
  }
  return d;
}

void check_search_map(const CompiledMap& map, const char* session) {
  const std::size_t n = map.node_count();
  if (n == 0) throw SessionError(session, "map", "the map has no graph nodes");
  if (map.adjacency.size() != n) {
    throw SessionError(session, "map", "the map has no adjacency lists (load it with load_artifact)");
  }
  const double dt = foresight::step_seconds(map.parameters);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw SessionError(session, "map", "the step time node_spacing_m / speed_mps is not positive");
  }
}

PersonHmm build_search_hmm(const CompiledMap& map, const char* session) {
  try {
    return PersonHmm::build(map, map.person);
  } catch (const std::invalid_argument& e) {
    throw SessionError(session, "map.person", std::string("the person model does not fit the map: ") + e.what());
  }
}

void check_search_setup(const CompiledMap& map, const PersonHmm& hmm, double arrival_tolerance_m,
                        double switch_to_greedy_after_s, double max_duration_s, const char* session) {
  check_search_map(map, session);
  const std::size_t n = map.node_count();
  if (hmm.node_count() != n) {
    throw SessionError(session, "hmm",
                       "the HMM has " + std::to_string(hmm.node_count()) + " nodes, the map " + std::to_string(n));
  }
  if (!(arrival_tolerance_m > 0.0) || !std::isfinite(arrival_tolerance_m)) {
    throw SessionError(session, "options.arrival_tolerance_m", "must be positive and finite");
  }
  if (std::isnan(switch_to_greedy_after_s)) throw SessionError(session, "options.switch_to_greedy_after_s", "is NaN");
  if (!(max_duration_s > 0.0)) throw SessionError(session, "options.max_duration_s", "must be > 0");
}

}  // namespace foresight::search::detail
