#pragma once
// Drives a host loop from a packet source until the source ends, the caller says stop,
// or something fatal happens (a damaged log, a recording that cannot be written).
#include <functional>
#include <string>

#include "rd/loop/host_loop.hpp"
#include "rd/loop/packet.hpp"

namespace rd::loop {

struct RunOptions {
    int wait_ms = 10;                                    // longest wait for a packet before keep_going is asked again
    std::function<bool()> keep_going;                    // null: until the source ends
    std::function<void(const Packet&)> before_step;      // e.g. pacing a replay in real time
    std::function<void(const std::string&)> on_dropped;  // a datagram lost to a receive error
};

enum class RunError : std::uint8_t { Source, Record };

// finish() is called on the loop whatever the outcome.
[[nodiscard]] Result<Ok, RunError> run(PacketSource& source, HostLoop& loop, const RunOptions& options = {});

}  // namespace rd::loop
