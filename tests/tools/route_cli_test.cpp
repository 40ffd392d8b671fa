// `foresight route` end to end: JSON shape, determinism, pictures, and the
// exit codes (1 no route, 2 bad input, each with one line on stderr).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_paths.hpp"
#include "tools/cli_runner.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using test::CliRun;

// One compile of find1 with the 1.6 x 0.5 m cart for every test here.
class RouteCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::make_temp_dir("route-cli"));
    compiled_ = new std::string(*dir_ + "/cart.fsm");
    const CliRun r = test::run_cli(*dir_, "compile '" + test::source_dir() +
                                              "/docs/images/route_find1_cart.yaml' -o '" + *compiled_ + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete compiled_;
  }
  CliRun route(const std::string& args) const { return test::run_cli(*dir_, "route '" + *compiled_ + "' " + args); }
  static std::size_t lines(const std::string& s) {
    return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
  }
  static std::string* dir_;
  static std::string* compiled_;
};
std::string* RouteCli::dir_ = nullptr;
std::string* RouteCli::compiled_ = nullptr;

TEST_F(RouteCli, JsonHasWaypointsAndLength) {
  const CliRun r = route("--from 4.5,2.5,0 --to 35.5,18 --json --seed 3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["waypoints"].is_array());
  ASSERT_GE(j["waypoints"].size(), 2u);
  for (const auto& w : j["waypoints"]) {
    ASSERT_TRUE(w.is_array());
    ASSERT_EQ(w.size(), 3u);
  }
  EXPECT_DOUBLE_EQ(j["waypoints"][0][0].get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(j["waypoints"][0][2].get<double>(), 0.0);
  EXPECT_NEAR(j["waypoints"].back()[1].get<double>(), 18.0, 1e-9);
  const double length = j["length_m"].get<double>();
  EXPECT_GE(length, j["straight_length_m"].get<double>());
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["footprint"]["kind"], "polygon");
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(RouteCli, SameSeedSameOutputAndNodeGoals) {
  const CliRun a = route("--from 4.5,2.5 --to 5 --json --quiet");
  const CliRun b = route("--from 4.5,2.5 --to 5 --json --quiet");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["to"]["node"], 5);
  EXPECT_TRUE(j["from"][2].is_null());
}

TEST_F(RouteCli, PictureAndRenderRoute) {
  const std::string svg = *dir_ + "/route.svg", json = *dir_ + "/route.json", png = *dir_ + "/again.png";
  const CliRun r = route("--from 4.5,2.5,0 --to 24,2.5 -o '" + svg + "' --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(json) << r.out;
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_NE(test::slurp(svg).find("<svg"), std::string::npos);
  const CliRun again = test::run_cli(*dir_, "render '" + *compiled_ + "' --route '" + json + "' -o '" + png + "' -q");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST_F(RouteCli, RenderRejectsABadRouteFile) {
  const std::string json = *dir_ + "/bad_route.json", png = *dir_ + "/bad.png";
  for (const char* text : {"{\"waypoints\": [[1, 2, 0]]}", "{\"waypoints\": [[1, 2]]}", "[1, 2]", "not json"}) {
    std::ofstream(json) << text;
    const CliRun r = test::run_cli(*dir_, "render '" + *compiled_ + "' --route '" + json + "' -o '" + png + "' -q");
    EXPECT_EQ(r.exit_code, 2) << text << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("bad_route.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(png));
  }
}

TEST_F(RouteCli, NoRouteIsExitOneWithOneLine) {
  const CliRun r = route("--from 4.5,2.5,0 --to 35.5,18 --max-iterations 1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("no route"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(RouteCli, BadInputIsExitTwoWithOneLine) {
  const struct {
    const char* args;
    const char* mention;
  } cases[] = {
      {"--from 0.1,0.1 --to 5", "inside a wall"},        // start in the outer wall
      {"--from 4.5,2.5 --to 0.1,0.1", "inside a wall"},  // goal in the outer wall
      {"--from 4.5,2.5 --to 500,2", "outside the map"},
      {"--from 4.5,2.5 --to 99999", "does not exist"},
      {"--from 4.5,2.5 --to 1.5", "does not exist"},
      {"--from 4.5,abc --to 5", "--from"},
      {"--from 4.5 --to 5", "--from"},
      {"--from 4.5,2.5,0,1 --to 5", "--from"},
      {"--from 4.5,2.5 --to 1,2,3", "--to"},
      {"--from 4.5,2.5", "missing --to"},
      {"--from 4.5,2.5 --to 5 --seed -1", "--seed"},
      {"--from 4.5,2.5 --to 5 -o route.gif", ".png or .svg"},
  };
  for (const auto& c : cases) {
    const CliRun r = route(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.mention), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

}  // namespace
}  // namespace foresight
