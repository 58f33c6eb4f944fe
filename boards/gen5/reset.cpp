// Start-up of the gen5 board (no newlib crt0: -nostartfiles). The CPU has loaded
// the stack pointer from the vector table; this sets the FPU mode, copies .data and
// .ramfunc (the code for the ROM's P/E mode) from flash, clears .bss, runs the C++
// constructors and enters rd_gen5_main.
#include <cstdint>

extern "C" {
// Defined by gen5.ld.in.
extern std::uint32_t rd_data_load[];
extern std::uint32_t rd_data_start[];
extern std::uint32_t rd_data_end[];
extern std::uint32_t rd_bss_start[];
extern std::uint32_t rd_bss_end[];
extern std::uint32_t rd_ramfunc_load[];
extern std::uint32_t rd_ramfunc_start[];
extern std::uint32_t rd_ramfunc_end[];
using RdInitFunction = void (*)();
extern RdInitFunction rd_init_array_start[];
extern RdInitFunction rd_init_array_end[];

int rd_gen5_main();  // main.cpp
[[noreturn]] void rd_reset();
[[noreturn]] void rd_unhandled();
}

namespace {

// FPSCR after reset rounds toward zero (RM = 01). The firmware is compiled for
// -m2a-single: single precision (PR = 0), round to nearest (RM = 00); DN = 1
// flushes denormals, which the FPU would otherwise trap on.
constexpr std::uint32_t kFpscrSingleNearestDenormalsZero = 0x00040000u;

}  // namespace

extern "C" [[noreturn]] void rd_reset() {
    asm volatile("lds %0, fpscr" : : "r"(kFpscrSingleNearestDenormalsZero));
    const std::uint32_t* src = rd_data_load;
    for (std::uint32_t* dst = rd_data_start; dst < rd_data_end;) *dst++ = *src++;
    src = rd_ramfunc_load;
    for (std::uint32_t* dst = rd_ramfunc_start; dst < rd_ramfunc_end;) *dst++ = *src++;
    for (std::uint32_t* dst = rd_bss_start; dst < rd_bss_end;) *dst++ = 0;
    for (RdInitFunction* f = rd_init_array_start; f < rd_init_array_end; ++f) (*f)();
    (void)rd_gen5_main();
    rd_unhandled();
}

extern "C" [[noreturn]] void rd_unhandled() {
    for (;;) {}
}
