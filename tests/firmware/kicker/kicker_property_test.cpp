// Property test: long random command sequences against a physical model of the
// booster and capacitor. Throughout every sequence:
//   - the capacitor never exceeds the maximum target voltage (+ one step of rise);
//   - the booster is never enabled while a solenoid pulse is active, nor in the
//     Kicking, Discharging or Fault states;
//   - a kick is only ever fired at or above the minimum kick voltage.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "kicker/kicker.hpp"

using rd::fw::Kicker;
using rd::fw::KickerConfig;
using rd::fw::KickerState;
using rd::fw::KickKind;
using rd::fw::KickTrigger;

namespace {

// 15 V -> 200 V booster into 4500 µF at constant power (about 2 s from 0 to 200 V),
// solenoid pulses that drain the capacitor, a slow leak.
class CapacitorPlant final : public rd::hal::Booster, public rd::hal::Solenoids, public rd::hal::AnalogInputs {
   public:
    void set_charge_enable(bool enable) override {
        charging = enable;
        if (enable && pulse) ++violations;
    }
    void fire(rd::hal::Solenoid, std::uint32_t width_us) override {
        if (pulse) return;
        if (charging) ++violations;
        pulse = true;
        pulse_left_us = width_us;
    }
    bool pulse_active() override { return pulse; }
    float read(rd::hal::AnalogChannel channel) override {
        return channel == rd::hal::AnalogChannel::Capacitor_V            ? volts
               : channel == rd::hal::AnalogChannel::BoosterTemperature_C ? temperature_C
                                                                         : 16.0f;
    }

    void advance_1ms() {
        constexpr float kDt = 0.001f;
        if (charging && !booster_dead) { volts += 45.0f / (4500e-6f * std::max(volts, 15.0f)) * kDt; }
        if (pulse) {
            const float ms = static_cast<float>(std::min<std::uint32_t>(pulse_left_us, 1000u)) * 1e-3f;
            volts *= std::exp(-ms / 5.0f);  // a coil discharges the capacitor with τ ≈ 5 ms
            pulse_left_us -= std::min<std::uint32_t>(pulse_left_us, 1000u);
            pulse = pulse_left_us > 0;
        }
        volts -= volts * kDt / 100.0f;  // bleeder: τ = 100 s
    }

    float volts = 0.0f;
    float temperature_C = 25.0f;
    bool charging = false;
    bool pulse = false;
    bool booster_dead = false;
    std::uint32_t pulse_left_us = 0;
    unsigned violations = 0;
};

constexpr int kSequences = 100;
constexpr int kStepsPerSequence = 30000;  // 30 s at 1 kHz each

}  // namespace

TEST_GROUP(KickerProperty){};

TEST(KickerProperty, VoltageBoundAndNoChargeWhileKickingHoldUnderRandomCommands) {
    std::mt19937 rng(20261212u);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const KickerConfig config{};
    unsigned visited = 0;
    unsigned long steps = 0;
    unsigned long kicks = 0;
    float highest_V = 0.0f;

    for (int seq = 0; seq < kSequences; ++seq) {
        CapacitorPlant plant;
        Kicker kicker({plant, plant, plant});
        CHECK(kicker.configure(config));
        bool link = true;
        int link_down_ms = 0;
        int hot_ms = 0;
        int dead_ms = 0;
        bool ball = false;
        rd::fw::KickerCommand command{};
        std::uint32_t kicks_before = 0;

        for (int t = 0; t < kStepsPerSequence; ++t) {
            const auto now = static_cast<rd::hal::Micros>(t * 1000);
            if (t % 16 == 0) {  // a 60 Hz command frame
                command.charge_enable = unit(rng) < 0.85f;
                command.discharge = unit(rng) < 0.02f;
                const float k = unit(rng);
                command.kind = k < 0.03f ? KickKind::Straight : k < 0.045f ? KickKind::Chip : KickKind::None;
                command.trigger = unit(rng) < 0.5f ? KickTrigger::Now : KickTrigger::WhenBallSensed;
                command.speed_mps = unit(rng) * 15.0f;
                command.arm_timeout_s = 0.25f + unit(rng) * 1.75f;
                if (unit(rng) < 0.001f) kicker.set_target_voltage(unit(rng) * 300.0f);
                if (link_down_ms == 0 && unit(rng) < 0.01f) link_down_ms = static_cast<int>(unit(rng) * 800.0f);
                if (hot_ms == 0 && unit(rng) < 0.002f) hot_ms = 200;
                if (dead_ms == 0 && unit(rng) < 0.002f) dead_ms = 2000;
                if (unit(rng) < 0.1f) ball = !ball;
                link = link_down_ms == 0;
                if (link) kicker.command(command, now);
            }
            link_down_ms = std::max(0, link_down_ms - 1);
            plant.temperature_C = hot_ms > 0 ? 90.0f : 25.0f;
            hot_ms = std::max(0, hot_ms - 1);
            plant.booster_dead = dead_ms > 0;
            dead_ms = std::max(0, dead_ms - 1);

            kicker.set_link_ok(link);
            const float volts_before = plant.volts;
            kicker.step(now, ball);
            const auto& s = kicker.status();
            if (s.kicks != kicks_before) {
                CHECK(volts_before >= config.min_kick_fraction * s.target_V - 1e-3f);
                kicks_before = s.kicks;
                ++kicks;
            }
            const bool no_charge_state =
                s.state == KickerState::Kicking || s.state == KickerState::Discharging || s.state == KickerState::Fault;
            if (no_charge_state) CHECK_FALSE(plant.charging);
            CHECK(!(plant.charging && plant.pulse));
            plant.advance_1ms();
            CHECK(plant.volts <= config.max_target_V + 0.5f);
            highest_V = std::max(highest_V, plant.volts);
            visited |= 1u << static_cast<unsigned>(s.state);
            ++steps;
        }
        LONGS_EQUAL(0, plant.violations);
    }
    // The random sequences must actually reach every state, or the property says little.
    LONGS_EQUAL((1u << rd::fw::kKickerStateCount) - 1u, visited);
    CHECK(kicks > 100);
    CHECK(highest_V > 195.0f);
    std::printf("\nKickerProperty: %d sequences, %lu steps, %lu kicks, highest %.2f V\n", kSequences, steps, kicks,
                static_cast<double>(highest_V));
}
