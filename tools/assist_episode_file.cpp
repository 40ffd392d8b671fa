#include "assist_episode_file.hpp"

#include <array>
#include <cmath>

#include "bench_cli.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"

namespace foresight::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* kFormat = "foresight-assist-episode";

json xy(Point2 p) { return json::array({fixed_number(p.x_m, 3), fixed_number(p.y_m, 3)}); }
json pose(const RobotPose& p) {
  return json::array({fixed_number(p.x_m, 3), fixed_number(p.y_m, 3), fixed_number(p.heading_rad, 4)});
}

bool parse_mode(const std::string& s, SessionMode& out) {
  for (SessionMode m : {SessionMode::kSearching, SessionMode::kFollowing, SessionMode::kRefinding}) {
    if (s == to_string(m)) {
      out = m;
      return true;
    }
  }
  return false;
}

bool parse_kind(const std::string& s, DecisionKind& out) {
  for (DecisionKind k : {DecisionKind::kMove, DecisionKind::kObserve, DecisionKind::kWait}) {
    if (s == to_string(k)) {
      out = k;
      return true;
    }
  }
  return false;
}

}  // namespace

json assist_episode_json(const CompiledMap& map, const std::string& environment, assist::AssistMethod method,
                         std::size_t run, std::uint64_t seed, double step_s, const assist::AssistEpisodeResult& e) {
  json j;
  j["format"] = kFormat;
  j["artifact_crc32"] = artifact_checksum(map);
  j["environment"] = environment;
  j["method"] = assist::to_string(method);
  j["run"] = run;
  j["seed"] = seed;
  j["step_s"] = fixed_number(step_s);
  j["duration_s"] = fixed_number(static_cast<double>(e.steps) * step_s, 2);
  j["nodes"] = map.node_count();
  json steps = json::array();
  for (const assist::AssistStepRecord& r : e.records) {
    steps.push_back({{"t", fixed_number(r.time_s, 2)},
                     {"mode", to_string(r.mode)},
                     {"kind", to_string(r.kind)},
                     {"visible", r.person_visible},
                     {"waiting", r.person_waiting},
                     {"robot", pose(r.robot)},
                     {"person", xy(r.person)}});
  }
  j["steps"] = steps;
  json snaps = json::array();
  for (const assist::AssistSnapshot& s : e.snapshots) {
    json w = json::array();
    for (double v : s.node_weight) w.push_back(fixed_number(v, 6));
    snaps.push_back({{"t", fixed_number(s.time_s, 2)},
                     {"to", to_string(s.to)},
                     {"robot", pose(s.robot)},
                     {"person", xy(s.person)},
                     {"node_weight", w}});
  }
  j["snapshots"] = snaps;
  return j;
}

AssistEpisodeFile read_assist_episode(const CompiledMap& map, const std::string& path) {
  const json j = read_json_file(path);
  const auto text = [&](const json& o, const char* key, const std::string& field) {
    return optional_string(o, key, "", path, field);
  };
  const auto flag = [&](const json& o, const char* key, const std::string& field) {
    return optional_bool(o, key, false, path, field);
  };
  require_format(j, kFormat, path, "an assist episode (write one with assist-bench --episode-json)");
  AssistEpisodeFile f;
  f.environment = text(j, "environment", "environment");
  f.artifact_crc32 = optional_checksum(j, "artifact_crc32", path);
  f.method = text(j, "method", "method");
  const long long run = optional_integer(j, "run", 0, path, "run");
  if (run < 0) throw InputError(path, "run", "must be a run index >= 0");
  f.run = static_cast<std::size_t>(run);
  const auto number = [&](const json& v, const std::string& field) { return finite_number(v, path, field); };
  const auto point = [&](const json& v, const std::string& field, std::size_t size) {
    return finite_point(v, size, path, field);
  };
  f.step_s = number(j.value("step_s", json()), "step_s");
  f.duration_s = number(j.value("duration_s", json()), "duration_s");
  if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty())
    throw InputError(path, "steps", "missing or empty");
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const json& s = j["steps"][i];
    const std::string where = "steps[" + std::to_string(i) + "]";
    if (!s.is_object()) throw InputError(path, where, "must be an object");
    assist::AssistStepRecord r;
    r.time_s = number(s.value("t", json()), where + ".t");
    if (!parse_mode(text(s, "mode", where + ".mode"), r.mode))
      throw InputError(path, where + ".mode", "must be searching, following or refinding");
    if (!parse_kind(text(s, "kind", where + ".kind"), r.kind))
      throw InputError(path, where + ".kind", "must be move, observe or wait");
    r.person_visible = flag(s, "visible", where + ".visible");
    r.person_waiting = flag(s, "waiting", where + ".waiting");
    const std::array<double, 3> rp = point(s.value("robot", json()), where + ".robot", 3);
    r.robot = {rp[0], rp[1], rp[2]};
    const std::array<double, 3> pp = point(s.value("person", json()), where + ".person", 2);
    r.person = {pp[0], pp[1]};
    f.steps.push_back(r);
  }
  const json snaps = j.value("snapshots", json::array());
  if (!snaps.is_array()) throw InputError(path, "snapshots", "must be an array");
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    const json& s = snaps[i];
    const std::string where = "snapshots[" + std::to_string(i) + "]";
    if (!s.is_object()) throw InputError(path, where, "must be an object");
    assist::AssistSnapshot x;
    x.time_s = number(s.value("t", json()), where + ".t");
    if (!parse_mode(text(s, "to", where + ".to"), x.to)) throw InputError(path, where + ".to", "must be a mode");
    const json rp = point(s.value("robot", json()), where + ".robot", 3);
    x.robot = {rp[0].get<double>(), rp[1].get<double>(), rp[2].get<double>()};
    const json pp = point(s.value("person", json()), where + ".person", 2);
    x.person = {pp[0].get<double>(), pp[1].get<double>()};
    const json w = s.value("node_weight", json());
    if (!w.is_array() || w.size() != map.node_count())
      throw InputError(path, where + ".node_weight",
                       "must hold one weight per node of this map (" + std::to_string(map.node_count()) + ")");
    for (const json& v : w) x.node_weight.push_back(number(v, where + ".node_weight"));
    f.snapshots.push_back(std::move(x));
  }
  return f;
}

}  // namespace foresight::cli
