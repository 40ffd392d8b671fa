// End-to-end tests of `foresight assist-bench` on data/find1: JSON fields,
// byte-identical output at any --threads, and one line + exit code 2 for bad
// input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;

class AssistCli : public test::CliFixture {
 protected:
  AssistCli() : CliFixture("assist_cli") {}
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  static std::string find1() { return data_arg("find1/scenario.yaml"); }
  // A compiled find1 and a short training on it.
  void SetUp() override {
    CliFixture::SetUp();
    CliRun r = run("compile " + find1() + " -o " + file("find1.fsm") + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = run("follow-train " + file("find1.fsm") + " -o " + file("find1.fsq") + " --episodes 20 --particles 30 -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST_F(AssistCli, PairedJsonIsTheSameAtAnyThreadCount) {
  const std::string bench = "assist-bench " + file("find1.fsm") + " --policy " + file("find1.fsq") +
                            " --runs 4 --seed 2 --duration-s 240 --particles 60 --selector limited -q --json";
  const CliRun one = run(bench + " --threads 1");
  const CliRun two = run(bench + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const json j = json::parse(one.out);
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["selector"], "limited");
  EXPECT_EQ(j["refind_states"], "legs") << "the default hand-off (docs/assist.md)";
  EXPECT_EQ(j["view_report"], "line-of-sight");
  EXPECT_EQ(j["lost_after_s"], 6.0);
  EXPECT_EQ(j["rotation_gain_c"], 1000.0);
  for (const char* m : {"handoff", "restart", "rotate"}) {
    ASSERT_TRUE(j["methods"].contains(m)) << m;
    for (const char* key : {"with_person_pct", "first_found_s", "refind_s", "losses_per_hour", "met_at_destination_pct",
                            "losses", "censored_refinds", "arrivals", "found_pct"})
      EXPECT_TRUE(j["methods"][m].contains(key)) << m << "." << key;
    EXPECT_TRUE(j["methods"][m]["refind_s"].contains("median")) << m;
  }
  ASSERT_EQ(j["pairs"].size(), 3u);
  EXPECT_EQ(j["pairs"][0]["a"], "handoff");
  EXPECT_TRUE(j["pairs"][0]["refind_s"].contains("p"));
  const CliRun text = run("assist-bench " + file("find1.fsm") + " --policy " + file("find1.fsq") +
                          " --runs 2 --duration-s 120 --particles 30 --methods handoff,rotate -q");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("handoff vs rotate"), std::string::npos) << text.out;
}

TEST_F(AssistCli, PlotAndRecordedRunAreDrawn) {
  CliRun r = run("assist-bench " + file("find1.fsm") + " --policy " + file("find1.fsq") +
                 " --runs 2 --duration-s 300 --particles 60 --selector limited -q --json --plot " + file("bars.svg") +
                 " --episode-json " + file("run.json") + " --episode-run 1 --episode-method restart");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(test::slurp(std::filesystem::path(dir_) / "bars.svg").find("<svg"), std::string::npos);
  const json episode = json::parse(test::slurp(std::filesystem::path(dir_) / "run.json"));
  EXPECT_EQ(episode["format"], "foresight-assist-episode");
  EXPECT_EQ(episode["method"], "restart");
  EXPECT_EQ(episode["run"], 1);
  EXPECT_EQ(episode["steps"].size(), 200u);
  r = run("render " + file("find1.fsm") + " -o " + file("run.png") + " --assist-episode " + file("run.json") + " -q");
  if (episode["snapshots"].empty()) {
    EXPECT_EQ(r.exit_code, 2) << "nothing to draw without a hand-off";
  } else {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir_) / "run.png"));
    expect_usage_error("render " + file("find1.fsm") + " -o " + file("x.png") + " --assist-episode " +
                           file("run.json") + " --handoff 999 -q",
                       "--handoff");
  }
  // Played back in the viewer; the same run does not fit another map.
  r = run("view " + file("find1.fsm") + " --episode " + file("run.json") + " -o " + file("run.html") + " -q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["steps"], 200);
  json foreign = episode;
  foreign["artifact_crc32"] = episode["artifact_crc32"].get<std::uint32_t>() ^ 1u;
  std::ofstream(std::filesystem::path(dir_) / "foreign.json") << foreign.dump();
  expect_usage_error(
      "view " + file("find1.fsm") + " --episode " + file("foreign.json") + " -o " + file("x.html") + " -q",
      "recorded on another map");
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir_) / "x.html"));
  // A broken episode file: one line naming the file and the field.
  std::ofstream(std::filesystem::path(dir_) / "bad.json") << R"({"format": "foresight-assist-episode", "step_s": 1.5,
    "duration_s": 3, "steps": [{"t": 0, "mode": "dancing", "kind": "wait", "robot": [0, 0, 0], "person": [1, 1]}]})";
  expect_usage_error(
      "render " + file("find1.fsm") + " -o " + file("x.png") + " --assist-episode " + file("bad.json") + " -q",
      "steps[0].mode");
  expect_usage_error("render " + file("find1.fsm") + " -o " + file("x.png") + " --handoff 1 -q", "--assist-episode");
}

TEST_F(AssistCli, BadInputGivesOneLineAndExitCode2) {
  const std::string base = "assist-bench " + file("find1.fsm") + " --policy " + file("find1.fsq") + " -q";
  expect_usage_error(base + " --methods handoff,spin", "spin");
  expect_usage_error(base + " --runs 0", "runs");
  expect_usage_error(base + " --selector best", "--selector");
  expect_usage_error(base + " --lost-after-s 0", "--lost-after-s");
  expect_usage_error(base + " --refind-states edges", "--refind-states");
  expect_usage_error(base + " --view-report camera", "--view-report");
  expect_usage_error(base + " --rotation-gain-c -1", "rotation-gain-c");
  expect_usage_error("assist-bench " + file("find1.fsm") + " -q", "--policy");
  // Q-tables trained on another map.
  CliRun r = run("compile " + data_arg("find2/scenario.yaml") + " -o " + file("find2.fsm") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("follow-train " + file("find2.fsm") + " -o " + file("find2.fsq") + " --episodes 5 --particles 20 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_usage_error("assist-bench " + file("find1.fsm") + " --policy " + file("find2.fsq") + " -q",
                     "graph_fingerprint");
}

}  // namespace
}  // namespace foresight
