#include "follow_trajectory_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

namespace {

constexpr const char* kFormat = "foresight-person-trajectories";
constexpr int kVersion = 1;
// Samples of all trajectories after resampling to the map's step: a file with
// another dt_s is stretched by dt_s / step, so a few bytes could ask for any
// number (10 million samples = 160 MB, about 170 days of walking at 1.5 s).
constexpr long long kMaxResampledSamples = 10'000'000;

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double rounded(double v) { return std::round(v * 1e4) / 1e4; }

}  // namespace

void save_trajectories(const std::string& path, const CompiledMap& map,
                       const std::vector<follow::PersonTrajectory>& trajectories,
                       const std::vector<std::pair<std::string, std::string>>& generator) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["dt_s"] = step_seconds(map.parameters);
  json g = json::object();
  for (const auto& [k, v] : generator) g[k] = v;
  j["generator"] = g;
  json list = json::array();
  for (const follow::PersonTrajectory& t : trajectories) {
    json e;
    e["name"] = t.name;
    e["route"] = t.route;
    e["from"] = map.destinations[static_cast<std::size_t>(t.from_destination)].name;
    e["to"] = map.destinations[static_cast<std::size_t>(t.to_destination)].name;
    e["split"] = to_string(t.split);
    e["speed_mps"] = rounded(t.speed_mps);
    json positions = json::array();
    for (const Point2& p : t.positions) positions.push_back({rounded(p.x_m), rounded(p.y_m)});
    e["positions"] = positions;
    list.push_back(e);
  }
  j["trajectories"] = list;
  write_file_atomically(path, j.dump(1) + "\n");
}

std::vector<follow::PersonTrajectory> load_trajectories(const std::string& path, const CompiledMap& map) {
  const auto j = read_json_file(path);
  auto require = [&](const json& obj, const char* key, const std::string& where) -> const json& {
    if (!obj.is_object() || !obj.contains(key))
      throw InputError(path, where.empty() ? key : where + "." + key, "missing");
    return obj.at(key);
  };
  if (!j.is_object() || !j.contains("format") || j.at("format") != kFormat)
    throw InputError(path, "format", std::string("not a trajectory file (expected \"") + kFormat + "\")");
  if (!require(j, "version", "").is_number_integer() || j.at("version").get<int>() != kVersion)
    throw InputError(path, "version", "unsupported (this build reads version " + std::to_string(kVersion) + ")");
  const json& dt = require(j, "dt_s", "");
  if (!dt.is_number() || !(dt.get<double>() > 0.0)) throw InputError(path, "dt_s", "must be a positive number");
  const double dt_s = dt.get<double>();
  const json& list = require(j, "trajectories", "");
  if (!list.is_array() || list.empty()) throw InputError(path, "trajectories", "must be a non-empty list");

  auto destination_index = [&](const json& v, const std::string& field) {
    if (v.is_string())
      for (std::size_t d = 0; d < map.destinations.size(); ++d)
        if (map.destinations[d].name == v.get<std::string>()) return static_cast<std::int32_t>(d);
    throw InputError(path, field, "unknown destination " + v.dump());
  };
  const double map_dt_s = step_seconds(map.parameters);
  std::vector<follow::PersonTrajectory> out;
  std::set<std::string> names;
  double resampled_samples = 0.0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "trajectories[" + std::to_string(i) + "]";
    const json& e = list[i];
    follow::PersonTrajectory t;
    const json& name = require(e, "name", where);
    if (!name.is_string() || name.get<std::string>().empty())
      throw InputError(path, where + ".name", "must be a non-empty string");
    t.name = name.get<std::string>();
    if (!names.insert(t.name).second) throw InputError(path, where + ".name", "'" + t.name + "' given twice");
    if (e.contains("route")) {
      if (!e.at("route").is_number_integer()) throw InputError(path, where + ".route", "must be an integer");
      t.route = e.at("route").get<std::int32_t>();
    }
    t.from_destination = destination_index(require(e, "from", where), where + ".from");
    t.to_destination = destination_index(require(e, "to", where), where + ".to");
    const json& split = require(e, "split", where);
    if (split == "train")
      t.split = follow::TrajectorySplit::kTrain;
    else if (split == "test")
      t.split = follow::TrajectorySplit::kTest;
    else
      throw InputError(path, where + ".split", "must be \"train\" or \"test\"");
    if (e.contains("speed_mps") && e.at("speed_mps").is_number()) t.speed_mps = e.at("speed_mps").get<double>();
    const json& positions = require(e, "positions", where);
    if (!positions.is_array()) throw InputError(path, where + ".positions", "must be a list of [x, y]");
    for (std::size_t k = 0; k < positions.size(); ++k) {
      const json& p = positions[k];
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        throw InputError(path, where + ".positions[" + std::to_string(k) + "]", "must be [x, y] in metres");
      t.positions.push_back({p[0].get<double>(), p[1].get<double>()});
    }
    if (std::abs(dt_s - map_dt_s) > 1e-9 && t.positions.size() >= 2) {
      const double samples = std::ceil(dt_s * static_cast<double>(t.positions.size() - 1) / map_dt_s) + 1.0;
      resampled_samples += samples;
      if (!(resampled_samples <= static_cast<double>(kMaxResampledSamples))) {
        throw InputError(path, where + ".positions",
                         "resampling from dt_s " + format_number(dt_s) + " s to the map's step of " +
                             format_number(map_dt_s) + " s gives " + format_number(samples) + " samples (at most " +
                             std::to_string(kMaxResampledSamples) + " in the whole file)");
      }
      t.positions = follow::resample_trajectory(t.positions, dt_s, map_dt_s);
    }
    try {
      follow::validate_trajectory(t, map);
    } catch (const std::invalid_argument& err) {
      throw InputError(path, where, err.what());
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string default_trajectories_path(const std::string& input) {
  return (std::filesystem::path(input).parent_path() / "trajectories.json").string();
}

}  // namespace foresight::cli
