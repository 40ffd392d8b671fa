// cli::read_route_json(): the robot route JSON that `foresight render --route`
// reads back (tools/route_json.hpp; `foresight route --json` writes it). The
// input is the file, written to this process's scratch folder. Seeds:
// tests/fixtures/fuzz/route_json/seed (fuzz/make_seeds.py: `foresight route
// --json` on the corridor map). Bad input: InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"
#include "route_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = foresight::fuzz::scratch_dir("route_json") + "/route.json";
  foresight::fuzz::write_file(path, reinterpret_cast<const char*>(data), size);
  try {
    const foresight::RouteOverlay route = foresight::cli::read_route_json(path);
    if (route.waypoints.size() < 2) foresight::fuzz::finding("read_route_json returned < 2 waypoints");
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
