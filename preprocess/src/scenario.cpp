// scenario.yaml (docs/maps-and-scenarios.md): parsed and validated once, here.
// Every unknown key, wrong type and out-of-range value is an InputError
// naming the dotted key (robot.radius_m, destinations[2].name, ...).
#include "foresight/preprocess/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "foresight/runtime/core/input_error.hpp"
#include "map_yaml.hpp"

namespace foresight {
namespace {

using map_detail::YamlMap;
using map_detail::YamlReader;

constexpr double kRowSumTolerance = 1e-6;

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Do two non-adjacent edges of the closed polygon cross (or touch)?
bool self_intersecting(const std::vector<std::vector<double>>& pts) {
  const std::size_t n = pts.size();
  auto orient = [](const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
    const double v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (v > 0) - (v < 0);
  };
  auto on_segment = [](const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& p) {
    return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
           p[1] <= std::max(a[1], b[1]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a vertex
      const auto &a = pts[i], &b = pts[(i + 1) % n], &c = pts[j], &d = pts[(j + 1) % n];
      const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (o1 != o2 && o3 != o4) return true;
      if ((o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
          (o4 == 0 && on_segment(c, d, b))) {
        return true;
      }
    }
  }
  return false;
}

class ScenarioParser {
 public:
  ScenarioParser(const std::string& path, const std::string& text)
      : path_(path), reader_(path, /*allow_quoted_numbers=*/false) {
    root_ = map_detail::parse_yaml(text, path);
    scenario_.source_path = path;
    scenario_.text = text;
  }

  Scenario parse() {
    if (!root_.IsMap()) {
      reader_.fail(
          "", "a scenario must be a YAML mapping with at least a 'map' key (got " + map_detail::describe(root_) + ")",
          root_);
    }
    const YAML::Node& root = root_;  // const: a lookup must not insert keys
    if (!root["map"] && root["image"] && root["resolution"]) {
      reader_.fail("map",
                   "required key is missing (this looks like a ROS map YAML, not a scenario; "
                   "use it as the map, or write a scenario with 'map: <file>')",
                   root_);
    }
    const YamlMap top(root_, "", reader_,
                      {"map", "robot", "human", "sensor", "dynamic_obstacles", "graph", "cleanup", "octomap",
                       "destinations", "transitions", "paths", "trajectories"});
    parse_map(top);
    if (const YAML::Node* n = top.find("robot")) parse_robot(*n);
    if (const YAML::Node* n = top.find("human")) parse_human(*n);
    if (const YAML::Node* n = top.find("sensor")) parse_sensor(*n);
    if (const YAML::Node* n = top.find("dynamic_obstacles")) parse_dynamic_obstacles(*n);
    if (const YAML::Node* n = top.find("graph")) parse_graph(*n);
    if (const YAML::Node* n = top.find("cleanup")) parse_cleanup(*n);
    if (const YAML::Node* n = top.find("octomap")) parse_octomap(*n);
    if (const YAML::Node* n = top.find("destinations")) parse_destinations(*n);
    if (const YAML::Node* n = top.find("transitions")) parse_transitions(*n);
    if (const YAML::Node* n = top.find("paths")) parse_paths(*n);
    if (const YAML::Node* n = top.find("trajectories")) parse_trajectories(*n);
    if (!unknown_speck_area_given_)
      scenario_.parameters.cleanup.unknown_speck_area_m2 = default_unknown_speck_area_m2(scenario_.map_path);
    return scenario_;
  }

 private:
  // ---- value helpers ---------------------------------------------------

  enum class Bound { kPositive, kNonNegative, kAny };

  double number(const YAML::Node& n, const std::string& field, Bound bound) const {
    const double v = reader_.number(n, field);
    if (bound == Bound::kPositive && !(v > 0.0)) {
      reader_.fail(field, "must be > 0 (got " + n.Scalar() + ")", n);
    }
    if (bound == Bound::kNonNegative && v < 0.0) {
      reader_.fail(field, "must be >= 0 (got " + n.Scalar() + ")", n);
    }
    return v;
  }

  double probability(const YAML::Node& n, const std::string& field) const {
    const double v = reader_.number(n, field);
    if (v < 0.0 || v > 1.0) reader_.fail(field, "must be in [0, 1] (got " + n.Scalar() + ")", n);
    return v;
  }

  // [min, max] or a single number (min = max).
  std::pair<double, double> range(const YAML::Node& n, const std::string& field, Bound bound) const {
    if (n.IsScalar()) {
      const double v = number(n, field, bound);
      return {v, v};
    }
    if (!n.IsSequence() || n.size() != 2) {
      reader_.fail(field,
                   "must be [min, max] or a single number (got " + map_detail::describe(n) +
                       (n.IsSequence() ? " of " + std::to_string(n.size()) : "") + ")",
                   n);
    }
    const double lo = number(n[0], field + "[0]", bound);
    const double hi = number(n[1], field + "[1]", bound);
    if (lo > hi) {
      reader_.fail(field, "min must be <= max (got [" + n[0].Scalar() + ", " + n[1].Scalar() + "])", n);
    }
    return {lo, hi};
  }

  int count(const YAML::Node& n, const std::string& field, long long min_value) const {
    const long long v = reader_.integer(n, field);
    if (v < min_value) {
      reader_.fail(field, "must be >= " + std::to_string(min_value) + " (got " + n.Scalar() + ")", n);
    }
    if (v > 1'000'000) reader_.fail(field, "must be <= 1000000 (got " + n.Scalar() + ")", n);
    return static_cast<int>(v);
  }

  Point2 point(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) {
      reader_.fail(field,
                   "must be a point [x, y] (got " + map_detail::describe(n) +
                       (n.IsSequence() ? " of " + std::to_string(n.size()) : "") + ")",
                   n);
    }
    return Point2{reader_.number(n[0], field + "[0]"), reader_.number(n[1], field + "[1]")};
  }

  std::string file_path(const YAML::Node& n, const std::string& field) const {
    const std::string raw = reader_.string(n, field);
    if (raw.empty()) reader_.fail(field, "must not be empty", n);
    const std::string resolved = map_detail::resolve_relative(path_, raw);
    std::error_code ec;
    const auto status = std::filesystem::status(resolved, ec);
    if (ec || !std::filesystem::exists(status)) {
      reader_.fail(field, "file not found: " + resolved, n);
    }
    if (std::filesystem::is_directory(status)) {
      reader_.fail(field, "is a directory, not a file: " + resolved, n);
    }
    return resolved;
  }

  const std::string& destination_name(const YAML::Node& n, const std::string& field) const {
    const std::string name = reader_.string(n, field);
    for (const auto& d : scenario_.destinations) {
      if (d.name == name) return d.name;
    }
    reader_.fail(field, "unknown destination '" + name + "' (not in destinations)", n);
  }

  // ---- sections --------------------------------------------------------

  void parse_map(const YamlMap& top) {
    const YAML::Node& n = top.require("map", root_);
    scenario_.map_path = file_path(n, "map");
    std::string ext = std::filesystem::path(scenario_.map_path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".yaml" && ext != ".yml" && ext != ".bt" && ext != ".ot") {
      reader_.fail("map", "must be a ROS map .yaml/.yml or an OctoMap .bt/.ot (got '" + n.Scalar() + "')", n);
    }
  }

  void parse_robot(const YAML::Node& node) {
    const YamlMap m(node, "robot", reader_,
                    {"radius_m", "speed_mps", "fov_deg", "range_m", "rotate_s", "footprint", "footprint_inflation_m"});
    RobotParameters& r = scenario_.parameters.robot;
    if (auto* n = m.find("radius_m")) r.radius_m = number(*n, m.field("radius_m"), Bound::kPositive);
    if (auto* n = m.find("speed_mps")) r.speed_mps = number(*n, m.field("speed_mps"), Bound::kPositive);
    if (auto* n = m.find("fov_deg")) {
      r.fov_deg = number(*n, m.field("fov_deg"), Bound::kPositive);
      if (r.fov_deg > 360.0) {
        reader_.fail(m.field("fov_deg"), "must be in (0, 360] (got " + n->Scalar() + ")", *n);
      }
    }
    if (auto* n = m.find("range_m")) r.range_m = number(*n, m.field("range_m"), Bound::kPositive);
    if (auto* n = m.find("rotate_s")) r.rotate_s = number(*n, m.field("rotate_s"), Bound::kNonNegative);
    if (auto* n = m.find("footprint")) r.footprint = footprint(*n, m.field("footprint"));
    if (auto* n = m.find("footprint_inflation_m")) {
      if (r.footprint.empty()) {
        reader_.fail(m.field("footprint_inflation_m"),
                     "needs robot.footprint (a circle robot grows robot.radius_m instead)", *n);
      }
      r.footprint_inflation_m = number(*n, m.field("footprint_inflation_m"), Bound::kNonNegative);
    }
  }

  // A polygon [[x, y], ...] with >= 3 points and non-zero area. Nav2 params
  // also write it as a string "[[x, y], ...]"; that is accepted too.
  std::vector<std::vector<double>> footprint(const YAML::Node& given, const std::string& field) const {
    YAML::Node n = given;
    if (given.IsScalar()) {
      try {
        n = YAML::Load(given.Scalar());
      } catch (const YAML::Exception&) {
        reader_.fail(field, "must be a list of points [[x, y], ...] (got " + map_detail::describe(given) + ")", given);
      }
    }
    if (!n.IsSequence() || n.size() < 3) {
      reader_.fail(field,
                   "must be a list of at least 3 points [[x, y], ...] (got " + map_detail::describe(given) +
                       (n.IsSequence() ? " of " + std::to_string(n.size()) : "") + ")",
                   given);
    }
    std::vector<std::vector<double>> points;
    double twice_area = 0.0;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const Point2 p = point(n[i], field + "[" + std::to_string(i) + "]");
      points.push_back({p.x_m, p.y_m});
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& a = points[i];
      const auto& b = points[(i + 1) % points.size()];
      twice_area += a[0] * b[1] - b[0] * a[1];
    }
    if (std::abs(twice_area) < 1e-12) reader_.fail(field, "polygon has zero area", given);
    if (self_intersecting(points)) reader_.fail(field, "polygon edges cross each other", given);
    for (const auto& p : points) {
      if (std::hypot(p[0], p[1]) > 100.0) {
        reader_.fail(field,
                     "point (" + format_number(p[0]) + ", " + format_number(p[1]) +
                         ") is more than 100 m from the robot's origin",
                     given);
      }
    }
    return points;
  }

