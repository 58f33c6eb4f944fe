#pragma once
// Stack high-water mark on the simulator: the words below the caller's stack pointer
// are painted with a pattern; later, the deepest word no longer holding it shows how
// far the stack grew in between. Measures what -fstack-usage can only estimate.
#include <cstddef>
#include <cstdint>

namespace rd::sim {

inline constexpr std::size_t kStackPaintBytes = 8192;

// Paints kStackPaintBytes below the current stack pointer (leaving 64 bytes for this
// call). Returns the stack pointer the depth is measured from.
std::uintptr_t paint_stack();
// Bytes of stack used below `from` since paint_stack().
[[nodiscard]] std::size_t stack_high_water_bytes(std::uintptr_t from);

}  // namespace rd::sim
