#include "foresight/runtime/robot/robot_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/polyline.hpp"
#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/robot/detection_range.hpp"
#include "foresight/runtime/robot/loop_simulation.hpp"
#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/sim/fov_sensor.hpp"
#include "runtime/assist/assist_test_support.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::robot {
namespace {

constexpr double kCycleS = 0.1;  // a 10 Hz loop

// A loop with the map's own detection range, so it runs the map as given.
RobotLoopOptions options_for(SessionKind kind, double range_m = 10.0) {
  RobotLoopOptions o;
  o.session = kind;
  o.detection_range_m = range_m;
  return o;
}

RobotPose at_node(const CompiledMap& m, int node, double heading_rad = 0.0) {
  const Point2 p = m.nodes[static_cast<std::size_t>(node)].position;
  return {p.x_m, p.y_m, heading_rad};
}

// Standing still without a detector (silence is "did not look"): 30 s at
// 10 Hz are 21 steps (0, 1.5, ..., 30 s), and the belief is the prior
// predicted once per step, exactly as a session stepped once per step by
// hand with nothing looked at.
TEST(RobotLoopTest, StepsOncePerStepAtTenHertz) {
  const CompiledMap m = test::loop_map();
  RobotLoopOptions options = options_for(SessionKind::kSearch);
  options.no_detections_means_nobody = false;
  RobotLoop loop = RobotLoop::create(m, options);
  search::SearchSession by_hand = search::SearchSession::create(m);
  const RobotPose pose = at_node(m, 0);
  int stepped = 0;
  for (int k = 0; k <= 300; ++k) {
    const double now_s = 1000.0 + k * kCycleS;
    loop.add_pose(now_s, pose);
    const LoopOutput out = loop.tick(now_s);
    ASSERT_TRUE(out.has_pose);
    if (!out.stepped) continue;
    Observation o;
    o.pose = pose;
    o.elapsed_s = stepped * loop.step_seconds();
    o.rotated_last_step = by_hand.last_decision().kind == DecisionKind::kObserve;
    o.observed_nodes = std::vector<NodeId>{};
    const Decision d = by_hand.step(o);
    EXPECT_EQ(loop.decision().kind, d.kind) << "step " << stepped;
    EXPECT_EQ(loop.decision().step, d.step);
    ++stepped;
  }
  EXPECT_EQ(stepped, 21);
  EXPECT_EQ(loop.state().steps_taken, 21u);
  EXPECT_EQ(loop.state().silent_steps, 21u);
  EXPECT_EQ(loop.decision().step, 20);
  EXPECT_NEAR(loop.state().elapsed_s, 30.0, 1e-6);
  EXPECT_EQ(loop.state().stamp_s, 1000.0 + 300 * kCycleS);  // the last tick's time
  const BeliefSnapshot b = loop.belief();
  ASSERT_EQ(b.node_probability.size(), m.node_count());
  for (std::size_t i = 0; i < m.node_count(); ++i)
    EXPECT_EQ(b.node_probability[i], by_hand.belief()[static_cast<Eigen::Index>(i)]);
}

// Ten looks per step from one pose are one negative observation of the
// camera cone per step: the loop's decisions and belief are those of a
// session stepped by hand with the cone's nodes. A detector that says
// nothing when it sees nobody gives the same (no_detections_means_nobody).
TEST(RobotLoopTest, TheLooksOfAPeriodAreOneObservation) {
  const CompiledMap m = test::loop_map();
  const RobotPose pose = at_node(m, 3, kPi / 2);  // looking up the cross corridor
  const std::vector<NodeId> cone = sim::nodes_in_view(pose, {}, m, sim::ViewMode::kCone);
  ASSERT_FALSE(cone.empty());
  for (bool silent : {false, true}) {
    RobotLoop loop = RobotLoop::create(m, options_for(SessionKind::kSearch));
    search::SearchSession by_hand = search::SearchSession::create(m);
    int stepped = 0;
    for (int k = 0; k < 150; ++k) {
      const double now_s = k * kCycleS;
      loop.add_pose(now_s, pose);
      if (!silent) loop.add_detections(now_s, pose, {});
      if (!loop.tick(now_s).stepped) continue;
      Observation o;
      o.pose = pose;
      o.elapsed_s = stepped * loop.step_seconds();
      o.rotated_last_step = by_hand.last_decision().kind == DecisionKind::kObserve;
      o.observed_nodes = cone;
      const Decision d = by_hand.step(o);
      EXPECT_EQ(loop.decision().kind, d.kind);
      EXPECT_EQ(loop.decision().target_node, d.target_node);
      ++stepped;
    }
    EXPECT_EQ(stepped, 10);
    EXPECT_EQ(loop.state().silent_steps, silent ? 10u : 0u);
    const BeliefSnapshot b = loop.belief();
    for (std::size_t i = 0; i < m.node_count(); ++i)
      EXPECT_EQ(b.node_probability[i], by_hand.belief()[static_cast<Eigen::Index>(i)]) << (silent ? "silent" : "");
  }
}

// Between steps the path is the decision's, from where the robot now stands.
TEST(RobotLoopTest, BetweenStepsThePathStartsAtTheRobot) {
  const CompiledMap m = test::loop_map();
  RobotLoopOptions o = options_for(SessionKind::kSearch);
  o.selector = search::SelectorKind::kGreedy;
  RobotLoop loop = RobotLoop::create(m, o);
  RobotPose pose = at_node(m, 0);
  bool checked = false;
  for (int k = 0; k < 600 && !checked; ++k) {
    const double now_s = k * kCycleS;
    loop.add_pose(now_s, pose);
    loop.add_detections(now_s, pose, {});
    const LoopOutput out = loop.tick(now_s);
    const Decision& d = loop.decision();
    ASSERT_FALSE(out.path.empty());
    EXPECT_NEAR(out.path.front().x_m, pose.x_m, 1e-12);
    EXPECT_NEAR(out.path.front().y_m, pose.y_m, 1e-12);
    if (!out.stepped && d.kind == DecisionKind::kMove && out.path.size() >= 2) {
      EXPECT_LE(polyline_length_m(out.path), polyline_length_m(d.path) + 1e-9);
      EXPECT_NEAR(out.path.back().x_m, d.path.back().x_m, 1e-12);
      ASSERT_TRUE(out.goal.has_value());
      EXPECT_NEAR(out.goal->x_m, d.path.back().x_m, 1e-12);
      checked = polyline_length_m(out.path) < polyline_length_m(d.path) - 0.5;
    }
    pose = drive_one_cycle(pose, out, {});
  }
  EXPECT_TRUE(checked) << "never drove half a metre of a decision's path between steps";
}

// The search with a 3 m all-round detector (the ROS test's client): with the
// default detection range every destination's standing person is found from
// every corner, by a robot that turns when told and by one that never turns
// (its observe steps are spent standing, and the plan goes on).
TEST(RobotLoopTest, FindsAStandingPersonWithAShortSightedDetector) {
  const CompiledMap m = test::loop_map();
  for (bool turns : {true, false}) {
    SimulatedRobotOptions robot;
    robot.turns = turns;
    for (const Destination& at : m.destinations) {
      for (int start : {0, 6, 10, 16}) {
        if (start == at.node.value) continue;
        RobotLoopOptions o;
        o.max_duration_s = 600.0;
        RobotLoop loop = RobotLoop::create(m, o);
        EXPECT_EQ(loop.detection_range_m(), kDefaultDetectionRangeM);
        const LoopEpisodeResult r =
            run_loop_episode(loop, at_node(m, start), m.nodes[at.node.index()].position, 700.0, robot);
        EXPECT_TRUE(r.found) << at.name << " from " << start << (turns ? "" : " without turning");
        EXPECT_LT(r.elapsed_s, 600.0);
      }
    }
  }
}

// On a rotated map (nav2's origin yaw) "outside the map" means outside the
// turned grid, not outside its unturned bounds.
TEST(RobotLoopTest, OutsideTheMapMeansOutsideTheTurnedGrid) {
  CompiledMap m = test::loop_map();
  OccupancyGrid& g = m.grid;
  g.origin_yaw_rad = kPi / 2.0;  // the grid now lies to the left of its origin corner
  const Point2 inside = g.to_world({g.origin_x_m + 0.5 * g.width_m(), g.origin_y_m + 0.5 * g.height_m()});
  const Point2 unturned_only{g.origin_x_m + 0.5 * g.width_m(), g.origin_y_m + 0.5 * g.height_m()};
  ASSERT_TRUE(g.in_bounds(g.cell_of(inside).x, g.cell_of(inside).y));
  ASSERT_FALSE(g.in_bounds(g.cell_of(unturned_only).x, g.cell_of(unturned_only).y));
  RobotLoop loop = RobotLoop::create(m, options_for(SessionKind::kSearch));
  const RobotPose pose{inside.x_m, inside.y_m, 0.0};
  loop.add_pose(0.0, pose);
  ASSERT_TRUE(loop.tick(0.0).stepped);
  loop.add_detections(0.1, pose, {{inside.x_m, inside.y_m}, {unturned_only.x_m, unturned_only.y_m}});
  EXPECT_EQ(loop.state().rejected[RejectedInput::kOutsideMap], 1u);
}

TEST(RobotLoopTest, BadInputIsCountedAndDropped) {
  const CompiledMap m = test::loop_map();
  RobotLoop loop = RobotLoop::create(m, options_for(SessionKind::kSearch));
  const RobotPose pose = at_node(m, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  loop.add_pose(0.0, {nan, 1.0, 0.0});
  EXPECT_FALSE(loop.tick(0.0).has_pose);  // no pose yet: waits, counts nothing else
  loop.add_pose(0.0, pose);
  ASSERT_TRUE(loop.tick(0.0).stepped);
  loop.add_detections(0.1, pose, {{nan, 2.0}});                  // a NaN detection: the whole message
  loop.add_detections(0.2, pose, {{-50.0, 2.0}, {1.0e9, 1.0}});  // outside the map, one by one
  loop.add_detections(0.3, {1.0, std::numeric_limits<double>::infinity(), 0.0}, {});
  loop.reject(RejectedInput::kUnknownFrame);  // the shell's own refusal
  const RejectedInputCounts& r = loop.state().rejected;
  EXPECT_EQ(r[RejectedInput::kNonFinite], 3u);
  EXPECT_EQ(r[RejectedInput::kOutsideMap], 2u);
  EXPECT_EQ(r[RejectedInput::kUnknownFrame], 1u);
  // The outside-map message still was a look, but saw nobody: the search goes on.
  loop.add_pose(1.5, pose);
  ASSERT_TRUE(loop.tick(1.5).stepped);
  EXPECT_FALSE(loop.state().finished);
  // A pose older than a second: no step on it.
  EXPECT_FALSE(loop.tick(3.0).has_pose);
  EXPECT_EQ(r[RejectedInput::kStaleTransform], 1u);
  EXPECT_EQ(loop.state().steps_taken, 2u);
  // The clock jumps back (a bag restarting): counted, and elapsed_s goes on from where it was.
  const double before_s = loop.state().elapsed_s;
  EXPECT_FALSE(loop.tick(0.5).has_pose);
  EXPECT_EQ(r[RejectedInput::kTimeBackwards], 1u);
  for (int k = 0; k <= 30; ++k) {
    const double now_s = 0.6 + k * kCycleS;
    loop.add_pose(now_s, pose);
    loop.tick(now_s);
    EXPECT_GE(loop.state().elapsed_s, before_s);
  }
  EXPECT_EQ(loop.state().steps_taken, 5u);  // at elapsed 3.1 (catching up), 4.5 and 6.0
  EXPECT_EQ(r[RejectedInput::kRefusedBySession], 0u);
  EXPECT_EQ(r.total(), 8u);
  EXPECT_NE(to_json(loop.state()).find("\"rejected_total\": 8"), std::string::npos);
}

// Following without a policy: the session starts at the first detection,
// the path stops standoff_m short of the person, and after lost_after_s
// without a detection it gives up.
TEST(RobotLoopTest, FollowingStopsShortOfThePersonAndGivesUpWhenLost) {
  const CompiledMap m = test::loop_map();
  RobotLoopOptions o = options_for(SessionKind::kFollow);
  o.standoff_m = 1.0;
  o.lost_after_s = 6.0;
  RobotLoop loop = RobotLoop::create(m, o);
  const RobotPose pose = at_node(m, 0);
  loop.add_pose(0.0, pose);
  EXPECT_EQ(loop.tick(0.0).path.size(), 1u);  // nobody to follow yet
  EXPECT_EQ(loop.decision().kind, DecisionKind::kWait);
  const Point2 person{3.5, 1.5};  // 2 m ahead along the bottom corridor, past node 1
  bool moved = false;
  for (int k = 1; k < 400 && !loop.state().finished; ++k) {
    const double now_s = k * kCycleS;
    loop.add_pose(now_s, pose);
    if (now_s < 10.0) loop.add_detections(now_s, pose, {person});
    const LoopOutput out = loop.tick(now_s);
    if (loop.decision().kind == DecisionKind::kMove && loop.decision().person_position) {
      ASSERT_GE(out.path.size(), 1u);
      EXPECT_GE(distance_m(out.path.back(), person), 1.0 - 1e-9);
      moved = moved || out.path.size() >= 2;
    }
  }
  EXPECT_TRUE(loop.state().found);
  EXPECT_TRUE(moved);
  EXPECT_TRUE(loop.state().finished);
  EXPECT_EQ(loop.state().reason, GiveUpReason::kPersonLost);
  EXPECT_EQ(loop.state().mode, SessionMode::kFollowing);
  EXPECT_NEAR(loop.state().elapsed_s, 16.5, 1e-6);  // 6 s after the last step with a detection (10.5 s)
}

// An observation the session refuses (following from a pose off the free
// space, before the robot has been on the graph) is counted, its step spent,
// and the loop goes on.
TEST(RobotLoopTest, ARefusedObservationIsCountedAndTheLoopGoesOn) {
  const CompiledMap m = test::loop_map();
  RobotLoop loop = RobotLoop::create(m, options_for(SessionKind::kFollow));
  const RobotPose in_the_wall{4.0, 4.0, 0.0};  // inside the left block
  ASSERT_FALSE(m.node_at(in_the_wall.x_m, in_the_wall.y_m).valid());
  const Point2 person = m.nodes[1].position;
  loop.add_pose(0.0, in_the_wall);
  loop.add_detections(0.0, in_the_wall, {person});
  EXPECT_TRUE(loop.tick(0.0).stepped);
  EXPECT_EQ(loop.state().rejected[RejectedInput::kRefusedBySession], 1u);
  EXPECT_EQ(loop.state().steps_taken, 0u);
  const RobotPose on_the_floor = at_node(m, 0);
  loop.add_pose(1.5, on_the_floor);
  loop.add_detections(1.5, on_the_floor, {person});
  EXPECT_TRUE(loop.tick(1.5).stepped);
  EXPECT_EQ(loop.state().steps_taken, 1u);
  EXPECT_TRUE(loop.state().found);
  EXPECT_EQ(loop.state().rejected.total(), 1u);
}

// Find, follow, find again through the loop: the search finds the person,
// the session follows, and once the person has been gone for lost_after_s
// it searches again; the belief shown switches from nodes to particles and
// back.
TEST(RobotLoopTest, AssistFindsFollowsAndSearchesAgain) {
  const CompiledMap m = test::assist_loop_map();
  RobotLoopOptions o = options_for(SessionKind::kAssist, 3.0);
  o.lost_after_s = 6.0;
  RobotLoop loop = RobotLoop::create(m, o, std::make_shared<const QTableFile>(test::flat_tables(m)));
  EXPECT_FALSE(loop.belief().node_probability.empty());
  RobotPose pose = at_node(m, 0);
  const Point2 person = m.nodes[10].position;
  bool followed = false, refinding = false;
  double followed_at_s = 0.0;
  for (int k = 0; k < 6000 && !refinding; ++k) {
    const double now_s = k * kCycleS;
    loop.add_pose(now_s, pose);
    const bool present = !followed || now_s < followed_at_s + 15.0;  // then the person leaves unseen
    std::vector<Point2> seen;
    if (present && distance_m(pose.position(), person) <= 3.0) seen.push_back(person);
    loop.add_detections(now_s, pose, seen);
    const LoopOutput out = loop.tick(now_s);
    if (loop.state().mode == SessionMode::kFollowing && !followed) {
      followed = true;
      followed_at_s = now_s;
      EXPECT_FALSE(loop.belief().particles.empty());
      EXPECT_TRUE(loop.belief().node_probability.empty());
    }
    refinding = followed && loop.state().mode == SessionMode::kRefinding;
    pose = drive_one_cycle(pose, out, {});
  }
  EXPECT_TRUE(followed);
  EXPECT_TRUE(refinding);
  EXPECT_FALSE(loop.state().finished);
  EXPECT_FALSE(loop.belief().node_probability.empty());
  EXPECT_EQ(loop.state().rejected.total(), 0u);
}

TEST(RobotLoopTest, TimeLimitAndResetAndOptions) {
  const CompiledMap m = test::loop_map();
  RobotLoopOptions o = options_for(SessionKind::kSearch);
  o.max_duration_s = 10.0;
  RobotLoop loop = RobotLoop::create(m, o);
  const RobotPose pose = at_node(m, 0);
  for (int k = 0; k < 200 && !loop.state().finished; ++k) {
    loop.add_pose(k * kCycleS, pose);
    loop.tick(k * kCycleS);
  }
  EXPECT_TRUE(loop.state().finished);
  EXPECT_EQ(loop.state().reason, GiveUpReason::kTimeLimit);
  EXPECT_NEAR(loop.state().elapsed_s, 10.5, 1e-6);  // the first step at or after 10 s
  loop.reject(RejectedInput::kUnknownFrame);
  loop.reset();
  EXPECT_FALSE(loop.state().finished);
  EXPECT_EQ(loop.state().resets, 1u);
  EXPECT_EQ(loop.state().steps_taken, 0u);
  EXPECT_EQ(loop.state().rejected.total(), 1u);  // the counters stay
  loop.add_pose(50.0, pose);
  EXPECT_TRUE(loop.tick(50.0).stepped);
  EXPECT_EQ(loop.state().elapsed_s, 0.0);
  EXPECT_FALSE(loop.state().finished);

  RobotLoopOptions bad = options_for(SessionKind::kSearch);
  bad.standoff_m = -1.0;
  EXPECT_THROW(RobotLoop::create(m, bad), SessionError);
  bad = options_for(SessionKind::kAssist);  // needs Q-tables
  EXPECT_THROW(RobotLoop::create(m, bad), SessionError);
  bad = options_for(SessionKind::kSearch);
  bad.detection_range_m = 0.0;
  EXPECT_THROW(RobotLoop::create(m, bad), SessionError);

  SessionKind kind{};
  EXPECT_TRUE(parse_session_kind("assist", kind));
  EXPECT_EQ(kind, SessionKind::kAssist);
  EXPECT_FALSE(parse_session_kind("find", kind));
  search::SelectorKind selector{};
  EXPECT_TRUE(parse_selector_kind("one-step", selector));
  EXPECT_EQ(selector, search::SelectorKind::kOneStep);
  EXPECT_FALSE(parse_selector_kind("best", selector));
}

}  // namespace
}  // namespace foresight::robot
