#include "test_paths.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

namespace foresight::test {

std::string source_dir() { return FORESIGHT_SOURCE_DIR; }
std::string fixtures_dir() { return FORESIGHT_FIXTURES_DIR; }
std::string real_maps_dir() { return FORESIGHT_REAL_MAPS_DIR; }
std::string foresight_binary() { return FORESIGHT_BINARY; }

std::string make_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() /
                 ("foresight-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

}  // namespace foresight::test
