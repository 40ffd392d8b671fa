#pragma once
// Strong ids: a NodeId cannot be passed where an EdgeId is expected.
#include <cstddef>
#include <cstdint>
#include <functional>

namespace foresight {

template <typename Tag>
struct StrongId {
  std::int32_t value = -1;

  constexpr StrongId() = default;
  constexpr explicit StrongId(std::int32_t v) : value(v) {}
  constexpr bool valid() const { return value >= 0; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  friend constexpr bool operator==(StrongId a, StrongId b) { return a.value == b.value; }
  friend constexpr bool operator!=(StrongId a, StrongId b) { return a.value != b.value; }
  friend constexpr bool operator<(StrongId a, StrongId b) { return a.value < b.value; }
};

using NodeId = StrongId<struct NodeTag>;
using EdgeId = StrongId<struct EdgeTag>;

}  // namespace foresight

template <typename Tag>
struct std::hash<foresight::StrongId<Tag>> {
  std::size_t operator()(foresight::StrongId<Tag> id) const noexcept { return std::hash<std::int32_t>{}(id.value); }
};
