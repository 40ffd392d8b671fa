#include "foresight/runtime/robot/loop_state.hpp"

#include <gtest/gtest.h>

#include <string>

namespace foresight::robot {
namespace {

TEST(LoopStateTest, JsonNamesEveryField) {
  LoopState s;
  s.session = SessionKind::kFollow;
  s.kind = DecisionKind::kMove;
  s.mode = SessionMode::kFollowing;
  s.found = true;
  s.person_visible = true;
  s.stamp_s = 1012.9;
  s.elapsed_s = 12.25;
  s.step = 8;
  s.steps_taken = 9;
  s.robot_node = NodeId(3);
  s.person = Point2{1.5, -2.0};
  s.rejected.add(RejectedInput::kUnknownFrame);
  s.rejected.add(RejectedInput::kNonFinite);
  s.rejected.add(RejectedInput::kNonFinite);
  s.timing.add(0.004, 0.003, true);
  s.timing.add(0.0005, 0.0, false);
  EXPECT_EQ(to_json(s),
            "{\"session\": \"follow\", \"mode\": \"following\", \"kind\": \"move\", \"finished\": false, "
            "\"reason\": \"\", \"found\": true, \"person_visible\": true, \"stamp_s\": 1012.900000, "
            "\"elapsed_s\": 12.250, \"step\": 8, "
            "\"steps_taken\": 9, \"resets\": 0, \"silent_steps\": 0, \"robot_node\": 3, \"target_node\": -1, "
            "\"person\": [1.500, -2.000], "
            "\"rejected\": {\"unknown_frame\": 1, \"non_finite\": 2, \"stale_transform\": 0, \"time_backwards\": 0, "
            "\"outside_map\": 0, \"refused_by_session\": 0}, \"rejected_total\": 3, \"cycle\": {\"count\": 2, "
            "\"steps\": 1, \"overhead_mean_ms\": 0.7500, \"overhead_p99_ms\": 1.0000, \"overhead_max_ms\": 1.0000, "
            "\"step_mean_ms\": 3.0000, "
            "\"step_max_ms\": 3.0000}}");
}

// The 99th percentile lies in the bin of the 99th of 100 cycles: 98 cycles of
// 0.1 ms and two of 2 ms put it in the bin that ends at 2.05 ms, capped at the
// maximum.
TEST(LoopStateTest, TheOverheadQuantileComesFromItsBins) {
  CycleTiming t;
  EXPECT_EQ(t.overhead_quantile_s(0.99), 0.0);
  for (int i = 0; i < 98; ++i) t.add(0.0001, 0.0, false);
  t.add(0.002, 0.0, false);
  t.add(0.002, 0.0, false);
  EXPECT_DOUBLE_EQ(t.overhead_quantile_s(0.99), 0.002);
  EXPECT_NEAR(t.overhead_quantile_s(0.5), 0.00015, 1e-12);  // the bin [100, 150) us
  t.add(0.5, 0.0, false);                                   // beyond the bins
  EXPECT_DOUBLE_EQ(t.overhead_quantile_s(1.0), 0.5);
}

TEST(LoopStateTest, AGiveUpCarriesItsReason) {
  LoopState s;
  s.finished = true;
  s.reason = GiveUpReason::kTimeLimit;
  const std::string json = to_json(s);
  EXPECT_NE(json.find("\"finished\": true"), std::string::npos);
  EXPECT_NE(json.find("\"reason\": \"time_limit\""), std::string::npos);
  EXPECT_NE(json.find("\"person\": null"), std::string::npos);
}

}  // namespace
}  // namespace foresight::robot
