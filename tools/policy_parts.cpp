#include "policy_parts.hpp"

#include <algorithm>
#include <iterator>

#include "bench_part.hpp"
#include "cli_common.hpp"
#include "follow_inputs.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

namespace {

constexpr const char* kStart = "part.start";
constexpr const char* kStarts = "part.starts";
constexpr const char* kVersion = "part.program_version";
constexpr const char* kArguments = "part.arguments";
constexpr const char* kTrajectories = "training_trajectories";  // per part; summed by the merge
constexpr const char* kVouchPrefix = "vouch.";                  // per start: united by the merge

struct PolicyPart {
  std::string path;
  QTableFile file;
  std::size_t index = 0;  // of its start in part.starts
};

const std::string& manifest_value(const PolicyPart& p, const char* key) {
  const auto it = p.file.manifest.find(key);
  if (it == p.file.manifest.end()) {
    throw InputError(p.path, std::string("manifest.") + key, "missing: not a part of `follow-train --start`");
  }
  return it->second;
}

}  // namespace

void mark_policy_part(QTableFile& file, const std::string& start, const std::vector<std::string>& starts,
                      const nlohmann::ordered_json& arguments) {
  file.manifest[kStart] = start;
  file.manifest[kStarts] = nlohmann::ordered_json(starts).dump();
  file.manifest[kVersion] = program_version();
  file.manifest[kArguments] = arguments.dump();
}

QTableFile merge_policy_parts(const std::vector<std::string>& paths) {
  if (paths.empty()) throw UsageError("no part files given");
  std::vector<PolicyPart> parts;
  std::vector<std::string> starts;
  for (const std::string& path : paths) {
    PolicyPart p{path, load_policy(path), 0};
    std::vector<std::string> list;
    try {
      list = nlohmann::ordered_json::parse(manifest_value(p, kStarts)).get<std::vector<std::string>>();
    } catch (const nlohmann::ordered_json::exception& e) {
      throw InputError(path, std::string("manifest.") + kStarts, e.what());
    }
    const std::string& start = manifest_value(p, kStart);
    const auto it = std::find(list.begin(), list.end(), start);
    if (it == list.end())
      throw InputError(path, std::string("manifest.") + kStart, "'" + start + "' not among the starts");
    p.index = static_cast<std::size_t>(it - list.begin());
    manifest_value(p, kVersion);
    manifest_value(p, kArguments);
    manifest_value(p, kTrajectories);
    if (parts.empty()) starts = list;
    parts.push_back(std::move(p));
  }
  // Start order, then path order: the checks and their messages do not
  // depend on the order the parts came in.
  std::sort(parts.begin(), parts.end(), [](const PolicyPart& a, const PolicyPart& b) {
    return a.index != b.index ? a.index < b.index : a.path < b.path;
  });
  const PolicyPart& first = parts.front();
  for (const PolicyPart& p : parts) {
    // Every manifest key but the start and the trajectory count must agree:
    // version, arguments, seed, variant, map fingerprint, trajectories, starts.
    std::map<std::string, std::string> a = first.file.manifest, b = p.file.manifest;
    for (auto* m : {&a, &b}) {
      m->erase(kStart);
      m->erase(kTrajectories);
      // The per-start verdicts of the variant's "vouch" check differ by part.
      for (auto it = m->begin(); it != m->end();)
        it = it->first.rfind(kVouchPrefix, 0) == 0 ? m->erase(it) : std::next(it);
    }
    if (a != b) {
      for (const auto& [key, value] : b) {
        if (!a.count(key) || a.at(key) != value) {
          throw InputError(p.path, "manifest." + key, "differs from " + first.path + ": parts of one training only");
        }
      }
      for (const auto& [key, value] : a) {
        if (!b.count(key)) throw InputError(p.path, "manifest." + key, "missing (present in " + first.path + ")");
      }
    }
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].index == parts[i - 1].index) {
      throw InputError(parts[i].path, std::string("manifest.") + kStart,
                       "start '" + starts[parts[i].index] + "' given twice (also " + parts[i - 1].path + ")");
    }
  }
  if (parts.size() != starts.size()) {
    std::string missing;
    std::size_t next = 0;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      if (next < parts.size() && parts[next].index == k) {
        ++next;
      } else {
        missing += (missing.empty() ? "'" : ", '") + starts[k] + "'";
      }
    }
    throw InputError(first.path, std::string("manifest.") + kStarts, "missing start " + missing);
  }
  QTableFile merged;
  merged.manifest = first.file.manifest;
  long long trajectories = 0;
  for (const PolicyPart& p : parts) {
    try {
      trajectories += std::stoll(manifest_value(p, kTrajectories));
    } catch (const std::exception&) {
      throw InputError(p.path, std::string("manifest.") + kTrajectories, "not a number");
    }
    for (const NamedQTable& t : p.file.tables) merged.tables.push_back(t);
    for (const auto& [key, value] : p.file.manifest)
      if (key.rfind(kVouchPrefix, 0) == 0) merged.manifest[key] = value;
  }
  for (const char* key : {kStart, kStarts, kVersion, kArguments}) merged.manifest.erase(key);
  merged.manifest[kTrajectories] = std::to_string(trajectories);
  return merged;
}

}  // namespace foresight::cli
