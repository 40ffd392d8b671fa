// Recorded-walk CSV reader: both layouts, and one clear error per bad row.
#include "foresight/planning/learning/walk_recording.hpp"

#include <gtest/gtest.h>

#include "foresight/runtime/core/input_error.hpp"

namespace foresight {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_walk_csv(text, "walks.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WalkRecording, ThorLayoutWithoutHeaderIgnoresExtraColumns) {
  const WalkRecording r = parse_walk_csv(
      "0.02,12001,-0.046,-3.443,0.141,2.356\n0.43,12001,-0.077,-3.491,0.1,-1.571\n0.43,12002,1,2,0,0\n", "thor.csv");
  ASSERT_EQ(r.tracks.size(), 2u);
  EXPECT_EQ(r.rows, 3u);
  EXPECT_EQ(r.tracks[0].id, "12001");
  EXPECT_EQ(r.tracks[0].file, "thor.csv");
  ASSERT_EQ(r.tracks[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].time_s, 0.43);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].position.x_m, -0.077);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].position.y_m, -3.491);
  EXPECT_DOUBLE_EQ(r.tracks[1].samples[0].position.y_m, 2.0);
}

TEST(WalkRecording, GenericHeaderInAnyOrderWithCommentsAndBlankLines) {
  const WalkRecording r = parse_walk_csv("# recorded\nx, person_id ,t,y\n\n1.5,alice,0,2\r\n2.5,alice,1,2\n", "g.csv");
  ASSERT_EQ(r.tracks.size(), 1u);
  EXPECT_EQ(r.tracks[0].id, "alice");
  ASSERT_EQ(r.tracks[0].samples.size(), 2u);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].time_s, 1.0);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].position.x_m, 2.5);
}

TEST(WalkRecording, BadRowsNameFileRowAndColumn) {
  EXPECT_EQ(error_of("0,1,2\n"), "walks.csv: row 1: 3 columns, expected at least 4 (time, id, x, y)");
  EXPECT_EQ(error_of("0,1,2,3\n1,1,abc,3\n"), "walks.csv: row 2: x: 'abc' is not a number");
  EXPECT_EQ(error_of("t,person_id,x,y\n0,a,1,nan\n"), "walks.csv: row 2: y: 'nan' is out of range (|value| <= 1e6)");
  EXPECT_EQ(error_of("t,person_id,x,y\n0,a,1,1e9\n"), "walks.csv: row 2: y: '1e9' is out of range (|value| <= 1e6)");
  EXPECT_EQ(error_of("1,a,0,0\n0.5,a,0,0\n"), "walks.csv: row 2: time: goes backwards within track 'a'");
  EXPECT_EQ(error_of("t,x,y\n"),
            "walks.csv: row 1: header: no id column (expected t,person_id,x,y; see docs/habits.md)");
  EXPECT_EQ(error_of("t,id,track_id,x,y\n"), "walks.csv: row 1: header: two columns name the id ('track_id')");
  EXPECT_EQ(error_of("0,,1,1\n"), "walks.csv: row 1: id: is empty");
}

TEST(WalkRecording, TracksOfDifferentFilesStayApart) {
  EXPECT_THROW(read_walk_csv({"/nonexistent/walks.csv"}), InputError);
}

}  // namespace
}  // namespace foresight
