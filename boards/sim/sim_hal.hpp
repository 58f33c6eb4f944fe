#pragma once
// The sim board's hal/ implementations: each is a thin view of one part of the robot
// model (sim_robot.hpp owns them), at the model's current time. A few calls per tick.
#include <array>

#include "analog_model.hpp"
#include "dribbler_model.hpp"
#include "drive_model.hpp"
#include "ir_model.hpp"
#include "kicker_model.hpp"
#include "modem_model.hpp"
#include "rd/hal/analog.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/ir_pairs.hpp"
#include "rd/hal/kicker_io.hpp"
#include "rd/hal/motors.hpp"
#include "rd/hal/system_reset.hpp"
#include "rd/hal/uart.hpp"
#include "rd/hal/watchdog.hpp"

namespace rd::simboard {

// The model time the HAL reads: set by the robot before each firmware tick.
struct BoardTime {
    Nanos now_ns = 0;
    Nanos boot_ns = 0;  // when the firmware started: its clock counts from here
    [[nodiscard]] hal::Micros micros() const { return static_cast<hal::Micros>((now_ns - boot_ns) / 1000u); }
};

class SimWheels final : public hal::WheelMotors {
   public:
    explicit SimWheels(const DriveModel& drive) : drive_(drive) {}
    void set_duty(const std::array<float, hal::kWheelCount>& duty) override { duty_ = duty; }
    std::array<std::uint16_t, hal::kWheelCount> encoder_counts() override {
        return {drive_.encoder_count(0), drive_.encoder_count(1), drive_.encoder_count(2), drive_.encoder_count(3)};
    }
    [[nodiscard]] const std::array<float, hal::kWheelCount>& duty() const { return duty_; }
    void stop() { duty_ = {}; }

   private:
    const DriveModel& drive_;
    std::array<float, hal::kWheelCount> duty_{};
};

class SimDribblerMotor final : public hal::DribblerMotor {
   public:
    explicit SimDribblerMotor(const DribblerModel& dribbler) : dribbler_(dribbler) {}
    void set_duty(float duty) override { duty_ = duty; }
    std::uint16_t encoder_count() override { return dribbler_.encoder_count(); }
    [[nodiscard]] float duty() const { return duty_; }
    void stop() { duty_ = 0.0f; }

   private:
    const DribblerModel& dribbler_;
    float duty_ = 0.0f;
};

class SimIrPairs final : public hal::IrPairs {
   public:
    SimIrPairs(IrModel& ir, Rng& rng) : ir_(ir), rng_(rng) {}
    void set_emitters(bool on) override { ir_.set_emitters(on); }
    std::array<std::uint16_t, hal::kIrPairCount> read_receivers() override { return ir_.read(rng_); }

   private:
    IrModel& ir_;
    Rng& rng_;
};

class SimAnalog final : public hal::AnalogInputs {
   public:
    SimAnalog(const Battery& battery, const KickerModel& kicker, Rng& rng)
        : battery_(battery), kicker_(kicker), rng_(rng) {}
    float read(hal::AnalogChannel channel) override {
        switch (channel) {
            case hal::AnalogChannel::Battery_V:
                return adc_read(battery_.voltage(), constants::kAdcBatteryFullScale_V, rng_);
            case hal::AnalogChannel::Capacitor_V:
                return adc_read(kicker_.capacitor_V(), constants::kAdcCapacitorFullScale_V, rng_);
            case hal::AnalogChannel::BoosterTemperature_C:
                return adc_read(kicker_.temperature_C(), constants::kAdcTemperatureFullScale_C, rng_);
            case hal::AnalogChannel::Count: break;
        }
        return 0.0f;
    }

   private:
    const Battery& battery_;
    const KickerModel& kicker_;
    Rng& rng_;
};

class SimKickerIo final : public hal::Booster, public hal::Solenoids {
   public:
    SimKickerIo(KickerModel& kicker, const BoardTime& time) : kicker_(kicker), time_(time) {}
    void set_charge_enable(bool enable) override { kicker_.set_charge_enable(enable); }
    void fire(hal::Solenoid which, std::uint32_t width_us) override {
        (void)kicker_.fire(which, width_us, time_.now_ns);
    }
    bool pulse_active() override { return kicker_.pulse_active(time_.now_ns); }

   private:
    KickerModel& kicker_;
    const BoardTime& time_;
};

// The robot's UART on its modem, or on a cable to the host.
class SimUart final : public hal::Uart {
   public:
    SimUart(DtePort& modem, const BoardTime& time) : modem_(modem), time_(time) {}
    std::size_t read(std::span<std::uint8_t> out) override { return modem_.dte_read(out, time_.now_ns); }
    std::size_t write(std::span<const std::uint8_t> bytes) override { return modem_.dte_write(bytes, time_.now_ns); }

   private:
    DtePort& modem_;
    const BoardTime& time_;
};

class SimClock final : public hal::Clock {
   public:
    explicit SimClock(const BoardTime& time) : time_(time) {}
    hal::Micros now_us() override { return time_.micros(); }
    // The model calls the firmware when the tick is due: no waiting here.
    hal::Micros wait_tick() override { return time_.micros(); }

   private:
    const BoardTime& time_;
};

class SimWatchdog final : public hal::Watchdog {
   public:
    explicit SimWatchdog(const BoardTime& time) : time_(time) {}
    void feed() override { fed_ns_ = time_.now_ns; }
    bool caused_last_reset() override { return bit_; }
    void restarted(bool by_watchdog, Nanos now_ns) {
        bit_ = by_watchdog;
        fed_ns_ = now_ns;
    }
    [[nodiscard]] bool expired(Nanos now_ns, Nanos timeout_ns) const { return now_ns - fed_ns_ > timeout_ns; }

   private:
    const BoardTime& time_;
    Nanos fed_ns_ = 0;
    bool bit_ = false;
};

// The firmware asks for a restart (after an update); the robot does it when the tick ends.
class SimReset final : public hal::SystemReset {
   public:
    void restart() override { requested = true; }
    bool requested = false;
};

}  // namespace rd::simboard
