// End-to-end tests of `foresight known-bench` on data/known_a and
// data/known_b: the JSON records of Table 1, byte-identical output at any
// --threads, the two segment-orientation readings, the episode picture, and
// one line + exit code 2 for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using test::CliRun;

class KnownBenchCli : public test::CliFixture {
 protected:
  KnownBenchCli() : CliFixture("known_bench_cli") {}
  static std::string env(const std::string& name) { return data_arg(name); }
};

TEST_F(KnownBenchCli, JsonHasTable1RecordsForBothMaps) {
  const CliRun a = run("known-bench " + env("known_a") + " --runs-per-trajectory 10 --seed 4 --threads 2 --json -q");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const json j = json::parse(a.out);
  EXPECT_EQ(j.at("environment"), "known_a");
  EXPECT_EQ(j.at("fixed_start"), "start");
  EXPECT_EQ(j.at("grid").at("width_cells"), 8);
  EXPECT_EQ(j.at("grid").at("height_cells"), 6);
  EXPECT_EQ(j.at("trajectories").at("training"), 60);
  EXPECT_EQ(j.at("trajectories").at("test_basic"), 15);
  EXPECT_EQ(j.at("trajectories").at("test_detour"), 5);
  EXPECT_EQ(j.at("trajectories").at("segment_orientation"), "literal");  // the default (4.4.2 as written)
  EXPECT_EQ(j.at("learning").at("episodes"), 12000);
  EXPECT_EQ(j.at("learning").at("epsilon_schedule"), "0:0.4,6000:0.2");
  ASSERT_EQ(j.at("sets").size(), 2u);
  EXPECT_EQ(j["sets"][0].at("set"), "basic");
  EXPECT_EQ(j["sets"][1].at("set"), "with_cycles");
  EXPECT_EQ(j["sets"][1].at("runs"), 200);
  for (const json& s : j.at("sets")) {
    for (const json* rec : {&s, &s.at("shortest_path_after_arrival")}) {
      for (const char* key : {"distance_gain_pct", "time_gain_pct", "p_distance", "p_time", "local_minima_pct"}) {
        ASSERT_TRUE(rec->contains(key)) << key;
        EXPECT_TRUE(rec->at(key).is_number()) << key;
      }
      EXPECT_GE(rec->at("p_distance").get<double>(), 0.0);
      EXPECT_LE(rec->at("p_time").get<double>(), 1.0);
    }
  }
  const CliRun b = run("known-bench " + env("known_b/scenario.yaml") + " --runs-per-trajectory 2 --seed 4 --json -q");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json jb = json::parse(b.out);
  EXPECT_TRUE(jb.at("fixed_start").is_null());
  EXPECT_EQ(jb.at("trajectories").at("training"), 300);  // 15 per ordered pair of 5 locations
  EXPECT_EQ(jb.at("tables").size(), 5u);                 // one Q-table per start location
  ASSERT_EQ(jb.at("sets").size(), 1u);
  EXPECT_EQ(jb["sets"][0].at("runs"), 200);
}

TEST_F(KnownBenchCli, SameSeedSameBytesAtAnyThreadCount) {
  const std::string args =
      "known-bench " + env("known_a") + " --runs-per-trajectory 20 --seed 9 --episodes 3000 --json -q";
  const CliRun one = run(args + " --threads 1");
  const CliRun two = run(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const CliRun other =
      run("known-bench " + env("known_a") + " --runs-per-trajectory 20 --seed 10 --episodes 3000 --json -q");
  EXPECT_NE(one.out, other.out);
}

TEST_F(KnownBenchCli, OrientationOptionNamesTheReadingAndChangesTheTrajectories) {
  const std::string args =
      "known-bench " + env("known_a") + " --runs-per-trajectory 1 --seed 3 --episodes 10 --json -q";
  const CliRun literal = run(args + " --orientation literal");
  const CliRun symmetric = run(args + " --orientation symmetric");
  ASSERT_EQ(literal.exit_code, 0) << literal.err;
  ASSERT_EQ(symmetric.exit_code, 0) << symmetric.err;
  const json l = json::parse(literal.out), s = json::parse(symmetric.out);
  EXPECT_EQ(l.at("trajectories").at("segment_orientation"), "literal");
  EXPECT_EQ(s.at("trajectories").at("segment_orientation"), "symmetric");
  EXPECT_NE(l.at("trajectories").at("mean_test_length_m"), s.at("trajectories").at("mean_test_length_m"));
  // Leaning to one side strays farther from the straight line than the zig-zag.
  EXPECT_GT(l.at("trajectories").at("mean_test_max_offset_m").get<double>(),
            s.at("trajectories").at("mean_test_max_offset_m").get<double>());
  EXPECT_EQ(run(args).out, literal.out);
}

TEST_F(KnownBenchCli, TableProgressAndEpisodeImage) {
  const std::string image = path("episode.png");
  const CliRun r = run("known-bench " + env("known_a") +
                       " --runs-per-trajectory 5 --seed 2 --episodes 2000 --episode-image '" + image + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("with_cycles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("local minima"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("sarsa"), std::string::npos) << r.err;  // progress on stderr
  const std::string png = test::slurp(image);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // known_b has no detour set to draw.
  const CliRun b = run("known-bench " + env("known_b") + " --runs-per-trajectory 1 --episodes 10 -q --episode-image '" +
                       path("b.svg") + "'");
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_FALSE(fs::exists(path("b.svg")));
}

TEST_F(KnownBenchCli, BadInputIsOneLineAndExitCode2) {
  expect_usage_error("known-bench " + env("no_such_env"), "no such file");
  expect_usage_error("known-bench " + env("known_a") + " --runs-per-trajectory 0", "--runs-per-trajectory");
  expect_usage_error("known-bench " + env("known_a") + " --seed -3", "--seed");
  expect_usage_error("known-bench " + env("known_a") + " --threads x", "--threads");
  expect_usage_error("known-bench " + env("known_a") + " --epsilon-schedule 5:0.4", "--epsilon-schedule");
  expect_usage_error("known-bench " + env("known_a") + " --episode-image out.jpg", "--episode-image");
  expect_usage_error("known-bench " + env("known_a") + " --fixed-start kitchen", "--fixed-start");
  expect_usage_error("known-bench " + env("known_a") + " --orientation sideways", "--orientation");
  expect_usage_error("known-bench " + env("known_a") + " --orientation Literal", "--orientation");
  expect_usage_error("known-bench " + env("known_a/map.yaml"), "not a scenario");
  expect_usage_error("known-bench", "missing");
  expect_usage_error("known-bench " + env("known_a") + " --runs-per-trajectory 1 --episodes 10 -q --save-q-tables '" +
                         path("no/such/dir/q.fsq") + "'",
                     "q.fsq");
}

}  // namespace
}  // namespace foresight
