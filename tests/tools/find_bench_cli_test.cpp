// End-to-end tests of `foresight find-bench`, `find-calibrate`, `find-plot`
// and `render --belief` on data/find1: the JSON fields, byte-identical
// output at any --threads, pictures written, and one line + exit code 2 for
// bad arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keeps the output's key order
using test::CliRun;
using test::slurp;

class FindBenchCli : public test::CliFixture {
 protected:
  FindBenchCli() : CliFixture("find_bench_cli") {}
  static std::string find1() { return data_arg("find1/scenario.yaml"); }
};

TEST_F(FindBenchCli, JsonHasTheDocumentedFields) {
  const CliRun r = run("find-bench " + find1() + " --runs 20 --seed 5 --threads 2 --time-limit 300 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("environment"), "find1");
  EXPECT_EQ(j.at("runs"), 20);
  EXPECT_EQ(j.at("seed"), 5);
  EXPECT_DOUBLE_EQ(j.at("time_limit_s").get<double>(), 300.0);
  const json& methods = j.at("methods");
  std::vector<std::string> names;
  for (const auto& [name, m] : methods.items()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"greedy", "one-step", "limited", "full"}));
  for (const auto& [name, m] : methods.items()) {
    for (const char* key : {"mean_search_s", "median_search_s", "ci95_s", "relative_to_greedy_pct",
                            "relative_to_one_step_pct", "switched_to_greedy_pct", "found_pct", "mean_robot_path_m"}) {
      ASSERT_TRUE(m.contains(key)) << name << " lacks " << key;
      EXPECT_TRUE(m.at(key).is_number()) << name << "." << key;
    }
    EXPECT_GT(m.at("mean_search_s").get<double>(), 0.0) << name;
    EXPECT_GE(m.at("found_pct").get<double>(), 0.0);
    EXPECT_LE(m.at("found_pct").get<double>(), 100.0);
  }
  EXPECT_DOUBLE_EQ(methods.at("greedy").at("relative_to_greedy_pct").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(methods.at("one-step").at("relative_to_one_step_pct").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(methods.at("greedy").at("switched_to_greedy_pct").get<double>(), 0.0);
  const double rel = methods.at("full").at("relative_to_greedy_pct").get<double>();
  const double ratio = 100.0 * methods.at("full").at("mean_search_s").get<double>() /
                       methods.at("greedy").at("mean_search_s").get<double>();
  EXPECT_NEAR(rel, ratio, 0.01);
  const json& tests = j.at("paired_t_tests");
  ASSERT_EQ(tests.size(), 6u);
  for (const json& t : tests) {
    EXPECT_TRUE(t.at("a").is_string());
    EXPECT_TRUE(t.at("b").is_string());
    EXPECT_NE(t.at("a"), t.at("b"));
    ASSERT_TRUE(t.at("p").is_number()) << t.dump();
    EXPECT_GE(t.at("p").get<double>(), 0.0);
    EXPECT_LE(t.at("p").get<double>(), 1.0);
    EXPECT_TRUE(t.at("mean_difference_s").is_number());
  }
  EXPECT_EQ(tests[0].at("a"), "greedy");
  EXPECT_EQ(tests[0].at("b"), "one-step");
  // Progress on stderr, not on stdout.
  EXPECT_NE(r.err.find("episodes"), std::string::npos);
}

TEST_F(FindBenchCli, SameSeedGivesByteIdenticalJsonAtAnyThreadCount) {
  const std::string args = "find-bench " + find1() + " --runs 20 --seed 11 --time-limit 240 --json --quiet";
  const CliRun one = run(args + " --threads 1");
  const CliRun two = run(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_TRUE(one.err.empty()) << one.err;
  const CliRun other = run("find-bench " + find1() + " --runs 20 --seed 12 --time-limit 240 --json --quiet");
  ASSERT_EQ(other.exit_code, 0);
  EXPECT_NE(other.out, one.out);
}

TEST_F(FindBenchCli, MissingBaselinesAreNullAndCompiledMapsWork) {
  const std::string fsm = path("find1.fsm");
  ASSERT_EQ(run("compile " + find1() + " -o '" + fsm + "' --quiet").exit_code, 0);
  const CliRun r = run("find-bench '" + fsm + "' --runs 5 --seed 1 --methods limited,full --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("environment"), "find1");
  EXPECT_TRUE(j.at("time_limit_s").is_null());
  EXPECT_EQ(j.at("methods").size(), 2u);
  EXPECT_TRUE(j.at("methods").at("full").at("relative_to_greedy_pct").is_null());
  EXPECT_TRUE(j.at("methods").at("full").at("relative_to_one_step_pct").is_null());
  EXPECT_EQ(j.at("paired_t_tests").size(), 1u);
  // The table form.
  const CliRun table = run("find-bench '" + fsm + "' --runs 5 --seed 1 --methods greedy,full -q");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("paired two-tailed t-tests"), std::string::npos);
}

// --episode-json writes episode k with its belief at every step, leaves the
// bench's own output as it was, and the viewer plays it back.
TEST_F(FindBenchCli, EpisodeJsonLeavesTheBenchAloneAndPlaysBack) {
  const std::string fsm = path("find1.fsm");
  ASSERT_EQ(run("compile " + find1() + " -o '" + fsm + "' --quiet").exit_code, 0);
  const std::string bench = "find-bench '" + fsm + "' --runs 4 --seed 3 --methods greedy,full --json -q";
  const CliRun plain = run(bench);
  const CliRun with = run(bench + " --episode-json '" + path("ep.json") + "' --episode-run 2 --episode-method full");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_EQ(with.out, plain.out);
  const json ep = json::parse(test::slurp(path("ep.json")));
  EXPECT_EQ(ep.at("format"), "foresight-search-episode");
  EXPECT_EQ(ep.at("method"), "full");
  EXPECT_EQ(ep.at("run"), 2);
  ASSERT_FALSE(ep.at("steps").empty());
  const std::string bytes = test::slurp(fsm);
  std::uint32_t header = 0;
  for (int b = 0; b < 4; ++b)
    header |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[24 + b])) << (8 * b);
  EXPECT_EQ(ep.at("artifact_crc32").get<std::uint32_t>(), header);
  const CliRun v = run("view '" + fsm + "' --episode '" + path("ep.json") + "' -o '" + path("ep.html") + "' -q --json");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(json::parse(v.out).at("steps"), ep.at("steps").size());
  expect_usage_error(bench + " --episode-json '" + path("x.json") + "' --episode-method best", "--episode-method");
  expect_usage_error(bench + " --episode-json '" + path("x.json") + "' --episode-run 4", "--episode-run");
}

