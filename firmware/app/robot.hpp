#pragma once
// The robot: every module, wired together and stepped on the 1 kHz tick.
// Modules never see each other; this is the only place that passes one module's
// status to another (link -> motion/dribbler/kicker, ballsense -> kicker, all ->
// telemetry), and the only place that applies the link failsafe.
#include <cstdint>

#include "app/robot_config.hpp"
#include "app/scheduler.hpp"
#include "ballsense/ball_sense.hpp"
#include "dribbler/dribbler.hpp"
#include "kicker/kicker.hpp"
#include "link/link.hpp"
#include "motion/motion_controller.hpp"
#include "rd/codec/telemetry_frame.hpp"

namespace rd::fw {

struct RobotHal {
    hal::WheelMotors& wheels;
    hal::DribblerMotor& dribbler;
    hal::IrPairs& ir;
    hal::AnalogInputs& analog;
    hal::Booster& booster;
    hal::Solenoids& solenoids;
    hal::Uart& uart;
};

enum class RobotTask : std::uint8_t { Link = 0, BallSense, Kicker, Motion, Dribbler, Telemetry, Count };
inline constexpr std::size_t kRobotTaskCount = static_cast<std::size_t>(RobotTask::Count);

class Robot {
   public:
    explicit Robot(const RobotHal& hal);

    // Configures every module; false (robot stays inert) if any refuses its config.
    [[nodiscard]] bool configure(const RobotConfig& config, hal::Micros now_us);
    // Faults known at start-up (watchdog reset, parameter store), carried in telemetry.
    void set_boot_faults(std::uint16_t faults) { boot_faults_ = faults; }
    // Runs every due module. True when no module had missed its slot (feed the watchdog).
    [[nodiscard]] bool tick(hal::Micros now_us);

    [[nodiscard]] codec::Telemetry telemetry() const;
    [[nodiscard]] std::uint16_t faults() const;

    [[nodiscard]] const Link& link() const { return link_; }
    [[nodiscard]] const MotionController& motion() const { return motion_; }
    [[nodiscard]] const Dribbler& dribbler() const { return dribbler_; }
    [[nodiscard]] const BallSense& ball_sense() const { return ball_sense_; }
    [[nodiscard]] const Kicker& kicker() const { return kicker_; }

   private:
    void run_link(hal::Micros now_us);

    hal::AnalogInputs& analog_;
    Link link_;
    MotionController motion_;
    Dribbler dribbler_;
    BallSense ball_sense_;
    Kicker kicker_;
    Scheduler<kRobotTaskCount> scheduler_{};
    RobotConfig config_{};
    bool configured_ = false;
    bool telemetry_deferred_ = false;
    float battery_V_ = 0.0f;
    std::uint16_t boot_faults_ = 0;
};

}  // namespace rd::fw
