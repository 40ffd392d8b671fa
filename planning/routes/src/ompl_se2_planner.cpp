// plan_se2(): OMPL RRTConnect + PathSimplifier in SE(2) (se2_planner.hpp).
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "foresight/planning/routes/se2_planner.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/waypoints.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace foresight {
namespace {

// OMPL logs every planner start to stderr; our callers report results themselves.
void silence_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

std::uint_fast32_t ompl_seed(std::uint64_t seed, std::uint64_t stream) {
  const auto s = static_cast<std::uint32_t>(sim::derive_seed(seed, stream));
  return s == 0 ? 1u : s;  // a non-zero local seed
}

// The guide polyline grown by the corridor half width: a union of capsules.
class Corridor {
 public:
  Corridor(std::vector<Point2> guide, double half_width_m) : guide_(std::move(guide)), w_(half_width_m) {
    if (guide_.size() == 1) guide_.push_back(guide_.front());
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < guide_.size(); ++i) {
      total += 2.0 * w_ * distance_m(guide_[i], guide_[i + 1]) + kPi * w_ * w_;
      cumulative_.push_back(total);
    }
  }
  bool contains(double x, double y) const {
    const Point2 p{x, y};
    for (std::size_t i = 0; i + 1 < guide_.size(); ++i) {
      if (point_segment_distance_m(p, guide_[i], guide_[i + 1]) <= w_) return true;
    }
    return false;
  }
  // Uniform over the capsules (area-weighted; overlaps count twice).
  Point2 sample(ompl::RNG& rng) const {
    const double pick = rng.uniformReal(0.0, cumulative_.back());
    const std::size_t i = static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin(),
                                 static_cast<std::ptrdiff_t>(cumulative_.size()) - 1));
    const Point2 a = guide_[i], b = guide_[i + 1];
    const double len = distance_m(a, b);
    const double ux = len > 0.0 ? (b.x_m - a.x_m) / len : 1.0, uy = len > 0.0 ? (b.y_m - a.y_m) / len : 0.0;
    for (;;) {
      const double t = rng.uniformReal(-w_, len + w_), s = rng.uniformReal(-w_, w_);
      const double along = std::clamp(t, 0.0, len);
      if ((t - along) * (t - along) + s * s <= w_ * w_) {
        return {a.x_m + ux * t - uy * s, a.y_m + uy * t + ux * s};
      }
    }
  }
  void bounds(double& x0, double& y0, double& x1, double& y1) const {
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    for (const Point2& p : guide_) {
      x0 = std::min(x0, p.x_m - w_);
      x1 = std::max(x1, p.x_m + w_);
      y0 = std::min(y0, p.y_m - w_);
      y1 = std::max(y1, p.y_m + w_);
    }
  }

 private:
  std::vector<Point2> guide_;
  double w_;
  std::vector<double> cumulative_;
};

// Samples poses in the corridor from an RNG seeded per query, so OMPL's
// process-global seed never matters.
class CorridorSampler : public ob::StateSampler {
 public:
  CorridorSampler(const ob::StateSpace* space, const Corridor& corridor, double yaw_weight, std::uint_fast32_t seed)
      : ob::StateSampler(space), corridor_(corridor), yaw_weight_(yaw_weight) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const Point2 p = corridor_.sample(rng_);
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(p.x_m, p.y_m);
    s->setYaw(rng_.uniformReal(-kPi, kPi));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.uniformReal(-distance, distance), n->getY() + rng_.uniformReal(-distance, distance));
    s->setYaw(n->getYaw() + rng_.uniformReal(-distance, distance) / yaw_weight_);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto* n = mean->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.gaussian(0.0, stddev), n->getY() + rng_.gaussian(0.0, stddev));
    s->setYaw(n->getYaw() + rng_.gaussian(0.0, stddev) / yaw_weight_);
    space_->enforceBounds(state);
  }

 private:
  const Corridor& corridor_;
  double yaw_weight_;
};

// PathSimplifier draws random vertex pairs from its own RNG; re-seed it.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

Waypoint to_waypoint(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void set_state(ob::State* state, const Waypoint& w) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(w.x_m, w.y_m);
  s->setYaw(wrap_angle_so2_rad(w.yaw_rad));
}

}  // namespace

double motion_step_m(const OccupancyGrid& grid) { return 0.5 * std::min(grid.resolution_m, 0.1); }

FootprintChecker planning_checker(const ClearanceField& field, const RobotFootprint& footprint) {
  return FootprintChecker(field, footprint, 0.5 * motion_step_m(field.grid()));
}

std::vector<Waypoint> free_headings(const FootprintChecker& checker, Point2 p, double preferred_yaw_rad, int count) {
  std::vector<Waypoint> out;
  if (count < 1) return out;
  const double step = 2.0 * kPi / count;
  for (int k = 0; k < count; ++k) {
    const int offset = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
    const Waypoint pose{p.x_m, p.y_m, wrap_angle_so2_rad(preferred_yaw_rad + offset * step)};
    if (checker.is_free(pose)) out.push_back(pose);
  }
  return out;
}

