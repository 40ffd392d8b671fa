// `foresight find-bench --robots K` on data/find1: the team JSON (the three
// team methods and the one-robot baseline, paired tests in find-bench's
// layout), the robots field at K = 1, the team episode of --episode-json
// that `render --team-episode` draws, and exit code 2 with one line for a
// bad --robots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;

class FindBenchTeamCli : public test::CliFixture {
 protected:
  FindBenchTeamCli() : CliFixture("find_bench_team_cli") {}
  static std::string find1() { return data_arg("find1/scenario.yaml"); }
};

TEST_F(FindBenchTeamCli, TwoRobotsRunTheThreeMethodsAndOneRobotOnTheSameEpisodes) {
  const CliRun r = run("find-bench " + find1() + " --runs 6 --seed 3 --robots 2 --threads 2 --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("robots"), 2);
  EXPECT_EQ(j.at("selector"), "limited");
  std::vector<std::string> names;
  for (const auto& [name, m] : j.at("methods").items()) {
    names.push_back(name);
    EXPECT_GT(m.at("mean_search_s").get<double>(), 0.0) << name;
    EXPECT_EQ(m.at("robots"), name == "limited" ? 1 : 2) << name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"coordinated", "shared", "independent", "limited"}));
  const json& tests = j.at("paired_t_tests");
  ASSERT_EQ(tests.size(), 6u);
  EXPECT_EQ(tests[0].at("a"), "coordinated");
  EXPECT_EQ(tests[0].at("b"), "shared");
  EXPECT_TRUE(tests[0].contains("p"));
  // The same bytes at another thread count.
  const CliRun one = run("find-bench " + find1() + " --runs 6 --seed 3 --robots 2 --threads 1 --json -q");
  EXPECT_EQ(one.out, r.out);
}

TEST_F(FindBenchTeamCli, OneRobotIsTodaysBenchWithARobotsField) {
  const CliRun r = run("find-bench " + find1() + " --runs 2 --seed 3 --methods limited --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("robots"), 1);
  EXPECT_TRUE(j.at("methods").contains("limited"));
}

TEST_F(FindBenchTeamCli, EpisodeJsonWritesATeamEpisodeThatRenderDraws) {
  const std::string bench = "find-bench " + find1() + " --runs 4 --seed 3 --robots 3 --episode-run 2 --json -q";
  CliRun r = run(bench + " --episode-method shared --episode-json " + path("shared.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json bench_json = json::parse(r.out);
  EXPECT_EQ(bench_json.at("robots"), 3) << "the benchmark itself still runs";
  std::ifstream in(path("shared.json"));
  const json e = json::parse(in);
  EXPECT_EQ(e.at("format"), "foresight-team-episode");
  EXPECT_EQ(e.at("method"), "shared");
  EXPECT_EQ(e.at("selector"), "limited");
  EXPECT_EQ(e.at("robots"), 3);
  EXPECT_EQ(e.at("run"), 2);
  ASSERT_FALSE(e.at("steps").empty());
  for (const json& s : e.at("steps")) {
    EXPECT_EQ(s.at("robots").size(), 3u);
    EXPECT_EQ(s.at("goals").size(), 3u);
  }
  // Found at the last step's time, or not at all within max_time_s.
  if (e.at("found").get<bool>()) {
    EXPECT_DOUBLE_EQ(e.at("search_time_s").get<double>(), e.at("steps").back().at("t").get<double>());
  }
  // The same episode at another thread count; coordinated is the default method.
  r = run(bench + " --threads 1 --episode-method shared --episode-json " + path("again.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::slurp(path("again.json")), test::slurp(path("shared.json")));
  r = run(bench + " --episode-json " + path("coordinated.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream coordinated(path("coordinated.json"));
  EXPECT_EQ(json::parse(coordinated).at("method"), "coordinated");

  r = run("compile " + find1() + " -o " + path("find1.fsm") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("render " + path("find1.fsm") + " --team-episode " + path("shared.json") + " -o " + path("team.png") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(path("team.png")), 1000u);
  expect_usage_error(bench + " --episode-method limited --episode-json " + path("x.json"), "--episode-method");
  EXPECT_FALSE(std::filesystem::exists(path("x.json")));
}

TEST_F(FindBenchTeamCli, BadRobotsAreUsageErrors) {
  for (const char* bad : {"0", "-2", "two", "1.5"}) {
    expect_usage_error("find-bench " + find1() + " --runs 2 --robots " + bad, "--robots");
  }
  expect_usage_error("find-bench " + find1() + " --runs 2 --robots 2 --methods limited,full", "--methods");
}

}  // namespace
}  // namespace foresight
