#pragma once
// The scripted world of the sh2a-sim board: the robot, its simulated hardware, and
// a host that sends 60 Hz command frames through the modem. Programs must own it as
// a local of main(): newlib's SH crt0 calls main without running global constructors.
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/main_loop.hpp"
#include "app/robot.hpp"
#include "rd/codec/command_frame.hpp"
#include "sim_hal.hpp"
#include "sim_param_flash.hpp"

namespace rd::sim {

class Scenario {
   public:
    // The flash outlives the Scenario: a second Scenario over it is the robot restarted.
    explicit Scenario(SimParamFlash& param_flash);

    // Loads the stored parameters over `config`, then configures the robot.
    [[nodiscard]] bool configure();
    static constexpr std::size_t kMaxPacketBytes = codec::kMaxCommandFrameBytes + codec::kRbnOverheadBytes;
    // The bytes the modem hands over for one command frame to our robot (next sequence).
    std::size_t make_packet(const codec::RobotCommand& command, std::span<std::uint8_t> packet);
    // Queues one command frame for our robot.
    void send(const codec::RobotCommand& command);
    // The bytes the modem hands over for any frame (a bench or parameter frame).
    static std::size_t make_frame_packet(std::span<const std::uint8_t> frame, std::span<std::uint8_t> packet);
    // Queues any frame, as the modem delivers it.
    void send_frame(std::span<const std::uint8_t> frame);
    // One 1 kHz tick: the hardware model advances, then the firmware's main loop runs.
    bool tick();

    SimWheels wheels;
    SimDribbler dribbler;
    SimIr ir;
    SimKickerHardware kicker_hw;
    SimModemUart uart;
    SimClock clock;
    SimWatchdog watchdog;
    fw::Robot robot;
    fw::RobotConfig config{};
    fw::ParamBoot boot = fw::ParamBoot::Defaults;
    std::uint16_t sequence = 0;
};

}  // namespace rd::sim
