#include "foresight/runtime/core/observation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/session_error.hpp"

namespace foresight {
namespace {

// A 4 x 3 m grid from (-1, -1), two nodes.
CompiledMap small_map() {
  CompiledMap m;
  m.grid.width_cells = 8;
  m.grid.height_cells = 6;
  m.grid.resolution_m = 0.5;
  m.grid.origin_x_m = -1.0;
  m.grid.origin_y_m = -1.0;
  m.grid.cells.assign(48, CellState::kFree);
  m.nodes.resize(2);
  return m;
}

Observation at(double x_m, double y_m, double elapsed_s) {
  Observation o;
  o.pose = {x_m, y_m, 0.0};
  o.elapsed_s = elapsed_s;
  return o;
}

// The error check_observation throws, or an empty one when it accepts.
SessionError refusal(const Observation& o, std::optional<double> previous = std::nullopt) {
  try {
    check_observation(o, small_map(), "TestSession", previous);
  } catch (const SessionError& e) {
    return e;
  }
  return SessionError("", "", "");
}

TEST(CheckObservation, AcceptsAPlainObservation) {
  Observation o = at(0.5, 0.5, 3.0);
  o.person = Point2{2.9, 1.9};
  o.observed_nodes = std::vector<NodeId>{NodeId(0), NodeId(1)};
  EXPECT_NO_THROW(check_observation(o, small_map(), "TestSession", 3.0));
  EXPECT_NO_THROW(check_observation(o, small_map(), "TestSession", 3.0 + 1e-10)) << "1 ns of jitter";
}

TEST(CheckObservation, NamesTheFieldAndTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(at(nan, 0.0, 0.0)).field(), "observation.pose.x_m");
  EXPECT_EQ(refusal(at(0.0, inf, 0.0)).field(), "observation.pose.y_m");
  Observation heading = at(0.0, 0.0, 0.0);
  heading.pose.heading_rad = -inf;
  EXPECT_EQ(refusal(heading).field(), "observation.pose.heading_rad");
  EXPECT_EQ(refusal(at(0.0, 0.0, nan)).field(), "observation.elapsed_s");
  EXPECT_EQ(refusal(at(0.0, 0.0, -1.0)).field(), "observation.elapsed_s");

  const SessionError nan_pose = refusal(at(nan, 0.0, 0.0));
  EXPECT_EQ(std::string(nan_pose.what()), "TestSession: observation.pose.x_m: nan is not finite");
  EXPECT_EQ(nan_pose.session(), "TestSession");

  const SessionError backwards = refusal(at(0.0, 0.0, 1.5), 4.5);
  EXPECT_EQ(backwards.field(), "observation.elapsed_s");
  EXPECT_NE(std::string(backwards.what()).find("1.5 is before the previous observation's 4.5"), std::string::npos)
      << backwards.what();
}

TEST(CheckObservation, RefusesAPersonOffTheMapAndUnknownNodes) {
  Observation outside = at(0.0, 0.0, 0.0);
  outside.person = Point2{3.1, 0.0};  // the grid ends at x = 3
  const SessionError e = refusal(outside);
  EXPECT_EQ(e.field(), "observation.person");
  EXPECT_NE(std::string(e.what()).find("(3.1, 0) is outside the map"), std::string::npos) << e.what();
  Observation below = at(0.0, 0.0, 0.0);
  below.person = Point2{0.0, -1.01};
  EXPECT_EQ(refusal(below).field(), "observation.person");
  Observation nan_person = at(0.0, 0.0, 0.0);
  nan_person.person = Point2{0.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_EQ(refusal(nan_person).field(), "observation.person.y_m");

  Observation nodes = at(0.0, 0.0, 0.0);
  nodes.observed_nodes = std::vector<NodeId>{NodeId(1), NodeId(2)};
  const SessionError unknown = refusal(nodes);
  EXPECT_EQ(unknown.field(), "observation.observed_nodes[1]");
  EXPECT_NE(std::string(unknown.what()).find("node 2 is not on the map (2 nodes)"), std::string::npos);
  nodes.observed_nodes = std::vector<NodeId>{NodeId()};
  EXPECT_EQ(refusal(nodes).field(), "observation.observed_nodes[0]");
}

TEST(SessionErrorTest, IsAStandardInvalidArgument) {
  try {
    throw SessionError("FollowSession", "options.lost_after_s", "must be > 0");
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "FollowSession: options.lost_after_s: must be > 0");
  }
}

TEST(GiveUpReasonTest, HasStableNames) {
  EXPECT_STREQ(to_string(GiveUpReason::kNone), "");
  EXPECT_STREQ(to_string(GiveUpReason::kTimeLimit), "time_limit");
  EXPECT_STREQ(to_string(GiveUpReason::kPersonLost), "person_lost");
}

}  // namespace
}  // namespace foresight
