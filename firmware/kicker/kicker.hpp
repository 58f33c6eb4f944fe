#pragma once
// Booster and solenoid control: charges the capacitor to a target voltage, fires
// straight and chip kicks with a calibrated pulse width, and discharges it safely.
//
// Safety rules, each enforced in one place (booster_should_charge / step):
//   - the booster is off whenever a pulse is active, in Kicking, Discharging, Fault,
//     and whenever the capacitor is at or above the target or the over-voltage limit;
//   - the target is clamped to [min_target_V, max_target_V] (150..200 V);
//   - no kick below min_kick_fraction · target;
//   - charge timeout, no voltage rise, over-voltage and over-temperature latch a
//     fault, which turns the booster off and discharges; it clears only when the host
//     turns charging off and the capacitor is safe.
// A bench kick (bench_kick) is an immediate kick like a command's and takes the same
// path through the table: it obeys every rule above and never clears a fault, and
// reconfigure() (a parameter written at run time) keeps the state and latched faults.
// The state machine itself is the table in kicker_table.hpp.
#include <array>
#include <cstdint>

#include "config/kicker_config.hpp"
#include "kicker/kicker_table.hpp"
#include "rd/hal/analog.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/kicker_io.hpp"

namespace rd::fw {

enum class KickKind : std::uint8_t { None = 0, Straight, Chip };
enum class KickTrigger : std::uint8_t { Now = 0, WhenBallSensed };

// What the host asks of the kicker, from one accepted command (the robot translates
// the wire's command into it, app/wire_types.hpp).
struct KickerCommand {
    bool charge_enable = false;
    bool discharge = false;  // dump the capacitor safely
    KickKind kind = KickKind::None;
    KickTrigger trigger = KickTrigger::Now;
    float speed_mps = 0.0f;
    float arm_timeout_s = 0.25f;  // WhenBallSensed only
};

struct KickerStatus {
    KickerState state = KickerState::Idle;
    float capacitor_V = 0.0f;
    float target_V = 0.0f;
    std::uint16_t faults = 0;  // RobotFault bits
    bool booster_on = false;
    std::uint32_t kicks = 0;
    std::uint32_t refused_kicks = 0;  // immediate kicks (command or bench) that could not fire
    std::uint32_t bench_kicks = 0;    // bench kicks fired (also counted in kicks)
    std::uint32_t bench_refused = 0;  // bench kicks refused (also counted in refused_kicks)
    std::uint32_t last_pulse_us = 0;
};

struct KickerIo {
    hal::Booster& booster;
    hal::Solenoids& solenoids;
    hal::AnalogInputs& analog;
};

// Pulse width for a kick of `speed_mps` (clamped to the calibration's range and the
// configured pulse bounds).
[[nodiscard]] std::uint32_t kick_pulse_us(const KickCalibration& cal, float speed_mps, std::uint32_t min_us,
                                          std::uint32_t max_us);

class Kicker {
   public:
    explicit Kicker(const KickerIo& io) : io_(io) {}

    [[nodiscard]] bool configure(const KickerConfig& config);
    // A changed configuration while running (a parameter write): the same checks as
    // configure(), and the target must lie within [min_target_V, max_target_V]. Unlike
    // configure() it keeps the state, the counters and any latched fault. False (and
    // the old configuration kept) if refused.
    [[nodiscard]] bool reconfigure(const KickerConfig& config);
    // One accepted command's charge, discharge and kick.
    void command(const KickerCommand& command, hal::Micros now_us);
    // Without the link, pending kick requests are dropped (disarmed) and the capacitor
    // is discharged (the failsafe rule, link/failsafe.hpp).
    void set_link_ok(bool ok);
    // Drops the kicks command frames asked for (immediate or armed), keeping the charge
    // and a pending bench kick: the failsafe rule (link/failsafe.hpp) without command
    // frames.
    void disarm();
    // Bench test kicks, answered in the next step() like an immediate command kick:
    // fired if one could fire (capacitor at min_kick_fraction · target or above, not
    // kicking or cooling down, no fault, link up), else refused and counted.
    // By speed: the calibrated width. By pulse: exactly pulse_us, clamped to
    // [min_pulse_us, max_pulse_us]. A kind other than Straight or Chip is ignored.
    void bench_kick_speed(KickKind kind, float speed_mps);
    void bench_kick_pulse(KickKind kind, std::uint32_t pulse_us);
    // Clamped to [min_target_V, max_target_V].
    void set_target_voltage(float volts);
    void step(hal::Micros now_us, bool ball_sensed);

    [[nodiscard]] const KickerStatus& status() const { return status_; }

   private:
    struct KickRequest {
        KickKind kind = KickKind::None;
        float speed_mps = 0.0f;
        bool bench = false;
        bool fixed_pulse = false;  // pulse_us as given, not from the calibration
        std::uint32_t pulse_us = 0;
    };

    [[nodiscard]] static bool valid(const KickerConfig& config);

    [[nodiscard]] KickerConditions conditions(hal::Micros now_us, bool ball_sensed, bool pulse_active) const;
    void update_faults(hal::Micros now_us);
    void enter(KickerState next, hal::Micros now_us);
    void fire(const KickRequest& kick);
    void discharge_pulse(hal::Micros now_us, bool pulse_active);
    [[nodiscard]] bool booster_should_charge(bool pulse_active) const;

    KickerIo io_;
    KickerConfig config_{};
    bool charge_enable_ = false;
    bool discharge_ = false;
    bool link_ok_ = false;
    KickRequest now_request_{};
    KickRequest arm_request_{};
    hal::Micros arm_until_us_ = 0;
    hal::Micros state_since_us_ = 0;
    hal::Micros last_discharge_us_ = 0;
    hal::Micros rise_window_start_us_ = 0;
    float rise_window_start_V_ = 0.0f;
    float temperature_C_ = 25.0f;
    bool rise_window_open_ = false;
    bool pulse_seen_ = false;  // the pulse of this kick has been observed active
    std::uint32_t kicking_steps_ = 0;
    KickerStatus status_{};
};

}  // namespace rd::fw
