#pragma once
// The simulator's doors for other teams' software, on UDP (every interface):
//   grsim      20011  grSim_Packet: commands and replacement; as grSim, each step's robot
//                     status (send_status) goes to the last sender's address on 30011
//                     for blue and 30012 for yellow;
//   simulator  10300  SimulatorCommand -> SimulatorResponse to the sender;
//   blue       10301  RobotControl for blue -> RobotControlResponse to the sender;
//   yellow     10302  RobotControl for yellow.
// poll() reads what waits (never blocks), acts on it through the RemoteDriver and
// answers; robot feedback is whether each commanded robot's dribbler touches the ball.
// A port 0 takes any free one (tests); port() says which.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rd/sim/grsim_status.hpp"
#include "rd/sim/remote_driver.hpp"
#include "rd/sim/udp_endpoint.hpp"

namespace rd::sim {

struct ControlPortsConfig {
    std::string bind_ip = "0.0.0.0";
    std::uint16_t grsim = 20011;
    std::uint16_t simulator = 10300;
    std::uint16_t blue = 10301;
    std::uint16_t yellow = 10302;
    std::uint16_t grsim_status_blue = 30011;  // on the grSim sender's address
    std::uint16_t grsim_status_yellow = 30012;
};

struct ControlStats {
    std::uint64_t grsim_packets = 0;
    std::uint64_t robot_controls = 0;
    std::uint64_t simulator_commands = 0;
    std::uint64_t malformed = 0;     // datagrams refused by the decoders
    std::uint64_t grsim_status = 0;  // robot status messages sent to the grSim sender
};

enum class ControlPort : std::uint8_t { Grsim, Simulator, Blue, Yellow };

class ControlPorts {
   public:
    [[nodiscard]] static Result<std::unique_ptr<ControlPorts>, SendError> open(const ControlPortsConfig& config,
                                                                               RemoteDriver& driver);
    void poll();
    // After each step: grSim's robot status of both teams, once a grSim sender is known.
    void send_status(std::span<const KickRecord> kicks);
    // A simulation_speed asked for since the last call.
    [[nodiscard]] std::optional<double> take_speed() { return std::exchange(speed_, std::nullopt); }
    [[nodiscard]] std::uint16_t port(ControlPort which) const {
        return endpoints_[static_cast<std::size_t>(which)].port();
    }
    [[nodiscard]] const ControlStats& stats() const { return stats_; }
    // The last refusal's text (for the operator), if any since the last call.
    [[nodiscard]] std::optional<std::string> take_notice() { return std::exchange(notice_, std::nullopt); }

   private:
    ControlPorts(const ControlPortsConfig& config, RemoteDriver& driver, std::vector<UdpEndpoint> endpoints)
        : config_(config), driver_(driver), endpoints_(std::move(endpoints)), status_(driver.robots_per_team()) {}
    void on_grsim(std::span<const std::uint8_t> bytes, const Peer& from);
    void on_simulator(std::span<const std::uint8_t> bytes, const Peer& from);
    void on_robot_control(std::span<const std::uint8_t> bytes, const Peer& from, TeamColor team);
    void note(const RemoteIssue& issue) { notice_ = issue.code + ": " + issue.message; }

    ControlPortsConfig config_;
    RemoteDriver& driver_;
    std::vector<UdpEndpoint> endpoints_;  // by ControlPort
    std::optional<Peer> grsim_sender_;    // the last grSim packet's
    GrsimStatus status_;
    std::vector<GrsimRobotStatus> now_;
    std::vector<std::uint8_t> buffer_ = std::vector<std::uint8_t>(65536);
    std::optional<double> speed_;
    std::optional<std::string> notice_;
    ControlStats stats_;
};

}  // namespace rd::sim
