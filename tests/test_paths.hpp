#pragma once
// Where tests find fixtures, the shipped data and the CLI binary.
#include <string>

namespace foresight::test {

std::string source_dir();        // the repository root
std::string fixtures_dir();      // tests/fixtures
std::string real_maps_dir();     // data/maps (real building maps, shipped)
std::string foresight_binary();  // the built `foresight` CLI
// A fresh, empty directory under the system temp dir, unique per call.
std::string make_temp_dir(const std::string& tag);
// A whole file as bytes ("" if it cannot be read), and bytes to a file.
std::string read_file_bytes(const std::string& path);
void write_file_bytes(const std::string& path, const std::string& bytes);

}  // namespace foresight::test
