// `foresight find-bench --robots K` on data/find1: the team JSON (the three
// team methods and the one-robot baseline, paired tests in find-bench's
// layout), the robots field at K = 1, and exit code 2 with one line for a
// bad --robots.
#include <gtest/gtest.h>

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

TEST_F(FindBenchTeamCli, BadRobotsAreUsageErrors) {
  for (const char* bad : {"0", "-2", "two", "1.5"}) {
    expect_usage_error("find-bench " + find1() + " --runs 2 --robots " + bad, "--robots");
  }
  expect_usage_error("find-bench " + find1() + " --runs 2 --robots 2 --methods limited,full", "--methods");
}

}  // namespace
}  // namespace foresight