  void parse_human(const YAML::Node& node) {
    const YamlMap m(node, "human", reader_, {"radius_m", "speed_mps", "wait_s", "visits"});
    HumanParameters& h = scenario_.parameters.human;
    if (auto* n = m.find("radius_m")) h.radius_m = number(*n, m.field("radius_m"), Bound::kPositive);
    if (auto* n = m.find("speed_mps")) {
      std::tie(h.speed_min_mps, h.speed_max_mps) = range(*n, m.field("speed_mps"), Bound::kPositive);
    }
    if (auto* n = m.find("wait_s")) {
      std::tie(h.wait_min_s, h.wait_max_s) = range(*n, m.field("wait_s"), Bound::kNonNegative);
    }
    if (auto* n = m.find("visits")) h.visits = count(*n, m.field("visits"), 1);
  }

  void parse_sensor(const YAML::Node& node) {
    const YamlMap m(node, "sensor", reader_, {"false_negative"});
    SensorParameters& s = scenario_.parameters.sensor;
    if (auto* n = m.find("false_negative")) {
      const std::string field = m.field("false_negative");
      if (n->IsScalar()) {
        s.false_negative_near = s.false_negative_far = probability(*n, field);
      } else if (n->IsSequence() && n->size() == 2) {
        s.false_negative_near = probability((*n)[0], field + "[0]");
        s.false_negative_far = probability((*n)[1], field + "[1]");
      } else {
        reader_.fail(field, "must be [near, far] probabilities (got " + map_detail::describe(*n) + ")", *n);
      }
    }
  }

