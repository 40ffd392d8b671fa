// load_ros_map(): a ROS map_server YAML and its PGM/PNG image, both from the
// fuzz input. The input is the YAML text, the separator line "#IMAGE#\n", then
// the image bytes (no separator: the whole input is YAML, the image empty).
// Both are written to this process's scratch folder as map.yaml and map.img;
// the seeds (tests/fixtures/fuzz/ros_map/seed, made by fuzz/make_seeds.py from
// tests/fixtures/maps) say `image: map.img`. Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/preprocess/map_source.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = foresight::fuzz::scratch_dir("ros_map");
  static const std::string yaml_path = dir + "/map.yaml";
  static const std::string image_path = dir + "/map.img";
  const std::string input(reinterpret_cast<const char*>(data), size);
  static const std::string kSeparator = "#IMAGE#\n";
  const std::size_t cut = input.find(kSeparator);
  const std::string yaml = input.substr(0, cut);
  const std::string image = cut == std::string::npos ? std::string() : input.substr(cut + kSeparator.size());
  foresight::fuzz::write_file(yaml_path, yaml);
  foresight::fuzz::write_file(image_path, image);
  try {
    const foresight::LoadedMap map = foresight::load_ros_map(yaml_path);
    const auto& g = map.grid;
    if (g.width_cells <= 0 || g.height_cells <= 0 ||
        g.cells.size() != static_cast<std::size_t>(g.width_cells) * static_cast<std::size_t>(g.height_cells)) {
      foresight::fuzz::finding("load_ros_map returned an inconsistent grid");
    }
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
