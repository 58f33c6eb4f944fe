#include "scenario.hpp"

#include <array>

#include "rd/codec/futaba_modem_side.hpp"

namespace rd::sim {

Scenario::Scenario(SimParamFlash& param_flash) : Scenario(param_flash, own_update_area) {}

Scenario::Scenario(SimParamFlash& param_flash, hal::ImageFlash& update_area)
    : robot(
          fw::RobotHal{wheels, dribbler, ir, kicker_hw, kicker_hw, kicker_hw, uart, param_flash, update_area, reset}) {
    config.link.team_id = 1;
    config.link.robot_id = 4;
}

bool Scenario::configure() {
    start = fw::start_robot(robot, config, {true, false, running}, clock, watchdog);
    boot = start.params;
    config = start.config;
    return start.configured;
}

// "RBN" sss lll <message> CR LF, as the robot's modem delivers a packet (from the host's
// modem, address 000).
std::size_t Scenario::make_frame_packet(std::span<const std::uint8_t> message, std::span<std::uint8_t> packet) {
    if (message.size() > codec::kMaxFlashDataFrameBytes) return 0;
    const auto rbn = codec::encode_rbn(0, message, packet);
    return rbn.error == codec::ModemEncodeError::Ok ? rbn.size : 0;
}

std::size_t Scenario::make_packet(const codec::RobotCommand& command, std::span<std::uint8_t> packet) {
    codec::CommandFrame frame{};
    frame.team_id = config.link.team_id;
    frame.sequence = ++sequence;
    frame.robot_count = 1;
    frame.robots[0] = command;
    frame.robots[0].robot_id = config.link.robot_id;
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> body{};
    const auto encoded = codec::encode_command(frame, body);
    if (encoded.error != codec::EncodeError::Ok) return 0;
    return make_frame_packet(std::span<const std::uint8_t>(body).first(encoded.size), packet);
}

void Scenario::send(const codec::RobotCommand& command) {
    std::array<std::uint8_t, kMaxPacketBytes> packet{};
    const std::size_t n = make_packet(command, packet);
    (void)uart.receive(std::span<const std::uint8_t>(packet).first(n));
}

void Scenario::send_frame(std::span<const std::uint8_t> frame) {
    std::array<std::uint8_t, kMaxFramePacketBytes> packet{};
    const std::size_t n = make_frame_packet(frame, packet);
    (void)uart.receive(std::span<const std::uint8_t>(packet).first(n));
}

bool Scenario::tick() {
    for (auto& m : wheels.motors) m.advance_1ms();
    dribbler.motor.advance_1ms();
    kicker_hw.advance_1ms();
    return fw::run_one_tick(robot, clock, watchdog);
}

}  // namespace rd::sim
