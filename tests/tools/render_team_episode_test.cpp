// `foresight render --team-episode` on a hand-built team episode over the
// drawing tests' small map: every robot's path and marker in its own colour
// (counted in pixels inside the map), less path at an earlier step, and the
// bad files (no robots, another map, wrong sizes) as one-line usage errors
// that leave no picture.
#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "foresight/render/palette.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "render/render_map_fixture.hpp"
#include "team_episode_file.hpp"
#include "team_episode_overlay.hpp"
#include "tools/cli_fixture.hpp"

namespace foresight {
namespace {

using json = nlohmann::ordered_json;
using test::CliRun;
using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

// Two robots on the fixture map (5 m x 3 m, nodes along y = 1.5 m): robot 0
// drives from node 0 to node 1 along y = 1.5 m, robot 1 from (4, 2.4) to
// (3, 2.4); a uniform belief.
cli::TeamEpisodeFile two_robots(const CompiledMap& map) {
  cli::TeamEpisodeFile f;
  f.environment = "tiny";
  f.method = "coordinated";
  f.selector = "limited";
  f.robots = 2;
  f.robot_path_m = {1.0, 1.0};
  for (int i = 0; i <= 4; ++i) {
    search::TeamEpisodeStep s;
    s.time_s = 1.5 * i;
    s.robots = {{1.0 + 0.25 * i, 1.5}, {4.0 - 0.25 * i, 2.4}};
    s.robot_headings_rad = {0.0, 3.14159};
    s.goals = {NodeId(1), NodeId(2)};
    s.person = {4.0, 1.0};
    s.belief = search::Belief::Constant(static_cast<Eigen::Index>(map.node_count()), 0.25);
    f.steps.push_back(s);
  }
  return f;
}

class RenderTeamEpisode : public test::CliFixture {
 protected:
  RenderTeamEpisode() : CliFixture("render_team_episode") {}
  void SetUp() override {
    CliFixture::SetUp();
    map_ = test::render_map_fixture();
    save_artifact(map_, path("tiny.fsm"));
  }
  void write(const std::string& name, const json& j) const { std::ofstream(path(name)) << j.dump(1); }
  // Pixels of exactly `c` inside the map's frame of the picture that
  // `render --no-labels --team-episode` draws of `episode` at `step`.
  long count_in_map(const std::string& png, const cli::TeamEpisodeFile& episode, std::optional<long long> step,
                    render::Rgb c) const {
    RenderOptions options;
    options.title = "tiny";
    options.labels = false;
    options.belief = cli::team_episode_overlay(map_, episode, step);
    const RenderGeometry geo = render_geometry(map_, options);
    SurfacePtr s(cairo_image_surface_create_from_png(png.c_str()), cairo_surface_destroy);
    EXPECT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(s.get()), geo.width_px);
    EXPECT_EQ(cairo_image_surface_get_height(s.get()), geo.height_px);
    cairo_surface_flush(s.get());
    const unsigned char* data = cairo_image_surface_get_data(s.get());
    const int stride = cairo_image_surface_get_stride(s.get());
    const auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255.0)); };
    const std::uint32_t want = (byte(c.r) << 16) | (byte(c.g) << 8) | byte(c.b);
    long n = 0;
    for (int y = static_cast<int>(geo.map_top_px); y < static_cast<int>(geo.map_top_px + geo.map_height_px); ++y) {
      for (int x = static_cast<int>(geo.map_left_px); x < static_cast<int>(geo.map_left_px + geo.map_width_px); ++x) {
        std::uint32_t v;
        std::memcpy(&v, data + y * stride + 4 * x, 4);
        if ((v & 0xffffff) == want) ++n;
      }
    }
    return n;
  }
  std::string tiny() const { return "'" + path("tiny.fsm") + "'"; }
  CompiledMap map_;
};

TEST_F(RenderTeamEpisode, EveryRobotIsDrawnInItsOwnColour) {
  const cli::TeamEpisodeFile episode = two_robots(map_);
  write("team.json", cli::team_episode_json(map_, episode));
  const CliRun r = run("render " + tiny() + " --team-episode '" + path("team.json") + "' --no-labels -o '" +
                       path("team.png") + "' -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long robot0 = count_in_map(path("team.png"), episode, std::nullopt, render::team_robot_color(0));
  const long robot1 = count_in_map(path("team.png"), episode, std::nullopt, render::team_robot_color(1));
  const long robot2 = count_in_map(path("team.png"), episode, std::nullopt, render::team_robot_color(2));
  // A 1 m path ~3.5 px wide at ~320 px/m, the marker and the goal ring: well over 500 pixels each.
  EXPECT_GT(robot0, 500);
  EXPECT_GT(robot1, 500);
  EXPECT_EQ(robot2, 0) << "a third robot's colour in a team of two";
  EXPECT_EQ(count_in_map(path("team.png"), episode, std::nullopt, render::kColorRobot), 0)
      << "the one-robot picture's robot drawn too";

  // At step 0 there is no path yet: only the markers and rings.
  const CliRun first = run("render " + tiny() + " --team-episode '" + path("team.json") +
                           "' --episode-step 0 --no-labels -o '" + path("first.png") + "' -q");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const long robot0_first = count_in_map(path("first.png"), episode, 0, render::team_robot_color(0));
  EXPECT_GT(robot0_first, 50);
  EXPECT_LT(robot0_first + 300, robot0) << "the path to the last step adds pixels of robot 0's colour";
}

TEST_F(RenderTeamEpisode, BadFilesAreOneLineUsageErrorsWithoutAPicture) {
  const json good = cli::team_episode_json(map_, two_robots(map_));
  const auto expect_refused = [&](const json& j, const std::string& mention) {
    write("bad.json", j);
    expect_usage_error("render " + tiny() + " --team-episode '" + path("bad.json") + "' -o '" + path("bad.png") + "'",
                       mention);
    EXPECT_FALSE(std::filesystem::exists(path("bad.png"))) << mention;
  };
  json none = good;
  none["robots"] = 0;
  expect_refused(none, "robots: 0 must be 1 .. 64");
  json other_map = good;
  other_map["artifact_crc32"] = good["artifact_crc32"].get<std::uint32_t>() ^ 1u;
  expect_refused(other_map, "artifact_crc32: recorded on another map");
  json missing_robot = good;
  missing_robot["steps"][2]["robots"].erase(1);
  expect_refused(missing_robot, "steps[2].robots: must be an array of 2 entries");
  json bad_goal = good;
  bad_goal["steps"][1]["goals"][0] = 4;
  expect_refused(bad_goal, "steps[1].goals[0]: node id out of range");
  write("team.json", good);
  expect_usage_error(
      "render " + tiny() + " --team-episode '" + path("team.json") + "' --episode-step 5 -o '" + path("bad.png") + "'",
      "--episode-step: 5 is past the episode's last step (4)");
  expect_usage_error(
      "render " + tiny() + " --team-episode '" + path("team.json") + "' --belief -o '" + path("bad.png") + "'",
      "--team-episode cannot be combined");
  EXPECT_FALSE(std::filesystem::exists(path("bad.png")));
}

}  // namespace
}  // namespace foresight
