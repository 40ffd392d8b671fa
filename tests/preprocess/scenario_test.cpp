// Scenario loading: the full schema, defaults, and one error per rule.
// Fixtures: tests/fixtures/scenarios (broken ones under broken/).
#include "foresight/preprocess/scenario.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "foresight/runtime/core/input_error.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

std::string scenario_fixture(const std::string& name) { return test::fixtures_dir() + "/scenarios/" + name; }

std::string normal(const std::string& path) { return fs::weakly_canonical(path).string(); }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<InputError> scenario_error(const std::string& path) {
  try {
    load_scenario(path);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got: " << e.what();
    return std::nullopt;
  }
  ADD_FAILURE() << "expected InputError for " << path << ", nothing was thrown";
  return std::nullopt;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ------------------------------------------------------------- valid files

TEST(Scenario, FullSchemaIsRead) {
  const std::string path = scenario_fixture("full.yaml");
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.source_path, path);
  EXPECT_EQ(normal(s.map_path), normal(test::fixtures_dir() + "/maps/grey_p5.yaml"));
  EXPECT_EQ(s.text, read_file(path));

  const AgentParameters& p = s.parameters;
  EXPECT_DOUBLE_EQ(p.robot.radius_m, 0.3);
  EXPECT_DOUBLE_EQ(p.robot.speed_mps, 0.8);
  EXPECT_DOUBLE_EQ(p.robot.fov_deg, 90.0);
  EXPECT_DOUBLE_EQ(p.robot.range_m, 8.0);
  EXPECT_DOUBLE_EQ(p.robot.rotate_s, 4.0);
  EXPECT_TRUE(p.robot.footprint.empty());
  EXPECT_DOUBLE_EQ(p.human.radius_m, 0.25);
  EXPECT_DOUBLE_EQ(p.human.speed_min_mps, 0.6);
  EXPECT_DOUBLE_EQ(p.human.speed_max_mps, 1.1);
  EXPECT_DOUBLE_EQ(p.human.wait_min_s, 5.0);
  EXPECT_DOUBLE_EQ(p.human.wait_max_s, 30.0);
  EXPECT_EQ(p.human.visits, 3);
  EXPECT_DOUBLE_EQ(p.sensor.false_negative_near, 0.02);
  EXPECT_DOUBLE_EQ(p.sensor.false_negative_far, 0.2);
  EXPECT_EQ(p.dynamic_obstacles.count_min, 1);
  EXPECT_EQ(p.dynamic_obstacles.count_max, 2);
  EXPECT_DOUBLE_EQ(p.dynamic_obstacles.speed_min_mps, 0.4);
  EXPECT_DOUBLE_EQ(p.dynamic_obstacles.speed_max_mps, 0.9);
  EXPECT_DOUBLE_EQ(p.dynamic_obstacles.radius_m, 0.35);
  EXPECT_DOUBLE_EQ(p.graph.node_spacing_m, 1.0);
  EXPECT_DOUBLE_EQ(p.graph.min_component_area_m2, 0.25);
  EXPECT_DOUBLE_EQ(p.graph.simplify_tolerance_cells, 1.5);
  EXPECT_DOUBLE_EQ(s.octomap_z_min_m, 0.1);
  EXPECT_DOUBLE_EQ(s.octomap_z_max_m, 1.8);

  ASSERT_EQ(s.destinations.size(), 3u);
  EXPECT_EQ(s.destinations[0].name, "desk");
  EXPECT_DOUBLE_EQ(s.destinations[0].position.x_m, 3.0);
  EXPECT_DOUBLE_EQ(s.destinations[0].position.y_m, 4.5);
  EXPECT_EQ(s.destinations[2].name, "printer");
  EXPECT_DOUBLE_EQ(s.destinations[2].position.x_m, -1.5);

  ASSERT_EQ(s.transitions.size(), 3u);
  EXPECT_EQ(s.transitions[0].from, "desk");
  EXPECT_EQ(s.transitions[0].to, "coffee");
  EXPECT_DOUBLE_EQ(s.transitions[0].probability, 0.7);
  EXPECT_EQ(s.transitions[2].from, "coffee");
  EXPECT_EQ(s.transitions[2].to, "desk");
  EXPECT_DOUBLE_EQ(s.transitions[2].probability, 1.0);

  ASSERT_EQ(s.paths.size(), 2u);
  EXPECT_EQ(s.paths[0].from, "desk");
  EXPECT_EQ(s.paths[0].to, "coffee");
  EXPECT_DOUBLE_EQ(s.paths[0].weight, 2.0);
  ASSERT_EQ(s.paths[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.paths[0].points[1].x_m, 10.0);
  EXPECT_DOUBLE_EQ(s.paths[0].points[1].y_m, 4.5);
  EXPECT_DOUBLE_EQ(s.paths[1].weight, 1.0);  // default

  EXPECT_EQ(normal(s.trajectories_path), normal(scenario_fixture("tracks/recorded.csv")));
}

TEST(Scenario, MinimalFileTakesDefaults) {
  const Scenario s = load_scenario(scenario_fixture("minimal.yaml"));
  const AgentParameters defaults;
  EXPECT_DOUBLE_EQ(s.parameters.robot.radius_m, defaults.robot.radius_m);
  EXPECT_DOUBLE_EQ(s.parameters.robot.fov_deg, 58.0);
  EXPECT_DOUBLE_EQ(s.parameters.graph.node_spacing_m, 1.5);
  EXPECT_EQ(s.parameters.human.visits, 4);
  EXPECT_DOUBLE_EQ(s.octomap_z_min_m, 0.0);
  EXPECT_DOUBLE_EQ(s.octomap_z_max_m, 2.0);
  EXPECT_TRUE(s.destinations.empty());
  EXPECT_TRUE(s.transitions.empty());
  EXPECT_TRUE(s.paths.empty());
  EXPECT_TRUE(s.trajectories_path.empty());
}

TEST(Scenario, FootprintAndScalarHumanSpeed) {
  const Scenario s = load_scenario(scenario_fixture("footprint.yaml"));
  ASSERT_EQ(s.parameters.robot.footprint.size(), 4u);
  EXPECT_DOUBLE_EQ(s.parameters.robot.footprint[1][0], -0.3);
  EXPECT_DOUBLE_EQ(s.parameters.robot.footprint[1][1], 0.2);
  EXPECT_DOUBLE_EQ(s.parameters.human.speed_min_mps, 0.9);
  EXPECT_DOUBLE_EQ(s.parameters.human.speed_max_mps, 0.9);
}

TEST(Scenario, FootprintAsNav2String) {
  const Scenario s = load_scenario(scenario_fixture("footprint_string.yaml"));
  ASSERT_EQ(s.parameters.robot.footprint.size(), 3u);
  EXPECT_DOUBLE_EQ(s.parameters.robot.footprint[2][1], -0.2);
}

TEST(Scenario, CleanupIsReadAndItsUnknownHolesDefaultByMapType) {
  const std::string dir = test::make_temp_dir("scenario-cleanup");
  const std::string given = dir + "/given.yaml", ros = dir + "/ros.yaml";
  std::ofstream(given) << "map: " << test::fixtures_dir() << "/maps/grey_p5.yaml\n"
                       << "cleanup: {speck_area_m2: 0.02, min_region_area_m2: 2, unknown_speck_area_m2: 0.5, "
                          "unknown: free}\n";
  std::ofstream(ros) << "map: " << test::fixtures_dir() << "/maps/grey_p5.yaml\n";
  const Scenario s = load_scenario(given);
  EXPECT_DOUBLE_EQ(s.parameters.cleanup.speck_area_m2, 0.02);
  EXPECT_DOUBLE_EQ(s.parameters.cleanup.min_region_area_m2, 2.0);
  EXPECT_DOUBLE_EQ(s.parameters.cleanup.unknown_speck_area_m2, 0.5);
  EXPECT_TRUE(s.parameters.cleanup.unknown_is_free);
  const Scenario d = load_scenario(ros);
  EXPECT_DOUBLE_EQ(d.parameters.cleanup.unknown_speck_area_m2, 0.0) << "a ROS map keeps its unknown cells";
  EXPECT_FALSE(d.parameters.cleanup.unknown_is_free);
  EXPECT_DOUBLE_EQ(default_scenario("x/building.bt").parameters.cleanup.unknown_speck_area_m2,
                   kUnknownSpeckAreaOctomapM2);
  EXPECT_DOUBLE_EQ(default_scenario("x/building.OT").parameters.cleanup.unknown_speck_area_m2,
                   kUnknownSpeckAreaOctomapM2);
  EXPECT_DOUBLE_EQ(default_scenario("x/map.yaml").parameters.cleanup.unknown_speck_area_m2, 0.0);
}

TEST(Scenario, DefaultScenarioForABareMap) {
  const Scenario s = default_scenario("data/x/map.yaml");
  EXPECT_EQ(s.map_path, "data/x/map.yaml");
  EXPECT_TRUE(s.source_path.empty());
  EXPECT_TRUE(s.text.empty());
  EXPECT_TRUE(s.destinations.empty());
  EXPECT_DOUBLE_EQ(s.parameters.robot.radius_m, RobotParameters{}.radius_m);
}

TEST(Scenario, IsScenarioFileLooksForTheMapKey) {
  EXPECT_TRUE(is_scenario_file(scenario_fixture("full.yaml")));
  EXPECT_TRUE(is_scenario_file(scenario_fixture("broken/unknown_key.yaml")));
  EXPECT_FALSE(is_scenario_file(test::fixtures_dir() + "/maps/grey_p5.yaml"));
  EXPECT_THROW(is_scenario_file(scenario_fixture("broken/malformed.yaml")), InputError);
  EXPECT_THROW(is_scenario_file(scenario_fixture("nope.yaml")), InputError);
}

// ------------------------------------------------------------- broken files

TEST(Scenario, UnknownKeyNamesTheDottedKey) {
  const std::string path = scenario_fixture("broken/unknown_key.yaml");
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "robot.raduis_m");
  EXPECT_EQ(e->problem(), "unknown key at line 3:3");
}

