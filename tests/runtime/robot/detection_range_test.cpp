#include "foresight/runtime/robot/detection_range.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/core/session_error.hpp"
#include "foresight/runtime/robot/loop_simulation.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::robot {
namespace {

// Cutting a map compiled for 10 m to 3 m gives the map built for 3 m: the same
// visibility and FOV sets (the loop map derives them as the compiler does).
TEST(DetectionRangeTest, ACutMapIsTheMapBuiltForThatRange) {
  const CompiledMap wide = test::loop_map(10.0);
  const CompiledMap narrow = test::loop_map(3.0);
  const CompiledMap cut = with_detection_range(wide, 3.0);
  EXPECT_EQ(cut.parameters.robot.range_m, 3.0);
  ASSERT_EQ(cut.visible_nodes.size(), narrow.visible_nodes.size());
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < cut.visible_nodes.size(); ++k) {
    EXPECT_EQ(cut.visible_nodes[k], narrow.visible_nodes[k]) << "node " << k;
    dropped += wide.visible_nodes[k].size() - cut.visible_nodes[k].size();
  }
  EXPECT_GT(dropped, 0u);
  EXPECT_EQ(cut.fov_nodes, narrow.fov_nodes);
}

TEST(DetectionRangeTest, TheDefaultIsAtMostTheMapsRange) {
  EXPECT_EQ(effective_detection_range_m(test::loop_map(10.0), std::nullopt), kDefaultDetectionRangeM);
  EXPECT_EQ(effective_detection_range_m(test::loop_map(1.5), std::nullopt), 1.5);
  EXPECT_EQ(effective_detection_range_m(test::loop_map(10.0), 7.5), 7.5);
  EXPECT_THROW(effective_detection_range_m(test::loop_map(10.0), 12.0), SessionError);
  EXPECT_THROW(effective_detection_range_m(test::loop_map(10.0), 0.0), SessionError);
}

// Why the session must plan for the detector it has: on the loop map a
// search planned for 10 m with a 3 m detector misses people it finds when
// planned for 3 m.
TEST(DetectionRangeTest, PlanningForTheDetectorsRangeFindsMore) {
  const CompiledMap m = test::loop_map(10.0, 0.3, 0.5);
  int found_planned_far = 0, found_planned_near = 0, episodes = 0;
  for (const Destination& at : m.destinations) {
    for (const Destination& from : m.destinations) {
      if (at.node == from.node) continue;
      ++episodes;
      const Point2 s = m.nodes[from.node.index()].position;
      for (double range_m : {10.0, 3.0}) {
        RobotLoopOptions o;
        o.detection_range_m = range_m;
        o.max_duration_s = 300.0;
        RobotLoop loop = RobotLoop::create(m, o);
        const bool found = run_loop_episode(loop, {s.x_m, s.y_m, 0.0}, m.nodes[at.node.index()].position, 320.0).found;
        (range_m == 3.0 ? found_planned_near : found_planned_far) += found ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(found_planned_near, episodes);
  EXPECT_LT(found_planned_far, found_planned_near);
}

}  // namespace
}  // namespace foresight::robot
