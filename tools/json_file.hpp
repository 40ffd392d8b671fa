#pragma once
// Reads a whole JSON file for the CLI's input files (trajectories, episodes):
// InputError(path, "file", "cannot open") or InputError(path, "json", <parser message>).
#include <nlohmann/json.hpp>
#include <string>

namespace foresight::cli {

nlohmann::ordered_json read_json_file(const std::string& path);

}  // namespace foresight::cli
