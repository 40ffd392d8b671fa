#pragma once
// Private to the search chains: Σ x_i added in the order Eigen 3.4's
// VectorXd::sum() adds them, for a vector given only by the entries that may
// be non-zero. A prediction over the few nodes that can carry belief
// (belief_horizon.hpp) then normalises by the very sum PersonHmm::predict_into
// divides by, bit for bit, without touching the other entries.
//
// Eigen's linear vectorised reduction (Redux.h) over n doubles in packets of
// P (P = 2 with SSE2, the x86-64 default; P = 1 without vectorisation) keeps
// two packet accumulators, that is 2P lanes: entry i < 2P·⌊n / 2P⌋ goes to
// lane i mod 2P; then lane l and lane l + P are added, one more packet (when
// P·⌊n / P⌋ passes the last full pair of packets) is added on top, the P
// sums are added in order, and the last n mod P entries come one by one.
// Without vectorisation it is the plain left-to-right sum. Adding a zero to a
// non-negative partial sum leaves it unchanged, so entries left out (the
// zeros) cost nothing and change nothing.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

namespace foresight::search::detail {

class EigenOrderSum {
 public:
#ifdef EIGEN_VECTORIZE_SSE2
  static constexpr std::size_t kPacket = Eigen::internal::packet_traits<double>::size;
#else
  static constexpr std::size_t kPacket = 1;
#endif
  static_assert(kPacket == 1 || kPacket == 2,
                "EigenOrderSum replays the SSE2 (or scalar) summation order; other packet sizes need their own lanes");
  static constexpr std::size_t kSlots = 7;  // with SSE2: 4 lanes, the extra packet's 2, the odd tail

  // The slot entry `i` of an n-vector is added into.
  static std::uint8_t slot(std::size_t i, std::size_t n) {
    if constexpr (kPacket == 1) {
      return 0;
    } else {
      const std::size_t end2 = n / (2 * kPacket) * (2 * kPacket);
      const std::size_t end = n / kPacket * kPacket;
      if (i < end2) return static_cast<std::uint8_t>(i % (2 * kPacket));
      if (i < end) return static_cast<std::uint8_t>(2 * kPacket + (i - end2));
      return static_cast<std::uint8_t>(3 * kPacket);  // n odd: the last entry, added alone
    }
  }

  // The sum from each slot's partial sum (its entries added in ascending index order, from 0).
  static double total(const std::array<double, kSlots>& slots) {
    if constexpr (kPacket == 1) {
      return slots[0];
    } else {
      double lo = slots[0] + slots[2];  // packet_res0 + packet_res1
      double hi = slots[1] + slots[3];
      lo += slots[4];  // the packet past the unrolled pairs (0 when there is none)
      hi += slots[5];
      return (lo + hi) + slots[6];  // predux, then the odd entry
    }
  }
};

}  // namespace foresight::search::detail