TEST(Scenario, UnknownTopLevelKey) {
  auto e = scenario_error(scenario_fixture("broken/unknown_top_key.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "destination");
  EXPECT_TRUE(contains(e->problem(), "unknown key")) << e->what();
}

TEST(Scenario, TransitionRowMustSumToOne) {
  const std::string path = scenario_fixture("broken/bad_row_sum.yaml");
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "transitions.desk");
  EXPECT_TRUE(contains(e->problem(), "sum to 0.9, must sum to 1")) << e->what();
}

TEST(Scenario, DuplicateDestinationName) {
  const std::string path = scenario_fixture("broken/duplicate_destination.yaml");
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "destinations[2].name");
  EXPECT_TRUE(contains(e->problem(), "duplicate destination name 'desk'")) << e->what();
}

TEST(Scenario, StringWhereNumberExpected) {
  auto e = scenario_error(scenario_fixture("broken/string_number.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "robot.radius_m");
  EXPECT_TRUE(contains(e->problem(), "must be a number (got 'big')")) << e->what();
}

TEST(Scenario, QuotedNumberIsAWrongType) {
  auto e = scenario_error(scenario_fixture("broken/quoted_number.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "robot.radius_m");
  EXPECT_TRUE(contains(e->problem(), "quoted string")) << e->what();
}

TEST(Scenario, MissingMapKey) {
  auto e = scenario_error(scenario_fixture("broken/missing_map_key.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "map");
  EXPECT_TRUE(contains(e->problem(), "required key is missing")) << e->what();
}

TEST(Scenario, RosMapYamlGivenAsScenario) {
  const std::string path = test::fixtures_dir() + "/maps/grey_p5.yaml";
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "map");
  EXPECT_TRUE(contains(e->problem(), "looks like a ROS map YAML")) << e->what();
}

TEST(Scenario, MissingMapFile) {
  auto e = scenario_error(scenario_fixture("broken/missing_map_file.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "map");
  EXPECT_TRUE(contains(e->problem(), "file not found")) << e->what();
  EXPECT_TRUE(contains(e->problem(), "no_such_map.yaml")) << e->what();
}

TEST(Scenario, MissingScenarioFile) {
  const std::string path = scenario_fixture("does_not_exist.yaml");
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "");
}

TEST(Scenario, MalformedYamlSyntax) {
  const std::string path = scenario_fixture("broken/malformed.yaml");
  auto e = scenario_error(path);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), "");
  EXPECT_TRUE(contains(e->problem(), "invalid YAML")) << e->what();
  EXPECT_TRUE(contains(e->problem(), " at line ")) << e->what();
}

TEST(Scenario, TransitionToUnknownDestination) {
  auto e = scenario_error(scenario_fixture("broken/transition_unknown_destination.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "transitions.desk.kitchen");
  EXPECT_TRUE(contains(e->problem(), "unknown destination 'kitchen'")) << e->what();
}

TEST(Scenario, MissingTrajectoriesFile) {
  auto e = scenario_error(scenario_fixture("broken/missing_trajectories.yaml"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "trajectories");
  EXPECT_TRUE(contains(e->problem(), "file not found")) << e->what();
}

// One scenario per rule, written next to an absolute map path.
struct RuleCase {
  const char* body;  // YAML after the `map:` line
  const char* field;
  const char* problem_part;
};

// Readable, stable test names and failure output (not the struct's bytes).
void PrintTo(const RuleCase& c, std::ostream* os) { *os << c.field; }

class ScenarioRules : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ScenarioRules, RejectsWithFieldAndProblem) {
  const RuleCase& c = GetParam();
  const std::string dir = test::make_temp_dir("scenario-rule");
  const std::string path = dir + "/scenario.yaml";
  {
    std::ofstream out(path);
    out << "map: " << test::fixtures_dir() << "/maps/grey_p5.yaml\n" << c.body;
  }
  auto e = scenario_error(path);
  ASSERT_TRUE(e) << c.body;
  EXPECT_EQ(e->file(), path);
  EXPECT_EQ(e->field(), c.field) << e->what();
  EXPECT_TRUE(contains(e->problem(), c.problem_part)) << e->what();
}

const RuleCase kRuleCases[] = {
    {"robot: {radius_m: 0}\n", "robot.radius_m", "must be > 0 (got 0)"},
    {"robot: {radius_m: -0.2}\n", "robot.radius_m", "must be > 0"},
    {"robot: {speed_mps: 0}\n", "robot.speed_mps", "must be > 0"},
    {"robot: {fov_deg: 0}\n", "robot.fov_deg", "must be > 0"},
    {"robot: {fov_deg: 361}\n", "robot.fov_deg", "must be in (0, 360]"},
    {"robot: {range_m: 0}\n", "robot.range_m", "must be > 0"},
    {"robot: {rotate_s: -1}\n", "robot.rotate_s", "must be >= 0"},
    {"robot: {radius_m: .nan}\n", "robot.radius_m", "finite"},
    {"robot: {radius_m: [1, 2]}\n", "robot.radius_m", "must be a number (got a list)"},
    {"robot: {footprint: [[0, 0], [1, 0]]}\n", "robot.footprint", "at least 3 points"},
    {"robot: {footprint: [[0, 0], [1, 0], [2, 0]]}\n", "robot.footprint", "zero area"},
    {"robot: {footprint: [[0, 0], [1, 0], [1]]}\n", "robot.footprint[2]", "point [x, y]"},
    {"robot: 5\n", "robot", "must be a mapping"},
    {"human: {speed_mps: [1.2, 0.5]}\n", "human.speed_mps", "min must be <= max"},
    {"human: {speed_mps: [0, 1]}\n", "human.speed_mps[0]", "must be > 0"},
    {"human: {speed_mps: [1, 2, 3]}\n", "human.speed_mps", "[min, max]"},
    {"human: {wait_s: [-1, 5]}\n", "human.wait_s[0]", "must be >= 0"},
    {"human: {visits: 0}\n", "human.visits", "must be >= 1"},
    {"human: {visits: 1.5}\n", "human.visits", "must be an integer"},
    {"human: {radius_m: 0}\n", "human.radius_m", "must be > 0"},
    {"sensor: {false_negative: [0.1, 1.5]}\n", "sensor.false_negative[1]", "must be in [0, 1]"},
    {"sensor: {false_negative: [-0.1, 0.5]}\n", "sensor.false_negative[0]", "must be in [0, 1]"},
    {"sensor: {false_positive: 0.1}\n", "sensor.false_positive", "unknown key"},
    {"dynamic_obstacles: {count: [-1, 2]}\n", "dynamic_obstacles.count[0]", "must be >= 0"},
    {"dynamic_obstacles: {count: [3, 2]}\n", "dynamic_obstacles.count", "min must be <= max"},
    {"dynamic_obstacles: {speed_mps: [0.5, 0]}\n", "dynamic_obstacles.speed_mps[1]", "must be > 0"},
    {"dynamic_obstacles: {radius_m: 0}\n", "dynamic_obstacles.radius_m", "must be > 0"},
    {"graph: {node_spacing_m: 0}\n", "graph.node_spacing_m", "must be > 0"},
    {"graph: {min_component_area_m2: -1}\n", "graph.min_component_area_m2", "must be >= 0"},
    {"graph: {spacing: 1}\n", "graph.spacing", "unknown key"},
    {"octomap: {z_min_m: 2, z_max_m: 1}\n", "octomap.z_min_m", "must be < octomap.z_max_m"},
    {"destinations: [{name: '', x: 1, y: 1}]\n", "destinations[0].name", "must not be empty"},
    {"destinations: [{name: a, x: 1}]\n", "destinations[0].y", "required key is missing"},
    {"destinations: [{name: a, x: one, y: 1}]\n", "destinations[0].x", "must be a number"},
    {"destinations: [{name: a, x: 1, y: 1, z: 0}]\n", "destinations[0].z", "unknown key"},
    {"destinations: {a: 1}\n", "destinations", "must be a list"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "transitions: {a: {b: 1.5}}\n",
     "transitions.a.b", "must be in [0, 1]"},
    {"destinations: [{name: a, x: 1, y: 1}]\ntransitions: {c: {a: 1}}\n", "transitions.c", "unknown destination 'c'"},
    {"destinations: [{name: a, x: 1, y: 1}]\ntransitions: {a: 1}\n", "transitions.a", "must be a mapping"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "paths: [{from: a, to: b, weight: 0, points: [[1, 1], [2, 2]]}]\n",
     "paths[0].weight", "must be > 0"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "paths: [{from: a, to: b, points: [[1, 1]]}]\n",
     "paths[0].points", "at least 2 points"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "paths: [{from: a, to: c, points: [[1, 1], [2, 2]]}]\n",
     "paths[0].to", "unknown destination 'c'"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "paths: [{from: a, to: b}]\n",
     "paths[0].points", "required key is missing"},
    {"destinations: [{name: a, x: 1, y: 1}, {name: b, x: 2, y: 2}]\n"
     "paths: [{from: a, to: b, points: [[1, 1], [2, x]]}]\n",
     "paths[0].points[1][1]", "must be a number"},
    {"robot: {radius_m: 0.3}\nrobot: {radius_m: 0.4}\n", "robot", "duplicate key"},
    {"cleanup: {speck_area_m2: -0.1}\n", "cleanup.speck_area_m2", "must be >= 0"},
    {"cleanup: {min_region_area_m2: x}\n", "cleanup.min_region_area_m2", "must be a number"},
    {"cleanup: {unknown_speck_area_m2: -1}\n", "cleanup.unknown_speck_area_m2", "must be >= 0"},
    {"cleanup: {unknown: maybe}\n", "cleanup.unknown", "must be 'obstacle' or 'free'"},
    {"cleanup: {specks: 1}\n", "cleanup.specks", "unknown key"},
    {"cleanup: 3\n", "cleanup", "must be a mapping"},
};

std::string rule_name(const ::testing::TestParamInfo<RuleCase>& info) {
  std::string name = std::to_string(info.index) + "_";
  for (const char* p = info.param.field; *p; ++p) {
    name += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenario, ScenarioRules, ::testing::ValuesIn(kRuleCases), rule_name);

TEST(Scenario, MapMustBeARosYamlOrOctomap) {
  const std::string dir = test::make_temp_dir("scenario-map-type");
  std::ofstream(dir + "/map.pgm") << "P2\n1 1\n255\n255\n";
  std::ofstream(dir + "/scenario.yaml") << "map: map.pgm\n";
  auto e = scenario_error(dir + "/scenario.yaml");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->field(), "map");
  EXPECT_TRUE(contains(e->problem(), ".yaml/.yml or an OctoMap .bt/.ot")) << e->what();
}

}  // namespace
}  // namespace foresight