  void parse_dynamic_obstacles(const YAML::Node& node) {
    const YamlMap m(node, "dynamic_obstacles", reader_, {"count", "speed_mps", "radius_m"});
    DynamicObstacleParameters& d = scenario_.parameters.dynamic_obstacles;
    if (auto* n = m.find("count")) {
      const std::string field = m.field("count");
      if (n->IsSequence() && n->size() == 2) {
        d.count_min = count((*n)[0], field + "[0]", 0);
        d.count_max = count((*n)[1], field + "[1]", 0);
        if (d.count_min > d.count_max) {
          reader_.fail(field, "min must be <= max (got [" + (*n)[0].Scalar() + ", " + (*n)[1].Scalar() + "])", *n);
        }
      } else if (n->IsScalar()) {
        d.count_min = d.count_max = count(*n, field, 0);
      } else {
        reader_.fail(field, "must be [min, max] or a single count (got " + map_detail::describe(*n) + ")", *n);
      }
    }
    if (auto* n = m.find("speed_mps")) {
      std::tie(d.speed_min_mps, d.speed_max_mps) = range(*n, m.field("speed_mps"), Bound::kPositive);
    }
    if (auto* n = m.find("radius_m")) d.radius_m = number(*n, m.field("radius_m"), Bound::kPositive);
  }

