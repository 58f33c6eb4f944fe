#pragma once
// The kicker's configuration (kicker/kicker.hpp).
#include <cstdint>

namespace rd::fw {

// pulse_ms = c0 + c1 · v + c2 · v², v the requested ball speed in m/s (per robot).
// The kicker refuses a calibration whose pulse would shorten as the requested speed
// rises anywhere in [0, max_speed_mps] (c1 < 0, or c1 + 2 · c2 · max_speed_mps < 0).
struct KickCalibration {
    float c0_ms = 0.3f;
    float c1_ms_per_mps = 0.35f;
    float c2_ms_per_mps2 = 0.02f;
    float max_speed_mps = 11.2f;
};

struct KickerConfig {
    float target_V = 200.0f;
    float min_target_V = 150.0f;
    float max_target_V = 200.0f;
    float hysteresis_V = 5.0f;
    float min_kick_fraction = 0.8f;  // of the target voltage
    float over_voltage_V = 210.0f;   // cut-off and fault (capacitor rated above this)
    float safe_V = 30.0f;            // "discharged"
    float max_temperature_C = 80.0f;
    std::uint32_t charge_timeout_ms = 4000;  // nominal charge to 200 V takes about 2 s
    std::uint32_t no_rise_window_ms = 1000;  // charging this long must raise the voltage by
    float min_rise_V = 2.0f;                 // at least this much
    std::uint32_t cooldown_ms = 100;
    std::uint32_t min_pulse_us = 200;
    std::uint32_t max_pulse_us = 8000;
    std::uint32_t discharge_pulse_us = 300;  // too short to move a ball far
    std::uint32_t discharge_period_ms = 20;
    KickCalibration straight{};
    KickCalibration chip{0.5f, 0.8f, 0.05f, 6.0f};
};

}  // namespace rd::fw
