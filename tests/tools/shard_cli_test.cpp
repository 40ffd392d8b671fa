// End-to-end tests of `find-bench --shard K/N` and `foresight merge` on
// data/find1 (a few runs, POMCP included): the merge equals the unsharded
// --json byte for byte for N = 1, 2, 3 and any order of the parts, and every
// refusal is one line, exit code 2 and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using test::CliRun;
using test::slurp;

class ShardCli : public test::CliFixture {
 protected:
  ShardCli() : CliFixture("shard_cli") {}

  void SetUp() override {
    CliFixture::SetUp();
    const CliRun c = run("compile " + data_arg("find1/scenario.yaml") + " -o '" + path("find1.fsm") + "' --quiet");
    ASSERT_EQ(c.exit_code, 0) << c.err;
  }

  // The bench's arguments but --shard; --name keeps the environment name.
  std::string bench(const std::string& extra = "", int seed = 9) const {
    return "find-bench '" + path("find1.fsm") + "' --name find1 --runs 7 --seed " + std::to_string(seed) +
           " --methods greedy,one-step,pomcp --pomcp-simulations 40 "
           "--pomcp-particles 100 --max-time 900 --quiet --threads 2" +
           extra;
  }

  // Shard k of n written to part-k-of-n.json; its path, quoted.
  std::string shard(int k, int n, const std::string& extra = "") const {
    const std::string part = path("part-" + std::to_string(k) + "-of-" + std::to_string(n) + ".json");
    const CliRun r =
        run(bench(extra) + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o '" + part + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    return "'" + part + "'";
  }

  // merge <parts> -o merged.json; the merged bytes (empty when refused).
  std::string merge(const std::string& parts, int expected_exit = 0) const {
    const std::string merged = path("merged.json");
    fs::remove(merged);
    const CliRun r = run("merge " + parts + " -o '" + merged + "' --quiet");
    EXPECT_EQ(r.exit_code, expected_exit) << parts << "\n" << r.err;
    return slurp(merged);
  }

  // A refused merge: exit 2, one line naming `mention`, no output file.
  void expect_refused(const std::string& parts, const std::string& mention) const {
    const std::string merged = path("merged.json");
    fs::remove(merged);
    const CliRun r = run("merge " + parts + " -o '" + merged + "'");
    EXPECT_EQ(r.exit_code, 2) << parts << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << "expected '" << mention << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(merged));
  }
};

TEST_F(ShardCli, MergeEqualsTheUnshardedJsonForAnySplitAndOrder) {
  const CliRun whole = run(bench(" --json"));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  ASSERT_FALSE(whole.out.empty());
  EXPECT_EQ(merge(shard(1, 1)), whole.out);
  const std::string a = shard(1, 2), b = shard(2, 2);
  EXPECT_EQ(merge(a + " " + b), whole.out);
  EXPECT_EQ(merge(b + " " + a), whole.out);
  const std::string p1 = shard(1, 3), p2 = shard(2, 3), p3 = shard(3, 3);
  EXPECT_EQ(merge(p1 + " " + p2 + " " + p3), whole.out);
  EXPECT_EQ(merge(p3 + " " + p1 + " " + p2), whole.out);
  EXPECT_EQ(merge(p2 + " " + p3 + " " + p1), whole.out);
}

