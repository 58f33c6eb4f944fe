#pragma once
// The scripted world of the sh2a-sim board: the robot, its simulated hardware, and
// a host that sends 60 Hz command frames through the modem. Programs must own it as
// a local of main(): newlib's SH crt0 calls main without running global constructors.
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/main_loop.hpp"
#include "app/robot.hpp"
#include "app/start.hpp"
#include "ram_image_flash.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/hal/system_reset.hpp"
#include "sim_hal.hpp"
#include "sim_param_flash.hpp"

namespace rd::sim {

// The image areas of this board: small (the simulator's memory), 128-byte program units.
inline constexpr std::uint32_t kImageUnitBytes = 128;
class SimImageArea final : public boards::RamImageFlash<8192, kImageUnitBytes> {
   public:
    using RamImageFlash::RamImageFlash;
};
inline constexpr std::uint32_t kRunningAreaBlocks[] = {2048, 2048, 4096};
inline constexpr std::uint32_t kUpdateAreaBlocks[] = {8192};

// A restart asked by the firmware, noted for the program to act on.
class SimReset final : public hal::SystemReset {
   public:
    void restart() override { ++restarts; }
    std::uint32_t restarts = 0;
};

class Scenario {
   public:
    // The flashes outlive the Scenario: a second Scenario over them is the robot restarted.
    explicit Scenario(SimParamFlash& param_flash);
    Scenario(SimParamFlash& param_flash, hal::ImageFlash& update_area);

    // The start-up policy of every board (app/start.hpp) on this board's defaults, for
    // the image in `running`.
    [[nodiscard]] bool configure();
    static constexpr std::size_t kMaxPacketBytes = codec::kMaxCommandFrameBytes + codec::kRbnOverheadBytes;
    // The bytes the modem hands over for one command frame to our robot (next sequence).
    std::size_t make_packet(const codec::RobotCommand& command, std::span<std::uint8_t> packet);
    // Queues one command frame for our robot.
    void send(const codec::RobotCommand& command);
    static constexpr std::size_t kMaxFramePacketBytes = codec::kMaxFlashDataFrameBytes + codec::kRbnOverheadBytes;
    // The bytes the modem hands over for any frame (a bench, parameter or flash frame).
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
    SimReset reset;
    SimImageArea own_update_area{kUpdateAreaBlocks, 1, 1, 0x51u};
    fw::Robot robot;
    fw::RobotConfig config{};
    fw::ParamBoot boot = fw::ParamBoot::Defaults;
    fw::StartReport start{};
    fw::RunningImage running{static_cast<std::uint8_t>(codec::BoardId::Sh2aSim), codec::make_version(1, 0, 0)};
    std::uint16_t sequence = 0;
};

}  // namespace rd::sim
