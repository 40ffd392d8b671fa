#pragma once
// The inputs a robot loop refuses and keeps going: each is counted by cause
// and shown in the loop's state record (loop_state.hpp).
#include <array>
#include <cstddef>
#include <cstdint>

namespace foresight::robot {

enum class RejectedInput : std::uint8_t {
  kUnknownFrame = 0,      // a detection in a frame the transforms cannot bring into the map frame
  kNonFinite = 1,         // a NaN or infinite pose (robot or detection)
  kStaleTransform = 2,    // a robot pose or transform older than max_pose_age_s
  kTimeBackwards = 3,     // the clock jumped backwards (a bag restarting)
  kOutsideMap = 4,        // a detection outside the map's grid
  kRefusedBySession = 5,  // the session refused the observation (SessionError), e.g. a pose off the free space
};
constexpr std::size_t kRejectedInputKinds = 6;
// "unknown_frame", "non_finite", "stale_transform", "time_backwards",
// "outside_map", "refused_by_session": the state record's keys.
const char* to_string(RejectedInput input);

struct RejectedInputCounts {
  std::array<std::uint64_t, kRejectedInputKinds> counts{};

  void add(RejectedInput input) { ++counts[static_cast<std::size_t>(input)]; }
  std::uint64_t operator[](RejectedInput input) const { return counts[static_cast<std::size_t>(input)]; }
  std::uint64_t total() const;
};

}  // namespace foresight::robot