  void parse_graph(const YAML::Node& node) {
    const YamlMap m(node, "graph", reader_, {"node_spacing_m", "min_component_area_m2", "simplify_tolerance_cells"});
    GraphParameters& g = scenario_.parameters.graph;
    if (auto* n = m.find("node_spacing_m")) {
      g.node_spacing_m = number(*n, m.field("node_spacing_m"), Bound::kPositive);
    }
    if (auto* n = m.find("min_component_area_m2")) {
      g.min_component_area_m2 = number(*n, m.field("min_component_area_m2"), Bound::kNonNegative);
    }
    if (auto* n = m.find("simplify_tolerance_cells")) {
      g.simplify_tolerance_cells = number(*n, m.field("simplify_tolerance_cells"), Bound::kNonNegative);
    }
  }

  void parse_cleanup(const YAML::Node& node) {
    const YamlMap m(node, "cleanup", reader_,
                    {"speck_area_m2", "min_region_area_m2", "unknown_speck_area_m2", "unknown"});
    MapCleanupParameters& c = scenario_.parameters.cleanup;
    if (auto* n = m.find("speck_area_m2")) {
      c.speck_area_m2 = number(*n, m.field("speck_area_m2"), Bound::kNonNegative);
    }
    if (auto* n = m.find("min_region_area_m2")) {
      c.min_region_area_m2 = number(*n, m.field("min_region_area_m2"), Bound::kNonNegative);
    }
    if (auto* n = m.find("unknown_speck_area_m2")) {
      c.unknown_speck_area_m2 = number(*n, m.field("unknown_speck_area_m2"), Bound::kNonNegative);
      unknown_speck_area_given_ = true;
    }
    if (auto* n = m.find("unknown")) {
      const std::string v = reader_.string(*n, m.field("unknown"));
      if (v != "obstacle" && v != "free") {
        reader_.fail(m.field("unknown"), "must be 'obstacle' or 'free' (got '" + v + "')", *n);
      }
      c.unknown_is_free = v == "free";
    }
  }

  void parse_octomap(const YAML::Node& node) {
    const YamlMap m(node, "octomap", reader_, {"z_min_m", "z_max_m"});
    if (auto* n = m.find("z_min_m")) scenario_.octomap_z_min_m = number(*n, m.field("z_min_m"), Bound::kAny);
    if (auto* n = m.find("z_max_m")) scenario_.octomap_z_max_m = number(*n, m.field("z_max_m"), Bound::kAny);
    if (!(scenario_.octomap_z_min_m < scenario_.octomap_z_max_m)) {
      reader_.fail("octomap.z_min_m",
                   "must be < octomap.z_max_m (got " + format_number(scenario_.octomap_z_min_m) + " and " +
                       format_number(scenario_.octomap_z_max_m) + ")",
                   node);
    }
  }

  void parse_destinations(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsSequence()) {
      reader_.fail("destinations", "must be a list of {name, x, y} (got " + map_detail::describe(node) + ")", node);
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node& item = node[i];
      const std::string prefix = "destinations[" + std::to_string(i) + "]";
      if (!item.IsMap()) {
        reader_.fail(prefix, "must be a mapping {name, x, y} (got " + map_detail::describe(item) + ")", item);
      }
      const YamlMap m(item, prefix, reader_, {"name", "x", "y"});
      ScenarioDestination d;
      const YAML::Node& name = m.require("name", item);
      d.name = reader_.string(name, m.field("name"));
      if (d.name.empty()) reader_.fail(m.field("name"), "must not be empty", name);
      if (!names.insert(d.name).second) {
        reader_.fail(m.field("name"), "duplicate destination name '" + d.name + "'", name);
      }
      d.position.x_m = reader_.number(m.require("x", item), m.field("x"));
      d.position.y_m = reader_.number(m.require("y", item), m.field("y"));
      scenario_.destinations.push_back(d);
    }
  }

