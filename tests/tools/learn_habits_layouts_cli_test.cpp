// learn-habits and find-bench --replay on the public recording layouts:
// frame,id,x,y and ETH/UCY obsmat (--fps), detected and said, or chosen with
// --format; bad lines exit 2 naming the file and the row. And, when the
// shared test data holds it, the public ETH sequence (test data, not shipped):
// its reader and the edge-of-view rule on a real recording watched from above.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/point2.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;

std::string habits_fixture() { return test::fixtures_dir() + "/habits/find1_habits.yaml"; }

class LearnHabitsLayoutsCli : public test::CliFixture {
 protected:
  LearnHabitsLayoutsCli() : CliFixture("learn_habits_layouts_cli") {}
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
};

// The generic CSV of simulate-walks (t,person_id,x,y; ids p<k>; t = step *
// dt) rewritten with frames = t / dt: as frame,id,x,y and as obsmat.
struct FrameFiles {
  std::string frames, obsmat;
};
FrameFiles as_frames(const std::string& generic_csv, double dt_s) {
  std::istringstream in(generic_csv);
  std::string line;
  std::getline(in, line);  // the header
  std::ostringstream frames, obsmat;
  obsmat.precision(10);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, id, x, y;
    std::getline(row, t, ',');
    std::getline(row, id, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    const long frame = std::lround(std::stod(t) / dt_s);
    const std::string person = id.substr(1);  // p12 -> 12
    frames << frame << "," << person << "," << x << "," << y << "\n";
    obsmat << "  " << static_cast<double>(frame) << "  " << std::stod(person) << "  " << x << "  0  " << y
           << "  0  0  0\n";
  }
  return {frames.str(), obsmat.str()};
}

std::vector<Point2> destinations(const json& j) {
  std::vector<Point2> out;
  for (const json& d : j["destinations"]) out.push_back(Point2{d["x"].get<double>(), d["y"].get<double>()});
  return out;
}

