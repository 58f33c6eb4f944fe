#include "stack_watermark.hpp"

namespace rd::sim {
namespace {

constexpr std::uint32_t kPattern = 0x5AC3A55Cu;
constexpr std::size_t kGuardBytes = 64;

std::uintptr_t stack_pointer() {
    std::uintptr_t sp = 0;
    asm volatile("mov r15, %0" : "=r"(sp));  // r15 is the SH stack pointer
    return sp;
}

volatile std::uint32_t* word_at(std::uintptr_t address) { return reinterpret_cast<volatile std::uint32_t*>(address); }

}  // namespace

std::uintptr_t paint_stack() {
    const std::uintptr_t sp = stack_pointer() & ~std::uintptr_t{3};
    for (std::uintptr_t a = sp - kStackPaintBytes; a < sp - kGuardBytes; a += 4) *word_at(a) = kPattern;
    return sp;
}

std::size_t stack_high_water_bytes(std::uintptr_t from) {
    std::uintptr_t a = from - kStackPaintBytes;
    while (a < from - kGuardBytes && *word_at(a) == kPattern) a += 4;
    return from - a;
}

}  // namespace rd::sim
