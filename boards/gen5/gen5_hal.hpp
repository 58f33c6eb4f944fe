#pragma once
// HAL drivers of the gen5 board: the only code that touches its registers
// (fpga_registers.hpp). Each is a thin translation between SI values and the
// FPGA's fixed-point registers.
#include "rd/hal/analog.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/ir_pairs.hpp"
#include "rd/hal/kicker_io.hpp"
#include "rd/hal/motors.hpp"
#include "rd/hal/system_reset.hpp"
#include "rd/hal/uart.hpp"
#include "rd/hal/watchdog.hpp"

namespace rd::gen5 {

class Wheels final : public hal::WheelMotors {
   public:
    void set_duty(const std::array<float, hal::kWheelCount>& duty) override;
    std::array<std::uint16_t, hal::kWheelCount> encoder_counts() override;
};

class Dribbler final : public hal::DribblerMotor {
   public:
    void set_duty(float duty) override;
    std::uint16_t encoder_count() override;
};

class IrPairs final : public hal::IrPairs {
   public:
    void set_emitters(bool on) override;
    std::array<std::uint16_t, hal::kIrPairCount> read_receivers() override;
};

class Analog final : public hal::AnalogInputs {
   public:
    float read(hal::AnalogChannel channel) override;
};

class KickerOutputs final : public hal::Booster, public hal::Solenoids {
   public:
    void set_charge_enable(bool enable) override;
    void fire(hal::Solenoid which, std::uint32_t width_us) override;
    bool pulse_active() override;
};

class ModemUart final : public hal::Uart {
   public:
    std::size_t read(std::span<std::uint8_t> out) override;
    std::size_t write(std::span<const std::uint8_t> bytes) override;
};

class Clock final : public hal::Clock {
   public:
    hal::Micros now_us() override;
    hal::Micros wait_tick() override;
};

class Watchdog final : public hal::Watchdog {
   public:
    void feed() override;
    bool caused_last_reset() override;
};

// A restart into the bootloader (after an update): interrupts stay masked (they always
// are), the vector base goes back to 0, and the CPU takes the bootloader's reset vector
// as at power-on. ASSUMPTION: no peripheral needs a hardware reset to start again (the
// FPGA's outputs are set by the firmware's start-up, which brakes and disables first).
class Restart final : public hal::SystemReset {
   public:
    [[noreturn]] void restart() override;
};

// Enters an image whose vector table is at `vectors`: VBR to it, the stack pointer and
// the program counter from its power-on reset entries (0: PC, 1: SP).
[[noreturn]] void jump_to(std::uint32_t vectors);

}  // namespace rd::gen5
