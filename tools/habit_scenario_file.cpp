#include "habit_scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {
namespace {

namespace fs = std::filesystem;

// A number as YAML text with at most `decimals` decimals, no trailing zeros.
std::string number(double v, int decimals) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  std::string t = s.str();
  if (t.find('.') != std::string::npos) {
    while (t.back() == '0') t.pop_back();
    if (t.back() == '.') t.pop_back();
  }
  if (t == "-0") t = "0";
  return t;
}

YAML::Node pair_node(double a, double b, int decimals) {
  YAML::Node n;
  n.push_back(number(a, decimals));
  n.push_back(number(b, decimals));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

std::string relative_map_path(const std::string& map_path, const std::string& output_path) {
  const fs::path out_dir = fs::absolute(fs::path(output_path)).parent_path();
  const fs::path map = fs::absolute(fs::path(map_path)).lexically_normal();
  const fs::path rel = map.lexically_relative(out_dir.lexically_normal());
  return rel.empty() ? map.string() : rel.generic_string();
}

}  // namespace

std::vector<double> rounded_row(const std::vector<double>& row, int decimals) {
  const double unit = std::pow(10.0, decimals);
  std::vector<double> out(row.size(), 0.0);
  double sum = 0.0;
  std::size_t largest = 0;
  for (std::size_t i = 0; i < row.size(); ++i) {
    out[i] = std::round(row[i] * unit) / unit;
    sum += out[i];
    if (row[i] > row[largest]) largest = i;
  }
  if (!row.empty()) out[largest] = std::round((out[largest] + 1.0 - sum) * unit) / unit;
  return out;
}

std::string habit_scenario_yaml(const HabitScenarioInputs& in, const LearnedHabits& habits) {
  YAML::Node root;
  std::string map_path = in.input_path;
  if (in.input_is_scenario) {
    try {
      root = YAML::LoadFile(in.input_path);
    } catch (const YAML::Exception& e) {
      throw InputError(in.input_path, "", std::string("cannot re-read the scenario: ") + e.what());
    }
    const fs::path base = fs::path(in.input_path).parent_path();
    map_path = (base / root["map"].as<std::string>()).string();
  }
  YAML::Node out;
  out["map"] = relative_map_path(map_path, in.output_path);
  // Settings the recording says nothing about come from the input scenario, in its order.
  for (const char* key : {"robot", "human", "sensor", "dynamic_obstacles", "graph", "cleanup", "octomap"}) {
    if (in.input_is_scenario && root[key]) out[key] = root[key];
  }
  if (habits.speed_mps || habits.wait_s) {
    YAML::Node human = out["human"] ? out["human"] : YAML::Node(YAML::NodeType::Map);
    if (habits.speed_mps) human["speed_mps"] = pair_node(habits.speed_mps->first, habits.speed_mps->second, 2);
    if (habits.wait_s) human["wait_s"] = pair_node(habits.wait_s->first, habits.wait_s->second, 1);
    human.SetStyle(YAML::EmitterStyle::Flow);
    out["human"] = human;
  }
  YAML::Node destinations(YAML::NodeType::Sequence);
  for (const LearnedDestination& d : habits.destinations) {
    YAML::Node n;
    n["name"] = d.name;
    n["x"] = number(d.position.x_m, 3);
    n["y"] = number(d.position.y_m, 3);
    n.SetStyle(YAML::EmitterStyle::Flow);
    destinations.push_back(n);
  }
  out["destinations"] = destinations;
  if (habits.destinations.size() >= 2) {
    YAML::Node transitions(YAML::NodeType::Map);
    for (std::size_t a = 0; a < habits.destinations.size(); ++a) {
      std::vector<double> row;
      std::vector<std::size_t> to;
      for (std::size_t b = 0; b < habits.destinations.size(); ++b) {
        if (b == a) continue;
        row.push_back(habits.transition[a][b]);
        to.push_back(b);
      }
      const std::vector<double> rounded = rounded_row(row, 4);
      YAML::Node r(YAML::NodeType::Map);
      for (std::size_t k = 0; k < to.size(); ++k) r[habits.destinations[to[k]].name] = number(rounded[k], 4);
      r.SetStyle(YAML::EmitterStyle::Flow);
      transitions[habits.destinations[a].name] = r;
    }
    out["transitions"] = transitions;
  }
  if (!habits.paths.empty()) {
    YAML::Node paths(YAML::NodeType::Sequence);
    for (const LearnedPath& p : habits.paths) {
      YAML::Node n;
      n["from"] = habits.destinations[static_cast<std::size_t>(p.from)].name;
      n["to"] = habits.destinations[static_cast<std::size_t>(p.to)].name;
      n["weight"] = p.walks;
      YAML::Node points(YAML::NodeType::Sequence);
      for (Point2 q : p.points) points.push_back(pair_node(q.x_m, q.y_m, 3));
      points.SetStyle(YAML::EmitterStyle::Flow);
      n["points"] = points;
      n.SetStyle(YAML::EmitterStyle::Flow);
      paths.push_back(n);
    }
    out["paths"] = paths;
  }

  std::ostringstream text;
  text << "# Learned by `foresight learn-habits` (docs/habits.md) from\n";
  for (const std::string& f : in.trajectory_files) text << "#   " << f << "\n";
  if (!in.selection.empty()) text << "# (" << in.selection << ")\n";
  text << "# on " << in.input_path << ": " << habits.destinations.size() << " destinations, " << habits.walks.size()
       << " walks, " << habits.paths.size() << " typical paths.\n";
  text << "# Destinations: DBSCAN of track ends ("
       << (in.options.censor_window_s >= 0.0
               ? std::to_string(habits.censored_track_ends) + " cut by the recording left out"
               : std::string("none left out"))
       << ") and stay points, radius " << number(in.options.cluster_radius_m, 2) << " m, at least " << habits.core_count
       << " points around a core one; transitions smoothed with pseudo-count " << number(habits.smoothing_alpha, 2)
       << (in.options.smoothing == Smoothing::kLeaveOneOut ? " (leave-one-out)" : " (add-one)")
       << (habits.form == TransitionForm::kBalanced
               ? ", then balanced (Sinkhorn-Knopp) so that every destination is equally likely a priori"
               : "")
       << (in.options.transitions == TransitionForm::kAuto
               ? (habits.prior_check.made
                      ? std::string(" (auto: the counted prior scored ") + number(habits.prior_check.counted, 3) +
                            " against uniform " + number(habits.prior_check.uniform, 3) + " on held-out walks)"
                      : std::string(" (auto: too few walks to trust a counted prior)"))
               : std::string())
       << ".\n";
  if (!habits.wait_s) {
    text << "# Waits: only " << habits.waits_seen << " observed (< " << in.options.min_waits
         << "), so human.wait_s is the input's.\n";
  }
  YAML::Emitter emitter;
  emitter.SetIndent(2);
  emitter << out;
  text << emitter.c_str() << "\n";
  return text.str();
}

}  // namespace foresight::cli