Se2Result plan_se2(const FootprintChecker& checker, const Se2Problem& problem, std::uint64_t seed,
                   const Se2PlanOptions& options) {
  silence_ompl();
  Se2Result result;
  std::vector<Waypoint> starts, goals;
  for (const auto& s : problem.starts)
    if (checker.is_free(s)) starts.push_back(s);
  for (const auto& g : problem.goals)
    if (checker.is_free(g)) goals.push_back(g);
  if (starts.empty()) {
    result.status = Se2Status::kNoValidStart;
    return result;
  }
  if (goals.empty()) {
    result.status = Se2Status::kNoValidGoal;
    return result;
  }
  std::vector<Point2> guide = problem.guide;
  if (guide.empty()) guide = {{starts.front().x_m, starts.front().y_m}, {goals.front().x_m, goals.front().y_m}};
  const double half_width = std::max(options.corridor_half_width_m, 1e-3);
  const Corridor corridor(guide, half_width);

  auto space = std::make_shared<ob::SE2StateSpace>();
  double x0, y0, x1, y1;
  corridor.bounds(x0, y0, x1, y1);
  for (const auto* set : {&starts, &goals}) {
    for (const Waypoint& w : *set) {
      x0 = std::min(x0, w.x_m);
      x1 = std::max(x1, w.x_m);
      y0 = std::min(y0, w.y_m);
      y1 = std::max(y1, w.y_m);
    }
  }
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, x0);
  bounds.setHigh(0, x1);
  bounds.setLow(1, y0);
  bounds.setHigh(1, y1);
  space->setBounds(bounds);
  // Weight yaw by the body's reach: the SE(2) distance then bounds how far
  // any point of the body moves, in metres.
  const double yaw_weight = std::max(checker.reach_m(), 1e-3);
  space->setSubspaceWeight(1, yaw_weight);
  auto sampler_streams = std::make_shared<std::uint64_t>(0);
  space->setStateSamplerAllocator([&corridor, yaw_weight, seed, sampler_streams](const ob::StateSpace* s) {
    return std::make_shared<CorridorSampler>(s, corridor, yaw_weight, ompl_seed(seed, ++*sampler_streams));
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker, &corridor, &starts, &goals](const ob::State* state) {
    const Waypoint w = to_waypoint(state);
    if (!corridor.contains(w.x_m, w.y_m)) {
      // Start and goal poses may lie outside the corridor (a route's ends).
      auto same = [&](const Waypoint& o) { return o.x_m == w.x_m && o.y_m == w.y_m; };
      if (std::none_of(starts.begin(), starts.end(), same) && std::none_of(goals.begin(), goals.end(), same)) {
        return false;
      }
    }
    return checker.is_free(w);
  });
  si->setStateValidityCheckingResolution(motion_step_m(checker.field().grid()) / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
  set_state(a.get(), starts.front());
  set_state(b.get(), goals.front());
  auto finish = [&](const og::PathGeometric& path) {
    result.status = Se2Status::kSolved;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) result.waypoints.push_back(to_waypoint(path.getState(i)));
    result.length_m = waypoints_length_m(result.waypoints);
  };
  if (si->checkMotion(a.get(), b.get())) {  // the direct motion needs no search
    og::PathGeometric direct(si, a.get(), b.get());
    finish(direct);
    return result;
  }

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  for (const Waypoint& s : starts) {
    ob::ScopedState<ob::SE2StateSpace> st(space);
    set_state(st.get(), s);
    pdef->addStartState(st);
  }
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (const Waypoint& g : goals) {
    ob::ScopedState<ob::SE2StateSpace> st(space);
    set_state(st.get(), g);
    goal->addState(st);
  }
  pdef->setGoal(goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options.range_m > 0.0 ? options.range_m : std::max(0.5, half_width));
  planner->setProblemDefinition(pdef);
  planner->setup();

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.time_cap_s);
  int calls = 0;
  bool capped = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (++calls > options.max_iterations) return true;
    if (std::chrono::steady_clock::now() > deadline) capped = true;
    return capped;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  result.iterations = std::min(calls, options.max_iterations);
  result.time_capped = capped;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = Se2Status::kNoRoute;
    return result;
  }
  og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  if (options.simplify) {
    SeededSimplifier simplifier(si, ompl_seed(seed, 1000));
    og::PathGeometric before = path;
    for (int round = 0; round < 3; ++round) {
      const bool reduced = simplifier.reduceVertices(path);
      const bool shortcut = simplifier.shortcutPath(path);
      if (!reduced && !shortcut) break;
    }
    simplifier.collapseCloseVertices(path);
    if (options.smooth) simplifier.smoothBSpline(path, 3, path.length() / 100.0);
    if (!path.check()) path = before;  // smoothing keeps validity; this only guards it
  }
  finish(path);
  return result;
}

}  // namespace foresight
