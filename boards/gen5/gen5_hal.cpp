#include "gen5_hal.hpp"

#include <algorithm>

#include "fpga_registers.hpp"
#include "memory_map.h"

namespace rd::gen5 {
namespace {

using fpga::reg;

std::uint32_t duty_register(float duty) {
    const float clamped = std::clamp(duty, -1.0f, 1.0f);
    const auto q = static_cast<std::int32_t>(clamped * 32767.0f);
    return static_cast<std::uint32_t>(q);
}

}  // namespace

void Wheels::set_duty(const std::array<float, hal::kWheelCount>& duty) {
    for (std::size_t i = 0; i < hal::kWheelCount; ++i) reg(fpga::kWheelDuty0 + 4 * i) = duty_register(duty[i]);
}

std::array<std::uint16_t, hal::kWheelCount> Wheels::encoder_counts() {
    std::array<std::uint16_t, hal::kWheelCount> out{};
    for (std::size_t i = 0; i < hal::kWheelCount; ++i)
        out[i] = static_cast<std::uint16_t>(reg(fpga::kWheelEncoder0 + 4 * i));
    return out;
}

void Dribbler::set_duty(float duty) { reg(fpga::kDribblerDuty) = duty_register(duty); }
std::uint16_t Dribbler::encoder_count() { return static_cast<std::uint16_t>(reg(fpga::kDribblerEncoder)); }

void IrPairs::set_emitters(bool on) { reg(fpga::kIrEmitters) = on ? 1u : 0u; }

std::array<std::uint16_t, hal::kIrPairCount> IrPairs::read_receivers() {
    std::array<std::uint16_t, hal::kIrPairCount> out{};
    for (std::size_t i = 0; i < hal::kIrPairCount; ++i)
        out[i] = static_cast<std::uint16_t>(reg(fpga::kIrAdc0 + 4 * i) & 0x0FFFu);
    return out;
}

float Analog::read(hal::AnalogChannel channel) {
    switch (channel) {
        case hal::AnalogChannel::Battery_V: return static_cast<float>(reg(fpga::kAdcBattery)) * 1e-3f;
        case hal::AnalogChannel::Capacitor_V: return static_cast<float>(reg(fpga::kAdcCapacitor)) * 0.1f;
        case hal::AnalogChannel::BoosterTemperature_C:
            return static_cast<float>(static_cast<std::int32_t>(reg(fpga::kAdcTemperature))) * 0.1f;
        case hal::AnalogChannel::Count: break;
    }
    return 0.0f;
}

void KickerOutputs::set_charge_enable(bool enable) { reg(fpga::kBoosterEnable) = enable ? 1u : 0u; }

void KickerOutputs::fire(hal::Solenoid which, std::uint32_t width_us) {
    if (pulse_active()) return;
    reg(fpga::kKickWidth) = width_us;
    reg(fpga::kKickFire) = which == hal::Solenoid::Chip ? 2u : 1u;
}

bool KickerOutputs::pulse_active() { return (reg(fpga::kKickBusy) & 1u) != 0; }

std::size_t ModemUart::read(std::span<std::uint8_t> out) {
    std::size_t n = 0;
    while (n < out.size() && (reg(fpga::kUartStatus) & fpga::kUartRxAvailable) != 0)
        out[n++] = static_cast<std::uint8_t>(reg(fpga::kUartData));
    return n;
}

std::size_t ModemUart::write(std::span<const std::uint8_t> bytes) {
    std::size_t n = 0;
    while (n < bytes.size() && (reg(fpga::kUartStatus) & fpga::kUartTxFull) == 0) reg(fpga::kUartData) = bytes[n++];
    return n;
}

hal::Micros Clock::now_us() { return reg(fpga::kTimerUs); }

hal::Micros Clock::wait_tick() {
    // Polls the FPGA's 1 ms flag; the watchdog catches a board whose flag never comes.
    while ((reg(fpga::kTickFlag) & 1u) == 0) {}
    reg(fpga::kTickFlag) = 1u;
    return now_us();
}

void Watchdog::feed() { reg(fpga::kWatchdogKick) = fpga::kWatchdogKey; }

void jump_to(std::uint32_t vectors) {
    const auto* table = reinterpret_cast<const volatile std::uint32_t*>(std::uintptr_t{vectors});
    // Fixed registers: none of them may be r15, which the sequence overwrites.
    register std::uint32_t pc asm("r1") = table[0];
    register std::uint32_t sp asm("r2") = table[1];
    register std::uint32_t base asm("r3") = vectors;
    asm volatile(
        "ldc %0, vbr\n\t"
        "mov %1, r15\n\t"
        "jmp @%2\n\t"
        "nop"
        :
        : "r"(base), "r"(sp), "r"(pc)
        : "memory");
    __builtin_unreachable();
}

void Restart::restart() { jump_to(RD_GEN5_BOOT_ORIGIN); }
bool Watchdog::caused_last_reset() { return (reg(fpga::kResetCause) & 1u) != 0; }

}  // namespace rd::gen5
