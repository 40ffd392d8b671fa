// parse_walk_csv(): recorded walks for learn-habits
// (planning/learning/walk_recording.hpp), both CSV layouts. Seeds:
// tests/fixtures/fuzz/walk_csv/seed (fuzz/make_seeds.py). Bad input: InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const foresight::WalkRecording r = foresight::parse_walk_csv(text, "fuzz.csv");
    std::size_t samples = 0;
    for (const foresight::RecordedTrack& t : r.tracks) {
      if (t.samples.empty()) foresight::fuzz::finding("a track without samples");
      for (std::size_t i = 0; i < t.samples.size(); ++i) {
        const foresight::WalkSample& s = t.samples[i];
        if (!std::isfinite(s.time_s) || !std::isfinite(s.position.x_m) || !std::isfinite(s.position.y_m))
          foresight::fuzz::finding("a sample that is not finite");
        if (i > 0 && s.time_s < t.samples[i - 1].time_s) foresight::fuzz::finding("time goes backwards in a track");
      }
      samples += t.samples.size();
    }
    if (samples != r.rows) foresight::fuzz::finding("rows and samples disagree");
  } catch (const foresight::InputError& e) {
    foresight::fuzz::rejected(e);
  }
  return 0;
}
