// parse_walk_csv(): recorded walks for learn-habits
// (planning/learning/walk_recording.hpp), every layout: the first byte picks
// the layout (detected, THÖR, generic, frames, obsmat) and whether a frame
// rate is given, the rest is the file. Seeds: tests/fixtures/fuzz/walk_csv/seed
// (fuzz/make_seeds.py). Bad input: InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  foresight::WalkReadOptions options;
  const std::uint8_t pick = data[0];
  switch (pick % 5) {
    case 1:
      options.layout = foresight::WalkLayout::kThor;
      break;
    case 2:
      options.layout = foresight::WalkLayout::kGeneric;
      break;
    case 3:
      options.layout = foresight::WalkLayout::kFrames;
      break;
    case 4:
      options.layout = foresight::WalkLayout::kObsmat;
      break;
    default:
      break;  // detected
  }
  if ((pick / 5) % 2 == 1) options.fps = 2.5;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const foresight::WalkRecording r = foresight::parse_walk_csv(text, "fuzz.csv", options);
    if (r.layouts.size() != 1 || r.spans.size() != 1 || r.extents.size() != 1)
      foresight::fuzz::finding("a file without its layout, span or extent");
    if (options.layout && r.layouts.front().layout != *options.layout) foresight::fuzz::finding("the layout not given");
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
