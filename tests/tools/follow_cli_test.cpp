// End-to-end tests of `foresight follow-trajectories`, `follow-train` and
// `follow-bench` on data/follow: files written, JSON fields, byte-identical
// output at any --threads, and one line + exit code 2 for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using test::CliRun;

class FollowCli : public test::CliFixture {
 protected:
  FollowCli() : CliFixture("follow_cli") {}
  // A scratch file, quoted for the shell.
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  static std::string follow() { return data_arg("follow/scenario.yaml"); }
};

TEST_F(FollowCli, TrainAndBenchEndToEnd) {
  CliRun r = run("follow-trajectories " + follow() + " -o " + file("t.json") + " --seed 3 --per-route 5 -q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["trajectories"], 35);
  r = run("follow-train " + follow() + " --trajectories " + file("t.json") + " -o " + file("p.fsq") +
          " --episodes 60 --particles 50 -q --json --plot " + file("curve.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json train = json::parse(r.out);
  EXPECT_EQ(train["tables"].size(), 3u);  // entrance, office, meeting
  EXPECT_TRUE(fs::exists(fs::path(dir_) / "p.fsq"));
  EXPECT_NE(test::slurp(fs::path(dir_) / "curve.svg").find("<svg"), std::string::npos);
  const std::string bench = "follow-bench " + follow() + " --trajectories " + file("t.json") + " --policy " +
                            file("p.fsq") + " --runs 16 --seed 2 --particles 50 -q --json";
  const CliRun one = run(bench + " --threads 1");
  const CliRun two = run(bench + " --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const json j = json::parse(one.out);
  EXPECT_EQ(j["runs"], 16);
  for (const char* m : {"learned", "direct", "three-steps-ahead", "final-destination", "oracle"}) {
    ASSERT_TRUE(j["methods"].contains(m)) << m;
    for (const char* key :
         {"mean_path_m", "path_reduction_vs_direct_pct", "failed_runs_pct", "p_z", "p_t", "routes", "visible_pct",
          "longest_unseen_s", "reacquire_s", "mean_distance_m", "stuck_runs_pct", "failed_ci95_pct", "overrides_pct"})
      EXPECT_TRUE(j["methods"][m].contains(key)) << m << "." << key;
    const json& ci = j["methods"][m]["failed_ci95_pct"];
    ASSERT_EQ(ci.size(), 2u) << m;
    const double failed = j["methods"][m]["failed_runs_pct"];
    EXPECT_LE(ci[0].get<double>(), failed) << m;
    EXPECT_GE(ci[1].get<double>(), failed) << m;
    EXPECT_GE(j["methods"][m]["visible_pct"].get<double>(), 0.0) << m;
    EXPECT_LE(j["methods"][m]["visible_pct"].get<double>(), 100.0) << m;
    for (const json& route : j["methods"][m]["routes"]) EXPECT_TRUE(route.contains("path_reduction_vs_direct_pct"));
    // The failed runs by index, as many as the rate says.
    const json& failed_runs = j["methods"][m]["failed_runs"];
    ASSERT_TRUE(failed_runs.is_array()) << m;
    EXPECT_NEAR(100.0 * static_cast<double>(failed_runs.size()) / j["runs"].get<double>(), failed, 1e-3) << m;
    for (const json& k : failed_runs) EXPECT_LT(k.get<int>(), j["runs"].get<int>()) << m;
  }
  EXPECT_TRUE(j["methods"]["direct"]["path_reduction_vs_direct_pct"].is_null());
  // The rules change no rule's choice; the oracle never fails and drives no farther than direct following.
  for (const char* m : {"direct", "three-steps-ahead", "final-destination", "oracle"})
    EXPECT_EQ(j["methods"][m]["overrides_pct"].get<double>(), 0.0) << m;
  EXPECT_EQ(j["methods"]["oracle"]["failed_runs_pct"].get<double>(), 0.0);
  if (!j["methods"]["oracle"]["path_reduction_vs_direct_pct"].is_null()) {
    EXPECT_GE(j["methods"]["oracle"]["path_reduction_vs_direct_pct"].get<double>(), 0.0);
  }
  EXPECT_EQ(j["variant"], "scale") << "the default variant, read back from the Q-table file's header";
  // One episode for the picture.
  r = run(bench + " --methods direct --episode-json " + file("ep.json") + " --episode-run 3 --episode-method direct");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(fs::path(dir_) / "ep.json");
  const json ep = json::parse(in);
  EXPECT_EQ(ep["method"], "direct");
  EXPECT_FALSE(ep["steps"].empty());
  EXPECT_EQ(ep["particles"].size(), 50u);
  // ... and drawn over the map.
  ASSERT_EQ(run("compile " + follow() + " -o " + file("follow.fsm") + " -q").exit_code, 0);
  r = run("render " + file("follow.fsm") + " --follow-episode " + file("ep.json") + " -o " + file("ep.png") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::slurp(fs::path(dir_) / "ep.png").substr(1, 3), "PNG");
  // The filter's belief at every decision, and the artifact it ran on (the compiled scenario's).
  ASSERT_TRUE(ep.contains("beliefs"));
  ASSERT_GE(ep["beliefs"].size(), 2u);
  EXPECT_EQ(ep["beliefs"][0]["step"], 0);
  const std::string fsm = test::slurp(fs::path(dir_) / "follow.fsm");
  std::uint32_t header = 0;
  for (int b = 0; b < 4; ++b) header |= static_cast<std::uint32_t>(static_cast<unsigned char>(fsm[24 + b])) << (8 * b);
  EXPECT_EQ(ep["artifact_crc32"].get<std::uint32_t>(), header);
  // ... played back in the viewer, with the policy.
  r = run("view " + file("follow.fsm") + " --episode " + file("ep.json") + " --policy " + file("p.fsq") + " -o " +
          file("ep.html") + " -q --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["steps"], ep["steps"].size());
  EXPECT_EQ(json::parse(r.out)["policy_tables"], 3);
  std::ofstream(fs::path(dir_) / "not-episode.json") << "{\"format\": \"something else\"}";
  expect_usage_error("render " + file("follow.fsm") + " --follow-episode " + file("not-episode.json") + " -o " +
                         file("bad.png") + " -q",
                     "not-episode.json");
  EXPECT_FALSE(fs::exists(fs::path(dir_) / "bad.png"));
}

// The ablation variants are trained as named and run from the file's header:
// the bench reports the variant it read, and the as-written variant differs
// from the default on the same runs.
TEST_F(FollowCli, VariantsTravelInTheQTableHeader) {
  const std::string common = " --episodes 40 --particles 40 -q";
  std::map<std::string, std::string> outputs;
  for (const char* v : {"dissertation", "unstuck", "heuristic"}) {
    const std::string fsq = file(std::string(v) + ".fsq");
    CliRun r = run("follow-train " + follow() + " -o " + fsq + " --variant " + v + common + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["variant"], v);
    r = run("follow-bench " + follow() + " --policy " + fsq +
            " --runs 12 --seed 4 --particles 40 --methods learned -q --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["variant"], v);
    outputs[v] = j["methods"].dump();
  }
  EXPECT_NE(outputs["dissertation"], outputs["heuristic"]);
}

// No trajectory file: walks come from the scenario's person model, seeded,
// and the output says so.
TEST_F(FollowCli, GeneratesWalksWhenThereIsNoTrajectoryFile) {
  const std::string scenario = data_arg("follow_b/scenario.yaml");
  CliRun r = run("follow-train " + scenario + " -o " + file("b.fsq") + " --episodes 30 --particles 40 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("generated"), std::string::npos) << r.err;
  const json train = json::parse(r.out);
  ASSERT_TRUE(train.contains("trajectories"));
  EXPECT_TRUE(train["trajectories"].contains("generated")) << train["trajectories"].dump();
  const std::string bench = "follow-bench " + scenario + " --policy " + file("b.fsq") +
                            " --runs 8 --particles 40 --methods learned,direct -q --json";
  const CliRun a = run(bench + " --trajectory-seed 1"), b = run(bench + " --trajectory-seed 2");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(a.out, b.out) << "another walk seed, other walks";
  EXPECT_EQ(a.out, run(bench + " --trajectory-seed 1").out);
}

TEST_F(FollowCli, BadInputGivesOneLineAndExitCode2) {
  expect_usage_error("follow-train " + follow() + " -o x.fsq --variant best -q", "--variant");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --variant replacing+magic -q", "magic");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --variant unstuck --override-margin 10 -q",
                     "--override-margin");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --override-margin -1 -q", "--override-margin");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --variant prior --intercept-confidence 0.9 -q",
                     "--intercept-confidence");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --intercept-confidence 1.5 -q", "--intercept-confidence");
  expect_usage_error("follow-bench " + follow() + " --runs 2 -q", "--policy");
  expect_usage_error("follow-bench " + follow() + " --methods direct,closest -q", "closest");
  expect_usage_error("follow-train " + follow() + " -q", "-o");
  expect_usage_error("follow-bench " + follow() + " --methods direct --split validation -q", "--split");
  expect_usage_error("follow-train " + follow() + " -o x.fsq --traces dutch -q", "--traces");
  std::ofstream(fs::path(dir_) / "broken.json") << "{\"format\": \"foresight-person-trajectories\", \"version\": 1, "
                                                   "\"dt_s\": 1.5, \"trajectories\": [{\"name\": \"x\", \"from\": "
                                                   "\"attic\", \"to\": \"office\", \"split\": \"train\", "
                                                   "\"positions\": [[1.5, 10], [2, 10]]}]}";
  expect_usage_error(
      "follow-train " + follow() + " --trajectories " + file("broken.json") + " -o " + file("p.fsq") + " -q",
      "trajectories[0].from");
  EXPECT_FALSE(fs::exists(fs::path(dir_) / "p.fsq"));
  std::ofstream(fs::path(dir_) / "bad.fsq") << "not a q-table";
  expect_usage_error("follow-bench " + follow() + " --policy " + file("bad.fsq") + " -q", "bad.fsq");
  std::ofstream(fs::path(dir_) / "wall.json") << "{\"format\": \"foresight-person-trajectories\", \"version\": 1, "
                                                 "\"dt_s\": 1.5, \"trajectories\": [{\"name\": \"x\", \"from\": "
                                                 "\"entrance\", \"to\": \"office\", \"split\": \"test\", "
                                                 "\"positions\": [[1.5, 10], [0.1, 0.1]]}]}";
  expect_usage_error("follow-bench " + follow() + " --methods direct --trajectories " + file("wall.json") + " -q",
                     "outside the mapped free space");
}

}  // namespace
}  // namespace foresight