  void parse_transitions(const YAML::Node& node) {
    const YamlMap rows(node, "transitions", reader_);
    for (const auto& [from_name, row_node] : rows.entries()) {
      const std::string row_field = rows.field(from_name);
      if (!has_destination(from_name)) {
        reader_.fail(row_field, "unknown destination '" + from_name + "' (not in destinations)", row_node);
      }
      if (!row_node.IsMap()) {
        reader_.fail(row_field,
                     "must be a mapping {destination: probability} (got " + map_detail::describe(row_node) + ")",
                     row_node);
      }
      const YamlMap row(row_node, row_field, reader_);
      double sum = 0.0;
      for (const auto& [to_name, p_node] : row.entries()) {
        if (!has_destination(to_name)) {
          reader_.fail(row.field(to_name), "unknown destination '" + to_name + "' (not in destinations)", p_node);
        }
        const double p = probability(p_node, row.field(to_name));
        sum += p;
        scenario_.transitions.push_back(ScenarioTransition{from_name, to_name, p});
      }
      if (std::abs(sum - 1.0) > kRowSumTolerance) {
        reader_.fail(row_field, "probabilities sum to " + format_number(sum) + ", must sum to 1", row_node);
      }
    }
  }

  void parse_paths(const YAML::Node& node) {
    if (node.IsNull()) return;
    if (!node.IsSequence()) {
      reader_.fail("paths", "must be a list of {from, to, weight, points} (got " + map_detail::describe(node) + ")",
                   node);
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node& item = node[i];
      const std::string prefix = "paths[" + std::to_string(i) + "]";
      if (!item.IsMap()) {
        reader_.fail(prefix, "must be a mapping {from, to, weight, points} (got " + map_detail::describe(item) + ")",
                     item);
      }
      const YamlMap m(item, prefix, reader_, {"from", "to", "weight", "points"});
      ScenarioPath path;
      path.from = destination_name(m.require("from", item), m.field("from"));
      path.to = destination_name(m.require("to", item), m.field("to"));
      if (auto* w = m.find("weight")) path.weight = number(*w, m.field("weight"), Bound::kPositive);
      const YAML::Node& points = m.require("points", item);
      const std::string points_field = m.field("points");
      if (!points.IsSequence() || points.size() < 2) {
        reader_.fail(points_field,
                     "must be a list of at least 2 points [[x, y], ...] (got " + map_detail::describe(points) +
                         (points.IsSequence() ? " of " + std::to_string(points.size()) : "") + ")",
                     points);
      }
      for (std::size_t k = 0; k < points.size(); ++k) {
        path.points.push_back(point(points[k], points_field + "[" + std::to_string(k) + "]"));
      }
      scenario_.paths.push_back(std::move(path));
    }
  }

  void parse_trajectories(const YAML::Node& node) {
    if (node.IsNull()) return;
    scenario_.trajectories_path = file_path(node, "trajectories");
  }

  bool has_destination(const std::string& name) const {
    return std::any_of(scenario_.destinations.begin(), scenario_.destinations.end(),
                       [&](const ScenarioDestination& d) { return d.name == name; });
  }

  std::string path_;
  bool unknown_speck_area_given_ = false;
  YamlReader reader_;
  YAML::Node root_;
  Scenario scenario_;
};

}  // namespace

Scenario load_scenario(const std::string& yaml_path) {
  const std::string text = map_detail::read_file_bytes(yaml_path, yaml_path, "");
  try {
    return ScenarioParser(yaml_path, text).parse();
  } catch (const YAML::Exception& e) {  // defensive: the parser reports its own errors
    throw InputError(yaml_path, "", "invalid scenario YAML: " + e.msg + map_detail::where(e.mark));
  }
}

double default_unknown_speck_area_m2(const std::string& map_path) {
  std::string ext = std::filesystem::path(map_path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bt" || ext == ".ot" ? kUnknownSpeckAreaOctomapM2 : 0.0;
}

Scenario default_scenario(const std::string& map_path) {
  Scenario s;
  s.map_path = map_path;
  s.parameters.cleanup.unknown_speck_area_m2 = default_unknown_speck_area_m2(map_path);
  return s;
}

bool is_scenario_file(const std::string& yaml_path) {
  const std::string text = map_detail::read_file_bytes(yaml_path, yaml_path, "");
  const YAML::Node root = map_detail::parse_yaml(text, yaml_path);
  if (!root.IsMap()) return false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == "map") return true;
  }
  return false;
}

}  // namespace foresight
