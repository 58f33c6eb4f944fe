#pragma once
// The radio link's configuration (link/link.hpp).
#include <cstdint>

#include "rd/codec/futaba_modem.hpp"

namespace rd::fw {

struct LinkConfig {
    std::uint8_t team_id = 0;
    std::uint8_t robot_id = 0;
    codec::ModemConfig modem{};
    std::uint16_t host_address = 0;  // modem address telemetry and replies are sent to
    std::uint32_t failsafe_timeout_ms = 250;
    std::uint32_t response_timeout_ms = 50;    // wait this long for the final P0/N before sending again
    std::uint32_t duplicate_window_ms = 1000;  // a repeated bench/param frame within this is a resend
};

}  // namespace rd::fw
