#include "foresight/runtime/robot/rejected_input.hpp"

#include <numeric>

namespace foresight::robot {

const char* to_string(RejectedInput input) {
  switch (input) {
    case RejectedInput::kUnknownFrame:
      return "unknown_frame";
    case RejectedInput::kNonFinite:
      return "non_finite";
    case RejectedInput::kStaleTransform:
      return "stale_transform";
    case RejectedInput::kTimeBackwards:
      return "time_backwards";
    case RejectedInput::kOutsideMap:
      return "outside_map";
    case RejectedInput::kRefusedBySession:
      return "refused_by_session";
  }
  return "?";
}

std::uint64_t RejectedInputCounts::total() const {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

}  // namespace foresight::robot
