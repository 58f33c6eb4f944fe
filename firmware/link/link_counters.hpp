#pragma once
// What the link counts: every frame it accepts or rejects, and why, and what it sends.
#include <cstdint>

namespace rd::fw {

struct LinkCounters {
    std::uint32_t accepted = 0;  // command frames
    std::uint32_t bad_crc = 0;
    std::uint32_t wrong_team = 0;
    std::uint32_t stale = 0;
    std::uint32_t not_addressed = 0;  // valid command frame without an entry for us, bench/param for another robot
    std::uint32_t other_frames = 0;   // valid frames of a type the robot does not act on (telemetry, replies)
    std::uint32_t decode_errors = 0;  // valid CRC but malformed
    std::uint32_t modem_errors = 0;   // framing errors reported by the modem receiver
    std::uint32_t telemetry_sent = 0;
    std::uint32_t telemetry_skipped = 0;     // modem still busy with the previous packet
    std::uint32_t modem_refused = 0;         // N1..N3: the destination did not take the packet
    std::uint32_t modem_command_errors = 0;  // N0: the modem refused our command
    // Bench and parameter frames for us handed to the robot, per kind (resends not included).
    std::uint32_t bench_kicks = 0;
    std::uint32_t bench_dribbles = 0;
    std::uint32_t bench_wheels = 0;
    std::uint32_t param_reads = 0;
    std::uint32_t param_writes = 0;
    std::uint32_t duplicates = 0;        // resent bench kicks, dribbles and parameter writes, not acted on again
    std::uint32_t requests_dropped = 0;  // the request queue was full
    std::uint32_t replies_sent = 0;
    std::uint32_t replies_dropped = 0;  // a reply was already waiting for the modem, or the UART refused it
    std::uint32_t flash_frames = 0;     // handed to the flash sink
};

}  // namespace rd::fw