TEST_F(LearnHabitsLayoutsCli, FramesAndObsmatAreDetectedSaidAndLearnedAsTheGenericLayout) {
  const CliRun walks = run("simulate-walks '" + habits_fixture() + "' -o " + file("walks.csv") +
                           " --people 60 --visits 4 --seed 5 --json -q");
  ASSERT_EQ(walks.exit_code, 0) << walks.err;
  std::ifstream in(path("walks.csv"));
  const std::string csv((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const double dt_s = 1.5;  // find1_habits: node spacing 1.5 m / robot speed 1 m/s
  const FrameFiles f = as_frames(csv, dt_s);
  write("walks_frames.csv", f.frames);
  write("walks.obsmat", f.obsmat);
  const std::string learn = "learn-habits '" + habits_fixture() + "' ";
  const CliRun generic = run(learn + file("walks.csv") + " -o " + file("g.yaml") + " --json -q");
  const CliRun frames =
      run(learn + file("walks_frames.csv") + " --fps 0.6666666666666666 -o " + file("f.yaml") + " --json -q");
  const CliRun obsmat =
      run(learn + file("walks.obsmat") + " --fps 0.6666666666666666 -o " + file("o.yaml") + " --json -q");
  for (const CliRun* r : {&generic, &frames, &obsmat}) ASSERT_EQ(r->exit_code, 0) << r->err;
  const json g = json::parse(generic.out), fr = json::parse(frames.out), ob = json::parse(obsmat.out);
  EXPECT_EQ(g["layouts"][0]["layout"], "generic");
  EXPECT_EQ(fr["layouts"][0]["layout"], "frames");
  EXPECT_EQ(ob["layouts"][0]["layout"], "obsmat");
  EXPECT_TRUE(ob["layouts"][0]["detected"].get<bool>());
  // The same walks: the same destinations.
  const std::vector<Point2> dg = destinations(g);
  ASSERT_FALSE(dg.empty());
  for (const json* j : {&fr, &ob}) {
    const std::vector<Point2> d = destinations(*j);
    ASSERT_EQ(d.size(), dg.size()) << j->dump();
    for (std::size_t k = 0; k < d.size(); ++k) EXPECT_LT(distance_m(d[k], dg[k]), 0.01);
    EXPECT_EQ((*j)["walks"], g["walks"]);
  }
  // Without --json the layout is said on stdout.
  const CliRun said = run(learn + file("walks.obsmat") + " --fps 0.6666666666666666 -o " + file("s.yaml") + " -q");
  ASSERT_EQ(said.exit_code, 0) << said.err;
  EXPECT_NE(said.out.find("walks.obsmat: obsmat layout (detected: "), std::string::npos) << said.out;
  // --format overrides: the frames read as seconds.
  const CliRun forced = run(learn + file("walks_frames.csv") + " --format thor -o " + file("t.yaml") + " --json -q");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  const json t = json::parse(forced.out);
  EXPECT_EQ(t["layouts"][0]["layout"], "thor");
  EXPECT_FALSE(t["layouts"][0]["detected"].get<bool>());
  // find-bench replays the obsmat walks on the learned scenario.
  const CliRun bench = run("find-bench " + file("o.yaml") + " --runs 3 --seed 1 --replay " + file("walks.obsmat") +
                           " --replay-format obsmat --replay-fps 0.6666666666666666 --json -q");
  ASSERT_EQ(bench.exit_code, 0) << bench.err;
  EXPECT_GT(json::parse(bench.out)["replay"]["walks"].get<int>(), 0);
}

TEST_F(LearnHabitsLayoutsCli, BadLinesAndOptionsExitTwoNamingTheFileAndRow) {
  const std::string learn = "learn-habits '" + habits_fixture() + "' ";
  write("bad.obsmat", "1 1 4.5 0 2.5 0 0 0\n2 1 4.6 0 2.5 0 0 0\n3 1 4.7 0 oops 0 0 0\n");
  expect_usage_error(learn + file("bad.obsmat") + " --fps 2.5 -o " + file("out.yaml") + " -q",
                     "bad.obsmat: row 3: y: 'oops' is not a number");
  expect_usage_error(learn + file("bad.obsmat") + " -o " + file("out.yaml") + " -q",
                     "bad.obsmat: fps: the obsmat layout counts time in frames: the frame rate is needed (--fps)");
  write("short.csv", "frame,id,x,y\n0,1,4.5,2.5\n1,1,4.6\n");
  expect_usage_error(learn + file("short.csv") + " --fps 2.5 -o " + file("out.yaml") + " -q",
                     "short.csv: row 3: 3 columns, expected at least 4 (frame, id, x, y)");
  expect_usage_error(learn + file("short.csv") + " --format csv -o " + file("out.yaml") + " -q",
                     "--format: 'csv' must be auto, thor, generic, frames or obsmat");
  expect_usage_error(learn + file("short.csv") + " --fps 0 -o " + file("out.yaml") + " -q", "--fps must be > 0");
  expect_usage_error(
      "find-bench '" + habits_fixture() + "' --runs 1 --replay " + file("bad.obsmat") + " --replay-fps 2.5 -q",
      "bad.obsmat: row 3: y: 'oops' is not a number");
  EXPECT_FALSE(std::filesystem::exists(path("out.yaml")));
}

// The ETH sequence (ETH Walking Pedestrians, "ETH": filmed from a roof, 360
// people, 2.5 Hz annotation on frames of 15 fps). It is the shared test data's,
// not the product's: FORESIGHT_ETH_DIR names its folder (default: the
// recordings beside the checkout); without it this test is skipped.
std::string eth_dir() {
  const char* dir = std::getenv("FORESIGHT_ETH_DIR");
  return dir != nullptr ? std::string(dir) : test::source_dir() + "/../shared/recordings/eth_seq_eth";
}

// A map of the place around the camera's view: open ground 30 m x 34 m at
// 0.1 m; the walls of OpenTraj's map.xml (world metres) 0.3 m thick; the
// building behind the east wall (x > 14.3, between the side walls) is not
// mapped (unknown), so its door is an exit out of the map. Elsewhere the
// ground goes on beyond the annotated area, as it does there.
void write_eth_map(const std::string& dir) {
  std::ifstream xml(eth_dir() + "/map.xml");
  const std::string text((std::istreambuf_iterator<char>(xml)), std::istreambuf_iterator<char>());
  const std::regex line_re("x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" y2=\"([-0-9.]+)\"");
  std::vector<std::pair<Point2, Point2>> walls;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line_re); it != std::sregex_iterator(); ++it) {
    walls.emplace_back(Point2{std::stod((*it)[1]), std::stod((*it)[2])},
                       Point2{std::stod((*it)[3]), std::stod((*it)[4])});
  }
  ASSERT_EQ(walls.size(), 4u);
  const double x0 = -12.0, y0 = -12.0, res = 0.1;
  const int w = 300, h = 340;
  std::ofstream pgm(dir + "/map.pgm", std::ios::binary);
  pgm << "P5\n" << w << " " << h << "\n255\n";
  for (int r = h - 1; r >= 0; --r) {  // top row first
    for (int c = 0; c < w; ++c) {
      const Point2 p{x0 + (c + 0.5) * res, y0 + (r + 0.5) * res};
      unsigned char v = 254;
      if (p.x_m > 14.3 && p.y_m > -0.7 && p.y_m < 13.0) v = 205;
      for (const auto& [a, b] : walls) {
        if (point_segment_distance_m(p, a, b) <= 0.15) v = 0;
      }
      pgm.put(static_cast<char>(v));
    }
  }
  std::ofstream(dir + "/map.yaml") << "image: map.pgm\nresolution: 0.1\norigin: [-12.0, -12.0, 0.0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

TEST_F(LearnHabitsLayoutsCli, EthSequenceIsReadAndItsTrackEndsAtTheViewsEdgeAreCensored) {
  if (!std::filesystem::exists(eth_dir() + "/obsmat.txt")) {
    GTEST_SKIP() << "no " << eth_dir() << "/obsmat.txt (the shared test data's public ETH sequence)";
  }
  write_eth_map(dir_);
  const std::string obsmat = "'" + eth_dir() + "/obsmat.txt'";
  const std::string learn = "learn-habits " + file("map.yaml") + " " + obsmat + " --fps 15 --json -q -o ";
  const CliRun censored = run(learn + file("eth.yaml"));
  const CliRun kept = run(learn + file("eth-uncensored.yaml") + " --no-edge-censor");
  ASSERT_EQ(censored.exit_code, 0) << censored.err;
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  const json c = json::parse(censored.out), u = json::parse(kept.out);
  EXPECT_EQ(c["layouts"][0]["layout"], "obsmat");
  EXPECT_TRUE(c["layouts"][0]["detected"].get<bool>());
  EXPECT_EQ(c["tracks"].get<int>(), 360);                         // the README's 360 people, none cut by a 5 s gap
  EXPECT_LT(c["samples_off_free_space"].get<int>(), 8908 / 100);  // a few on the walls' 0.3 m
  const int ends_censored = c["edge_censored_track_ends"].get<int>();
  EXPECT_EQ(c["candidates"].get<int>() + ends_censored, u["candidates"].get<int>());
  std::cout << "ETH: " << ends_censored << " of " << u["candidates"].get<int>()
            << " candidates censored at the view's edge; destinations " << c["destinations"].dump()
            << "; without censoring " << u["destinations"].dump() << "\n";
  // Two places: the building's door (the gap in the east wall, y 4.9-6.4 m),
  // and the far side of the view, where people come into and go out of it.
  // The door is an exit out of the map: its track ends stay. The far side's
  // ends lie where the ground goes on: many are censored.
  const auto place = [](const json& j, bool door) {
    for (const json& d : j["destinations"]) {
      const bool at_door = d["x"].get<double>() > 11.5 && std::abs(d["y"].get<double>() - 5.6) < 1.0;
      if (at_door == door) return d["candidates"].get<int>();
    }
    return 0;
  };
  ASSERT_EQ(c["destinations"].size(), 2u) << c.dump();
  ASSERT_EQ(u["destinations"].size(), 2u) << u.dump();
  EXPECT_GE(place(c, true), place(u, true) * 95 / 100);
  EXPECT_LE(place(c, false), place(u, false) * 85 / 100);
  EXPECT_GT(ends_censored, 0);
  // The learned scenario compiles, and find-bench runs on it with and without the replay.
  const CliRun bench = run("find-bench " + file("eth.yaml") + " --runs 3 --seed 1 --json -q");
  EXPECT_EQ(bench.exit_code, 0) << bench.err;
  const CliRun replay =
      run("find-bench " + file("eth.yaml") + " --runs 3 --seed 1 --replay " + obsmat + " --replay-fps 15 --json -q");
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_GT(json::parse(replay.out)["replay"]["walks"].get<int>(), 300);
}

}  // namespace
}  // namespace foresight
