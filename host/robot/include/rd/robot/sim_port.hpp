#pragma once
// Simulated robots in this process as a modem's serial port (--radio sim:ID,...): rd
// robot's desk (boards/sim robots behind a simulated host modem) runs in a thread of its
// own, in real time or scaled, and its host modem's serial port is this SerialPort. What
// the host writes is what the simulated modem's DTE side receives, byte for byte, as on
// the pseudo-terminal. The desk stops when the port is destroyed.
#include <memory>

#include "rd/radio/serial_port.hpp"
#include "rd/robot/desk.hpp"

namespace rd::robot {

[[nodiscard]] std::unique_ptr<radio::SerialPort> open_sim_port(const DeskOptions& options);

// The desk stepped by its reader instead, in model time, with no thread: read(wait_ms)
// advances the model a millisecond at a time until the host's modem has bytes for us or
// wait_ms of model time have passed; write() hands bytes to the modem at the current
// model time; now_ns() is model time, the clock a Station over this port must use. For
// tests (fast and deterministic) and for anything that owns time, as a simulator does.
class SteppedSimPort final : public radio::SerialPort {
   public:
    explicit SteppedSimPort(const DeskOptions& options);

    Result<std::size_t, radio::PortError> read(std::span<std::uint8_t> out, int wait_ms) override;
    Result<Ok, radio::PortError> write(std::span<const std::uint8_t> bytes) override;
    [[nodiscard]] std::string describe() const override { return "stepped simulated robots"; }

    [[nodiscard]] std::int64_t now_ns() const { return static_cast<std::int64_t>(world_.fleet().now()); }
    [[nodiscard]] DeskWorld& world() { return world_; }
    // Model time that passes by itself (the caller's own work between reads).
    void advance_ms(std::uint32_t ms);

   private:
    mutable DeskWorld world_;
    std::vector<std::uint8_t> to_modem_;  // what the modem's port buffer did not take yet
};

}  // namespace rd::robot
