// robot.footprint / robot.footprint_inflation_m in the scenario: accepted
// forms and every error naming the field and its line:column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

class FootprintScenario : public testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("footprint-scenario"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& robot_block) const {
    const std::string path = dir_ + "/scenario.yaml";
    std::ofstream out(path);
    out << "map: " << test::fixtures_dir() << "/maps/grey_p5.yaml\n" << robot_block;
    return path;
  }
  std::optional<InputError> error(const std::string& robot_block) const {
    try {
      load_scenario(write(robot_block));
    } catch (const InputError& e) {
      return e;
    }
    return std::nullopt;
  }
  std::string dir_;
};

TEST_F(FootprintScenario, PolygonWithInflation) {
  const Scenario s = load_scenario(write(
      "robot:\n  footprint: [[0.5, 0.2], [-0.5, 0.2], [-0.5, -0.2], [0.5, -0.2]]\n  footprint_inflation_m: 0.05\n"));
  ASSERT_EQ(s.parameters.robot.footprint.size(), 4u);
  EXPECT_DOUBLE_EQ(s.parameters.robot.footprint_inflation_m, 0.05);
}

TEST_F(FootprintScenario, DefaultsToNoInflation) {
  const Scenario s = load_scenario(write("robot: {footprint: [[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2]]}\n"));
  EXPECT_DOUBLE_EQ(s.parameters.robot.footprint_inflation_m, 0.0);
}

struct Case {
  const char* robot;
  const char* field;
  const char* problem;
  const char* where;  // "line L, column C" as the reader prints it
};

TEST_F(FootprintScenario, ErrorsNameTheFieldAndPosition) {
  const Case cases[] = {
      {"robot:\n  footprint: [[0, 0], [1, 0], [0, 1]]\n  footprint_inflation_m: -0.1\n", "robot.footprint_inflation_m",
       "must be >= 0", "line 4"},
      {"robot:\n  radius_m: 0.3\n  footprint_inflation_m: 0.1\n", "robot.footprint_inflation_m",
       "needs robot.footprint", "line 4"},
      {"robot:\n  footprint: [[0, 0], [3, 1], [3, 0], [0, 2]]\n", "robot.footprint", "edges cross", "line 3"},
      {"robot:\n  footprint: [[0, 0], [500, 0], [0, 1]]\n", "robot.footprint", "more than 100 m", "line 3"},
      {"robot:\n  footprint: [[0, 0], [1, 0], [x, 1]]\n", "robot.footprint[2][0]", "must be a number", "line 3"},
      {"robot:\n  footprint_margin: 0.1\n", "robot.footprint_margin", "unknown key", "line 3"},
  };
  for (const Case& c : cases) {
    const auto e = error(c.robot);
    ASSERT_TRUE(e) << c.robot;
    EXPECT_EQ(e->field(), c.field) << e->what();
    EXPECT_NE(e->problem().find(c.problem), std::string::npos) << e->what();
    EXPECT_NE(std::string(e->what()).find(c.where), std::string::npos) << e->what();
  }
}

}  // namespace
}  // namespace foresight