TEST_F(ShardCli, PartCarriesTheHeaderAndOneRecordPerRun) {
  const CliRun r = run(bench(" --shard 2/3 --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json part = json::parse(r.out);
  EXPECT_EQ(part.at("format"), "foresight-bench-part");
  EXPECT_EQ(part.at("format_version"), 1);
  EXPECT_EQ(part.at("command"), "find-bench");
  const CliRun version = run("--version");
  EXPECT_EQ(part.at("program_version").get<std::string>() + "\n", version.out);
  EXPECT_EQ(part.at("seed"), 9);
  EXPECT_EQ(part.at("map").get<std::string>().size(), 16u);
  EXPECT_EQ(part.at("shard"), (json{{"k", 2}, {"n", 3}}));
  EXPECT_EQ(part.at("runs"), 7);
  EXPECT_EQ(part.at("run_range"), (json{2, 4}));  // floor(7/3), floor(14/3)
  const json& args = part.at("arguments");
  EXPECT_EQ(args.at("runs"), "7");
  EXPECT_EQ(args.at("max-time"), "900");
  EXPECT_EQ(args.at("pomcp-particles"), "100");
  EXPECT_EQ(args.at("one-step-move"), "time-step") << "defaults are listed";
  EXPECT_FALSE(args.contains("time-limit")) << "options not given and without a default are not";
  for (const char* ignored : {"threads", "quiet", "json", "shard", "output", "input"}) {
    EXPECT_FALSE(args.contains(ignored)) << ignored;
  }
  EXPECT_TRUE(part.at("document").at("methods").is_null());
  EXPECT_EQ(part.at("document").at("runs"), 7);
  const json& methods = part.at("records").at("methods");
  ASSERT_EQ(methods.size(), 3u);
  EXPECT_EQ(methods[2].at("method"), "pomcp");
  EXPECT_EQ(methods[2].at("search_time_s").size(), 2u);
}

TEST_F(ShardCli, MergeRefusesIncompleteOrMismatchedParts) {
  const std::string p1 = shard(1, 3), p2 = shard(2, 3), p3 = shard(3, 3);
  expect_refused(p1 + " " + p3, "missing 2/3");
  expect_refused(p1 + " " + p2 + " " + p2 + " " + p3, "2/3 given twice");
  const std::string other_seed = "'" + path("seed.json") + "'";
  ASSERT_EQ(run(bench(" --shard 2/3 -o " + other_seed, 10)).exit_code, 0);
  expect_refused(p1 + " " + other_seed + " " + p3, "another seed");
  const std::string other_args = "'" + path("args.json") + "'";
  ASSERT_EQ(run(bench(" --time-limit 300 --shard 2/3 -o " + other_args)).exit_code, 0);
  expect_refused(p1 + " " + other_args + " " + p3, "other arguments");
  const std::string other_split = "'" + path("split.json") + "'";
  ASSERT_EQ(run(bench(" --shard 2/4 -o " + other_split)).exit_code, 0);
  expect_refused(p1 + " " + other_split + " " + p3, "one split only");
  // Another map: find2 under the same name and arguments.
  const CliRun c = run("compile " + data_arg("find2/scenario.yaml") + " -o '" + path("find2.fsm") + "' --quiet");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string other_map = "'" + path("map.json") + "'";
  std::string cmd = bench(" --shard 2/3 -o " + other_map);
  cmd.replace(cmd.find(path("find1.fsm")), path("find1.fsm").size(), path("find2.fsm"));
  ASSERT_EQ(run(cmd).exit_code, 0);
  expect_refused(p1 + " " + other_map + " " + p3, "another map");
  // Another version, and corrupt parts: edited copies of part 2.
  json part = json::parse(slurp(path("part-2-of-3.json")));
  part["program_version"] = "foresight 0.0.1";
  std::ofstream(path("version.json")) << part.dump();
  expect_refused(p1 + " '" + path("version.json") + "' " + p3, "another version");
  const std::string text = slurp(path("part-2-of-3.json"));
  std::ofstream(path("truncated.json")) << text.substr(0, text.size() / 2);
  expect_refused(p1 + " '" + path("truncated.json") + "' " + p3, "truncated.json: json");
  part = json::parse(text);
  part["records"]["methods"][0]["search_time_s"].erase(0);
  std::ofstream(path("short.json")) << part.dump();
  expect_refused(p1 + " '" + path("short.json") + "' " + p3, "short.json: records.methods[0].search_time_s");
  std::ofstream(path("other.json")) << R"({"format": "something else"})";
  expect_refused(p1 + " '" + path("other.json") + "' " + p3, "other.json: format");
  expect_refused(p1 + " '" + path("absent.json") + "' " + p3, "absent.json: file: cannot open");
}

TEST_F(ShardCli, BadShardSpecsAreUsageErrors) {
  const std::string out = " -o '" + path("p.json") + "'";
  for (const char* spec : {"0/3", "4/3", "1/0", "1", "a/3", "-1/3", "1/3/3", "1/"}) {
    expect_usage_error(bench(" --shard " + std::string(spec) + out), "--shard");
  }
  expect_usage_error(bench(" --shard 1/3"), "-o PART.json or --json");
  expect_usage_error(bench(" --shard 1/3 --plot x.svg" + out), "--plot cannot be sharded");
  expect_usage_error(bench(out), "-o is for the part file");
  EXPECT_FALSE(fs::exists(path("p.json")));
  expect_usage_error("merge", "missing part files");
}

// Shards of one bench command merged back: parts 1..n, merged in reverse order.
class ShardMergeFixture : public test::CliFixture {
 protected:
  explicit ShardMergeFixture(const char* name) : CliFixture(name) {}
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  // Parts 1..n of `bench` merged in reverse order; the merged bytes.
  std::string sharded(const std::string& bench, int n) const {
    std::string parts;
    for (int k = n; k >= 1; --k) {
      const std::string part = file("part" + std::to_string(k) + ".json");
      const CliRun r = run(bench + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o " + part);
      EXPECT_EQ(r.exit_code, 0) << r.err;
      parts += " " + part;
    }
    const CliRun m = run("merge" + parts + " -o " + file("merged.json") + " -q");
    EXPECT_EQ(m.exit_code, 0) << m.err;
    return slurp(path("merged.json"));
  }
};

// follow-bench and assist-bench shards, and follow-train split by start,
// on data/follow with short trainings.
class ShardFollowCli : public ShardMergeFixture {
 protected:
  ShardFollowCli() : ShardMergeFixture("shard_follow_cli") {}
  static std::string follow() { return data_arg("follow/scenario.yaml"); }
  std::string train(const std::string& extra, int seed = 4) const {
    return "follow-train " + follow() + " --trajectories " + file("t.json") +
           " --episodes 30 --particles 30 -q --seed " + std::to_string(seed) + extra;
  }
  void SetUp() override {
    CliFixture::SetUp();
    CliRun r = run("follow-trajectories " + follow() + " -o " + file("t.json") + " --seed 3 --per-route 3 -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = run(train(" -o " + file("whole.fsq")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST_F(ShardFollowCli, FollowBenchMergeEqualsTheUnshardedJson) {
  const std::string bench = "follow-bench " + follow() + " --trajectories " + file("t.json") + " --policy " +
                            file("whole.fsq") + " --runs 7 --seed 2 --particles 40 -q --threads 2";
  const CliRun whole = run(bench + " --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(sharded(bench, 3), whole.out);
  EXPECT_EQ(sharded(bench, 2), whole.out);
}

TEST_F(ShardFollowCli, AssistBenchMergeEqualsTheUnshardedJson) {
  CliRun r = run("compile " + data_arg("find1/scenario.yaml") + " -o " + file("find1.fsm") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("follow-train " + file("find1.fsm") + " -o " + file("find1.fsq") + " --episodes 20 --particles 30 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bench = "assist-bench " + file("find1.fsm") + " --policy " + file("find1.fsq") +
                            " --runs 3 --seed 2 --duration-s 180 --particles 40 --selector limited -q --threads 2";
  const CliRun whole = run(bench + " --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(sharded(bench, 3), whole.out);
  expect_usage_error(bench + " --shard 1/2 --json --plot " + file("x.svg"), "--plot cannot be sharded");
}

TEST_F(ShardFollowCli, TrainingSplitByStartMergesIntoTheSameFile) {
  // The three starts of data/follow, each its own part, merged in any order.
  const std::vector<std::string> starts = {"entrance", "office", "meeting"};
  std::string parts, reversed;
  for (const std::string& s : starts) {
    const CliRun r = run(train(" --start " + s + " -o " + file(s + ".fsq")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    parts += " " + file(s + ".fsq");
    reversed = " " + file(s + ".fsq") + reversed;
  }
  const std::string whole = slurp(path("whole.fsq"));
  ASSERT_FALSE(whole.empty());
  for (const std::string& order : {parts, reversed}) {
    fs::remove(path("merged.fsq"));
    const CliRun m = run("merge-policies" + order + " -o " + file("merged.fsq") + " -q");
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_TRUE(slurp(path("merged.fsq")) == whole) << "merged policy differs from one follow-train run";
  }
  const auto refused = [&](const std::string& args, const std::string& mention) {
    fs::remove(path("merged.fsq"));
    const CliRun m = run("merge-policies" + args + " -o " + file("merged.fsq"));
    EXPECT_EQ(m.exit_code, 2) << args << "\n" << m.err;
    EXPECT_EQ(std::count(m.err.begin(), m.err.end(), '\n'), 1) << m.err;
    EXPECT_NE(m.err.find(mention), std::string::npos) << "expected '" << mention << "' in: " << m.err;
    EXPECT_FALSE(fs::exists(path("merged.fsq")));
  };
  refused(" " + file("entrance.fsq") + " " + file("meeting.fsq"), "missing start 'office'");
  refused(parts + " " + file("office.fsq"), "'office' given twice");
  ASSERT_EQ(run(train(" --start office -o " + file("seed5.fsq"), 5)).exit_code, 0);
  refused(" " + file("entrance.fsq") + " " + file("seed5.fsq") + " " + file("meeting.fsq"), "differs from");
  refused(" " + file("entrance.fsq") + " " + file("whole.fsq"), "not a part of `follow-train --start`");
  std::ofstream(path("broken.fsq")) << "not a q-table file";
  refused(" " + file("entrance.fsq") + " " + file("broken.fsq"), "broken.fsq");
  expect_usage_error(train(" --start hall -o " + file("x.fsq")), "--start: 'hall'");
}

// With the "vouch" check each part carries its own start's verdict
// (manifest "vouch.<start>"): the merge unites them, and the merged file is
// still the one follow-train writes in a single run.
TEST_F(ShardFollowCli, VouchedTrainingSplitByStartMergesIntoTheSameFile) {
  ASSERT_EQ(run(train(" --variant vouch -o " + file("whole_vouch.fsq"))).exit_code, 0);
  std::string parts;
  for (const char* s : {"entrance", "office", "meeting"}) {
    const CliRun r =
        run(train(" --variant vouch --start " + std::string(s) + " -o " + file(std::string(s) + "_vouch.fsq")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    parts += " " + file(std::string(s) + "_vouch.fsq");
  }
  const CliRun m = run("merge-policies" + parts + " -o " + file("merged_vouch.fsq") + " -q");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const std::string whole = slurp(path("whole_vouch.fsq"));
  EXPECT_NE(whole.find("vouch.office"), std::string::npos);
  EXPECT_TRUE(slurp(path("merged_vouch.fsq")) == whole) << "merged policy differs from one follow-train run";
}

// known-bench: every shard trains the same tables, then runs its block of
// the test runs numbered over both of known_a's sets (basic, with_cycles).
class ShardKnownCli : public ShardMergeFixture {
 protected:
  ShardKnownCli() : ShardMergeFixture("shard_known_cli") {}
};

TEST_F(ShardKnownCli, KnownBenchMergeEqualsTheUnshardedJson) {
  const std::string bench =
      "known-bench " + data_arg("known_a") + " --runs-per-trajectory 3 --episodes 300 --seed 5 -q --threads 2";
  const CliRun whole = run(bench + " --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  ASSERT_EQ(json::parse(whole.out).at("sets").size(), 2u);
  EXPECT_EQ(sharded(bench, 2), whole.out);
  EXPECT_EQ(sharded(bench, 7), whole.out) << "blocks that straddle the two sets";
  const CliRun part = run(bench + " --shard 1/2 --json");
  ASSERT_EQ(part.exit_code, 0) << part.err;
  const json p = json::parse(part.out);
  EXPECT_EQ(p.at("command"), "known-bench");
  EXPECT_EQ(p.at("runs"), 105);  // (15 basic + 20 with cycles) trajectories x 3
  EXPECT_TRUE(p.at("document").at("sets").is_null());
  EXPECT_EQ(p.at("records").at("sets")[1].at("block"), (json{0, 7}));  // runs 45..51 of the 105
  expect_usage_error(bench + " --shard 1/2 --json --episode-image " + file("x.png"),
                     "--episode-image cannot be sharded");
  expect_usage_error(bench + " --shard 1/2 --json --save-q-tables " + file("x.fsq"),
                     "--save-q-tables cannot be sharded");
}

}  // namespace
}  // namespace foresight
