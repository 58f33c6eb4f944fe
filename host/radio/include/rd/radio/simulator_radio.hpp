#pragma once
// The radio when the robots are another simulator's (grSim, ER-Force's simulator-cli):
// `grsim:` sends grSim's command protocol, `simctl:` the SSL simulation protocol's
// RobotControl (simulator_commands.hpp has the translation). Every command frame the
// host loop sends is decoded (the shared codec) and goes out as one datagram for all its
// robots; the newest frame wins while one waits, as on the modem. What the simulator says
// of the robots comes back as frames of their own origin, as it sent them, for the loop to
// decode into the snapshots' telemetry: grSim's Robots_Status from the status port (grSim
// sends it to our address on 30011 blue / 30012 yellow), a RobotControlResponse with
// feedback; bytes that are neither are counted (receive_errors) and dropped. A response's
// errors become notices (once per different text).
// Frames other than commands (bench, parameters, flash) mean nothing to a simulator:
// refused.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rd/radio/radio.hpp"
#include "rd/radio/serial_port.hpp"

namespace rd::radio {

enum class SimulatorProtocol : std::uint8_t { Grsim, SimulationProtocol };

struct SimulatorRadioConfig {
    SimulatorProtocol protocol = SimulatorProtocol::Grsim;
    bool yellow = false;
    double chip_angle_deg = 63.43494882;
};

class SimulatorRadio final : public Radio {
   public:
    // `port`: a datagram socket to the simulator (open_udp); `status`: where grSim's robot
    // status comes (open_udp_listener), or null.
    SimulatorRadio(std::unique_ptr<SerialPort> port, std::unique_ptr<SerialPort> status,
                   const SimulatorRadioConfig& config);

    SendId send_command(std::span<const std::uint8_t> frame) override;
    Result<SendId, RadioError> send(std::optional<std::uint8_t> robot_id, std::span<const std::uint8_t> frame) override;
    Result<Ok, RadioError> poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) override;
    [[nodiscard]] bool idle() const override { return !pending_; }
    [[nodiscard]] std::string describe() const override;
    [[nodiscard]] const RadioStats& stats() const override { return stats_; }

   private:
    struct Pending {
        SendId id = 0;
        std::vector<std::uint8_t> frame;
    };

    void on_response(std::span<const std::uint8_t> bytes, std::int64_t now_ns, RadioEvents& out);
    void read_status(std::int64_t now_ns, int wait_ms, RadioEvents& out);

    std::unique_ptr<SerialPort> port_;
    std::unique_ptr<SerialPort> status_;
    SimulatorRadioConfig config_;
    std::optional<Pending> pending_;
    std::vector<SendDone> refused_;  // reported at the next poll
    SendId next_id_ = 1;
    RadioStats stats_;
    std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(65536);
    std::string last_notice_;
};

}  // namespace rd::radio