TEST_F(FindBenchCli, PlotsAreWritten) {
  const std::string svg = path("bars.svg");
  const CliRun r = run("find-bench " + find1() + " --runs 8 --seed 2 --time-limit 300 --json -q --plot '" + svg + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = slurp(svg);
  EXPECT_NE(bytes.find("<svg"), std::string::npos);
  // Several environments from JSON files.
  const std::string a = path("a.json");
  std::ofstream(a) << r.out;
  const std::string png = path("bars.png");
  const CliRun p = run("find-plot '" + a + "' '" + a + "' -o '" + png + "' --baseline greedy -q");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  expect_usage_error("find-plot '" + a + "' -o '" + path("x.png") + "' --baseline median", "--baseline");
  expect_usage_error("find-plot '" + path("missing.json") + "' -o '" + path("x.png") + "'", "missing.json");
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(FindBenchCli, CalibrationPicksOneOfTheCandidatesDeterministically) {
  const std::string args = "find-calibrate " + find1() + " --runs 6 --seed 3 --candidates 60,240 --json -q";
  const CliRun one = run(args + " --threads 1");
  const CliRun two = run(args + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const json j = json::parse(one.out);
  const double chosen = j.at("chosen_time_limit_s").get<double>();
  EXPECT_TRUE(chosen == 60.0 || chosen == 240.0) << chosen;
  ASSERT_EQ(j.at("table").size(), 2u);
  EXPECT_EQ(j.at("objective_methods"), json::array({"limited", "full"}));
  double best = 1e300, best_limit = 0.0;
  for (const json& row : j.at("table")) {
    ASSERT_TRUE(row.at("methods").contains("one-step"));
    const double o = row.at("objective_s").get<double>();
    if (o < best) {
      best = o;
      best_limit = row.at("time_limit_s").get<double>();
    }
  }
  EXPECT_DOUBLE_EQ(chosen, best_limit);
  expect_usage_error("find-calibrate " + find1() + " --runs 2 --candidates 60,,120", "--candidates");
  expect_usage_error("find-calibrate " + find1() + " --runs 2 --candidates 0", "--candidates");
}

TEST_F(FindBenchCli, BadArgumentsGiveOneLineAndExitCode2) {
  expect_usage_error("find-bench " + find1() + " --runs 0", "--runs");
  expect_usage_error("find-bench " + find1() + " --runs many", "--runs");
  expect_usage_error("find-bench " + find1() + " --seed -3", "--seed");
  expect_usage_error("find-bench " + find1() + " --methods greedy,astar", "astar");
  expect_usage_error("find-bench " + find1() + " --methods full,full", "full");
  expect_usage_error("find-bench " + find1() + " --threads 0", "--threads");
  expect_usage_error("find-bench " + find1() + " --time-limit -5", "--time-limit");
  expect_usage_error("find-bench " + find1() + " --plot out.txt", "--plot");
  expect_usage_error("find-bench " + find1() + " --methods limited,full --plot '" + path("p.svg") + "'", "--plot");
  expect_usage_error("find-bench " + find1() + " --no-such-flag", "no-such-flag");
  expect_usage_error("find-bench", "missing");
  expect_usage_error("find-bench '" + path("nope.yaml") + "' --runs 2", "nope.yaml");
  expect_usage_error("find-bench '" + path("nope.fsm") + "' --runs 2", "nope.fsm");
  EXPECT_EQ(run("find-bench --help").exit_code, 0);
  EXPECT_EQ(run("find-calibrate --help").exit_code, 0);
  EXPECT_EQ(run("find-plot --help").exit_code, 0);
}

TEST_F(FindBenchCli, RenderBeliefDrawsAnEpisodeMoment) {
  const std::string fsm = path("find1.fsm");
  ASSERT_EQ(run("compile " + find1() + " -o '" + fsm + "' --quiet").exit_code, 0);
  const std::string png = path("belief.png");
  const CliRun r =
      run("render '" + fsm + "' -o '" + png + "' --belief --seed 1 --episode 2 --episode-step 12 --method limited");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(r.err.find("selection at step"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("differs"), std::string::npos) << r.err;  // l_k argmax == the episode's goal
  const std::string svg = path("belief.svg");
  for (const char* value : {"likelihood", "predicted", "current"}) {
    const CliRun s = run("render '" + fsm + "' -o '" + svg + "' --belief --episode-step 30 --value " + value + " -q");
    ASSERT_EQ(s.exit_code, 0) << value << ": " << s.err;
    EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  }
  expect_usage_error("render '" + fsm + "' -o '" + png + "' --belief --method greedy", "--method");
  expect_usage_error("render '" + fsm + "' -o '" + png + "' --seed 3", "--belief");
  expect_usage_error("render '" + fsm + "' -o '" + png + "' --belief --node 3", "--node");
  expect_usage_error("render '" + fsm + "' -o '" + png + "' --belief --episode-step -1", "--episode-step");
}

// POMCP as a fifth method: the same JSON at any thread count, its settings
// in the output, and one line + exit code 2 for a bad budget.
TEST_F(FindBenchCli, PomcpRunsPairedWithTheOthersAndIsDeterministic) {
  const std::string bench = "find-bench " + find1() +
                            " --runs 4 --seed 3 --time-limit 120 --methods full,pomcp --pomcp-simulations 100 "
                            "--pomcp-particles 100 --json -q";
  const CliRun one = run(bench + " --threads 1");
  const CliRun two = run(bench + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const json j = json::parse(one.out);
  EXPECT_EQ(j.at("pomcp").at("simulations"), 100);
  EXPECT_EQ(j.at("pomcp").at("particles"), 100);
  EXPECT_GT(j.at("methods").at("pomcp").at("mean_search_s").get<double>(), 0.0);
  EXPECT_FALSE(json::parse(run("find-bench " + find1() + " --runs 2 --json -q").out).contains("pomcp"));
  EXPECT_FALSE(j.at("methods").at("full").contains("mean_decision_us"));  // only when asked: it is machine time
  const json timed = json::parse(run(bench + " --time-decisions").out);
  for (const char* m : {"full", "pomcp"})
    EXPECT_GT(timed.at("methods").at(m).at("mean_decision_us").get<double>(), 0.0);
  // find-plot --compute: POMCP's budgets as a curve, the others as points.
  std::ofstream(path("b100.json")) << run(bench + " --time-decisions").out;
  std::ofstream(path("b300.json")) << run("find-bench " + find1() +
                                          " --runs 4 --seed 3 --time-limit 120 --methods full,pomcp "
                                          "--pomcp-simulations 300 --pomcp-particles 100 --json -q --time-decisions")
                                          .out;
  const CliRun plot = run("find-plot --compute '" + path("b100.json") + "' '" + path("b300.json") + "' -o '" +
                          path("compute.svg") + "' -q");
  EXPECT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(path("compute.svg")));
  std::ofstream(path("untimed.json")) << one.out;
  expect_usage_error("find-plot --compute '" + path("untimed.json") + "' -o '" + path("x.svg") + "' -q",
                     "mean_decision_us: missing (run find-bench with --time-decisions)");
  expect_usage_error("find-bench " + find1() + " --runs 2 --methods pomcp --pomcp-simulations 0 -q",
                     "pomcp-simulations");
  expect_usage_error("find-bench " + find1() + " --runs 2 --methods pomcp --pomcp-ms 0 -q", "--pomcp-ms must be > 0");
}

}  // namespace
}  // namespace foresight
