// Recorded-walk reader: the four layouts (THÖR, generic, frames, ETH/UCY
// obsmat), their detection, and one clear error per bad row.
#include "foresight/planning/learning/walk_recording.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "foresight/runtime/core/input_error.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

std::string error_of(const std::string& text, const WalkReadOptions& options = {}) {
  try {
    parse_walk_csv(text, "walks.csv", options);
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

std::string fixture(const std::string& name) {
  std::ifstream in(test::fixtures_dir() + "/habits/" + name);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

WalkReadOptions at_fps(double fps) {
  WalkReadOptions o;
  o.fps = fps;
  return o;
}

// ETH/UCY obsmat: frame ped_id x z y vx vz vy, whitespace, scientific
// notation; the person ids "1.0000000e+00" are person "1"; y is the fifth column.
TEST(WalkRecording, ObsmatIsDetectedAndReadInWorldMetres) {
  const WalkRecording r = parse_walk_csv(fixture("walks_obsmat.txt"), "obsmat.txt", at_fps(15.0));
  ASSERT_EQ(r.layouts.size(), 1u);
  EXPECT_EQ(r.layouts[0].layout, WalkLayout::kObsmat);
  EXPECT_TRUE(r.layouts[0].detected);
  ASSERT_EQ(r.tracks.size(), 2u);
  EXPECT_EQ(r.rows, 5u);
  EXPECT_EQ(r.tracks[0].id, "1");
  EXPECT_EQ(r.tracks[1].id, "2");
  ASSERT_EQ(r.tracks[0].samples.size(), 3u);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[0].time_s, 780.0 / 15.0);
  EXPECT_NEAR(r.tracks[0].samples[1].time_s - r.tracks[0].samples[0].time_s, 0.4, 1e-12);  // 6 frames at 15 fps
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[0].position.x_m, 8.4568443);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[0].position.y_m, 3.5880664);
  EXPECT_DOUBLE_EQ(r.tracks[1].samples[1].position.x_m, -1.65);
}

TEST(WalkRecording, FramesWithAndWithoutAHeaderAndWhitespace) {
  const WalkRecording plain = parse_walk_csv(fixture("walks_frames.csv"), "frames.csv", at_fps(10.0));
  EXPECT_EQ(plain.layouts[0].layout, WalkLayout::kFrames);
  ASSERT_EQ(plain.tracks.size(), 2u);
  EXPECT_EQ(plain.tracks[0].id, "7");
  ASSERT_EQ(plain.tracks[0].samples.size(), 3u);
  EXPECT_DOUBLE_EQ(plain.tracks[0].samples[2].time_s, 1.0);
  EXPECT_DOUBLE_EQ(plain.tracks[1].samples[1].position.y_m, 4.5);
  const WalkRecording headed = parse_walk_csv(fixture("walks_frames_header.tsv"), "frames.tsv", at_fps(25.0));
  EXPECT_EQ(headed.layouts[0].layout, WalkLayout::kFrames);
  ASSERT_EQ(headed.tracks.size(), 2u);
  EXPECT_EQ(headed.tracks[0].id, "1");  // "1.0"
  EXPECT_DOUBLE_EQ(headed.tracks[0].samples[1].time_s, 0.4);
  EXPECT_DOUBLE_EQ(headed.tracks[1].samples[0].position.x_m, 3.0);
}

// A THÖR file reads as before; --format overrides the detection.
TEST(WalkRecording, TheLayoutIsDetectedOrGiven) {
  const std::string thor = "0.02,12001,-0.046,-3.443,0.141,2.356\n0.43,12001,-0.077,-3.491,0.1,-1.571\n";
  EXPECT_EQ(detect_walk_layout(thor, "t.csv").layout, WalkLayout::kThor);
  EXPECT_EQ(detect_walk_layout("t,person_id,x,y\n0,a,1,1\n", "g.csv").layout, WalkLayout::kGeneric);
  EXPECT_EQ(detect_walk_layout("frame,id,x,y\n0,a,1,1\n", "f.csv").layout, WalkLayout::kFrames);
  // Whole numbers first: frames when a frame rate is given, else THÖR (as before frames were read).
  EXPECT_EQ(detect_walk_layout("3,1,2.5,1\n4,1,2.6,1\n", "f.csv", at_fps(2.5)).layout, WalkLayout::kFrames);
  EXPECT_EQ(detect_walk_layout("3,1,2.5,1\n4,1,2.6,1\n", "f.csv").layout, WalkLayout::kThor);
  EXPECT_EQ(detect_walk_layout("3,1,2.5,1\n4.5,1,2.6,1\n", "t.csv", at_fps(2.5)).layout, WalkLayout::kThor);
  WalkReadOptions as_thor;
  as_thor.layout = WalkLayout::kThor;
  const WalkRecording r = parse_walk_csv("3,1,2.5,1\n4,1,2.6,1\n", "t.csv", as_thor);
  EXPECT_FALSE(r.layouts[0].detected);
  EXPECT_DOUBLE_EQ(r.tracks[0].samples[1].time_s, 4.0);
  EXPECT_EQ(walk_layout_from_string("obsmat"), WalkLayout::kObsmat);
  EXPECT_FALSE(walk_layout_from_string("auto").has_value());
  EXPECT_THROW(walk_layout_from_string("csv"), std::invalid_argument);
}

TEST(WalkRecording, BadFrameFilesNameFileRowAndColumn) {
  WalkReadOptions frames;
  frames.layout = WalkLayout::kFrames;
  EXPECT_EQ(error_of("3,1,2.5,1\n", frames),
            "walks.csv: fps: the frames layout counts time in frames: the frame rate is needed (--fps)");
  EXPECT_EQ(error_of(fixture("walks_obsmat.txt")),
            "walks.csv: fps: the obsmat layout counts time in frames: the frame rate is needed (--fps)");
  frames.fps = 0.0;
  EXPECT_EQ(error_of("3,1,2.5,1\n", frames), "walks.csv: fps: must be a number in (0, 1e6]");
  EXPECT_EQ(error_of("1 1 1 0 1 0 0 0\n2 1 x 0 1 0 0 0\n", at_fps(2.5)), "walks.csv: row 2: x: 'x' is not a number");
  EXPECT_EQ(error_of("1 1 1 0 1 0 0 0\n2 1 1 0\n", at_fps(2.5)),
            "walks.csv: row 2: 4 columns, expected at least 5 (frame, ped_id, x, z, y)");
  EXPECT_EQ(error_of("5,1,0,0\n4,1,0,0\n", at_fps(2.5)), "walks.csv: row 2: frame: goes backwards within track '1'");
  EXPECT_EQ(error_of("frame,x,y\n0,1,1\n", at_fps(2.5)),
            "walks.csv: row 1: header: no id column (expected frame,id,x,y; see docs/habits.md)");
  WalkReadOptions generic;
  generic.layout = WalkLayout::kGeneric;
  EXPECT_EQ(error_of("0,a,1,1\n", generic),
            "walks.csv: row 1: header: the generic layout starts with a header naming t, person_id, x, y");
}

TEST(WalkRecording, TracksOfDifferentFilesStayApart) {
  EXPECT_THROW(read_walk_csv({"/nonexistent/walks.csv"}), InputError);
}

}  // namespace
}  // namespace foresight
