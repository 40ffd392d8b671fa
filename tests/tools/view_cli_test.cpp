// `foresight view` on a hand-built map: the page and its --json summary; and
// bad input (a corrupt artifact, an episode that is broken, of an unknown
// kind, without the map's checksum or of another map, a policy of another
// map, a wrong output name): one line, exit code 2, no page written. The
// episode kinds themselves are viewed where the benches write them
// (follow_cli_test, assist_cli_test, find_bench_cli_test).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "render/render_map_fixture.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using test::CliRun;

class ViewCli : public test::CliFixture {
 protected:
  ViewCli() : CliFixture("view_cli") {}
  void SetUp() override {
    CliFixture::SetUp();
    save_artifact(test::render_map_fixture(), path("tiny.fsm"));
  }
  std::string file(const std::string& name) const { return "'" + path(name) + "'"; }
  bool exists(const std::string& name) const { return fs::exists(fs::path(dir_) / name); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  // A search episode of two steps on the tiny map, recorded with checksum `crc`.
  std::string search_episode(std::uint32_t crc) const {
    const std::string uniform = "AACAPgAAgD4AAIA+AACAPg==";  // four float32 0.25
    return "{\"format\": \"foresight-search-episode\", \"version\": 1, \"artifact_crc32\": " + std::to_string(crc) +
           ", \"found\": true, \"steps\": [{\"t\": 0, \"robot\": [1, 1.5, 0], \"person\": [4, 1.5], \"goal\": 3, "
           "\"belief_f32\": \"" +
           uniform +
           "\"}, {\"t\": 1.5, \"robot\": [2, 1.5, 0], \"person\": [4, 1.5], "
           "\"goal\": 3, \"belief_f32\": \"" +
           uniform + "\"}]}";
  }
};

TEST_F(ViewCli, WritesOnePageAndSaysSoInJson) {
  const CliRun r = run("view " + file("tiny.fsm") + " -o " + file("tiny.html") + " --json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["nodes"], 4);
  EXPECT_EQ(j["edges"], 3);
  EXPECT_EQ(j["steps"], 0);
  EXPECT_EQ(j["bytes"].get<std::size_t>(), fs::file_size(fs::path(dir_) / "tiny.html"));
  EXPECT_NE(test::slurp(fs::path(dir_) / "tiny.html").find("\"name\":\"tiny\""), std::string::npos);
  // An episode recorded on this map.
  write("ep.json", search_episode(artifact_checksum(test::render_map_fixture())));
  const CliRun e =
      run("view " + file("tiny.fsm") + " -o " + file("ep.html") + " --episode " + file("ep.json") + " --json -q");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(json::parse(e.out)["steps"], 2);
}

TEST_F(ViewCli, BadInputGivesOneLineAndNoPage) {
  const std::string page = " -o " + file("out.html") + " -q";
  // A corrupt artifact.
  const std::string bytes = test::slurp(path("tiny.fsm"));
  write("cut.fsm", bytes.substr(0, bytes.size() / 2));
  expect_usage_error("view " + file("cut.fsm") + page, "cut.fsm");
  std::string flipped = bytes;
  flipped[flipped.size() - 3] ^= 0x20;
  write("flipped.fsm", flipped);
  expect_usage_error("view " + file("flipped.fsm") + page, "flipped.fsm");
  // Episodes: broken JSON, another kind of file, no checksum, another map's, a node of another map.
  const std::uint32_t crc = artifact_checksum(test::render_map_fixture());
  write("broken.json", search_episode(crc).substr(0, 80));
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("broken.json"), "broken.json: json");
  write("other.json", "{\"format\": \"foresight-person-trajectories\"}");
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("other.json"), "other.json: format");
  std::string unsigned_episode = search_episode(crc);
  unsigned_episode.replace(unsigned_episode.find("\"artifact_crc32\""),
                           std::string("\"artifact_crc32\": ").size() + std::to_string(crc).size() + 2, "");
  write("unsigned.json", unsigned_episode);
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("unsigned.json"),
                     "unsigned.json: artifact_crc32: missing");
  write("foreign.json", search_episode(crc ^ 1u));
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("foreign.json"),
                     "foreign.json: artifact_crc32: recorded on another map");
  std::string far = search_episode(crc);
  far.replace(far.find("\"goal\": 3"), 9, "\"goal\": 7");
  write("far.json", far);
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("far.json"), "steps[0].goal");
  expect_usage_error("view " + file("tiny.fsm") + page + " --episode " + file("missing.json"), "missing.json");
  // A policy trained on another graph.
  QTableFile foreign_policy;
  foreign_policy.manifest["graph_fingerprint"] = "0123456789abcdef";
  save_q_tables(foreign_policy, path("foreign.fsq"));
  expect_usage_error("view " + file("tiny.fsm") + page + " --policy " + file("foreign.fsq"), "graph_fingerprint");
  write("junk.fsq", "not a q-table");
  expect_usage_error("view " + file("tiny.fsm") + page + " --policy " + file("junk.fsq"), "junk.fsq");
  // Usage.
  expect_usage_error("view " + file("tiny.fsm") + " -o " + file("out.png") + " -q", "must end in .html");
  expect_usage_error("view " + file("tiny.fsm") + " -q", "-o");
  EXPECT_FALSE(exists("out.html"));
  EXPECT_FALSE(exists("out.png"));
}

}  // namespace
}  // namespace foresight
