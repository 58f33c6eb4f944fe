#pragma once
// The robot: every module, wired together and stepped on the 1 kHz tick.
// Modules never see each other; this is the only place that passes one module's
// status to another (link -> motion/dribbler/kicker, ballsense -> kicker, all ->
// telemetry), and the only place that applies the failsafe rule (link/failsafe.hpp).
//
// Bench and parameter requests from the host (link/host_requests.hpp) are acted on here:
//   - BenchKick fires one kick through the kicker's own rules (bench_kick_*): by speed
//     through the robot's calibration, or by pulse width clamped to the pulse bounds.
//   - BenchDribble runs the roller at the given speed (clamped to the dribbler's
//     limit) for the given duration, at most kMaxBenchDribble_ms, then stops it. A
//     command frame asking for a non-zero dribbler speed ends it (the command wins);
//     a command with the dribbler at zero leaves it running (the failsafe stops it).
//   - ParamRead / ParamWrite go through the parameter table (params/param_table.hpp)
//     and are answered with a ParamValue frame. A write is checked against the table,
//     then the configuration with the new value is handed to the owning module's
//     reconfigure(); if the module refuses, the old value stays (OutOfRange).
//   - BenchWheel turns one wheel on its own (the others held at zero) for the given
//     duration, at most kMaxBenchDribble_ms; a command frame with a non-zero velocity
//     ends it, and like every wheel motion it obeys the failsafe rule.
//   - Flash frames go to the image updater (boot/image_updater.hpp), which writes a new
//     image into the inactive image area; FlashQuery is answered with its status, and a
//     committed image's FlashRestart restarts the robot (hal::SystemReset) into its
//     bootloader. A FlashBegin is refused while command frames drive the robot.
// Persisted parameters are stored by the ParamKeeper (params/param_keeper.hpp), stepped
// here on its own task, in ticks that neither decoded a frame nor sent telemetry.
#include <cstdint>

#include "app/scheduler.hpp"
#include "ballsense/ball_sense.hpp"
#include "boot/image_updater.hpp"
#include "config/robot_config.hpp"
#include "dribbler/dribbler.hpp"
#include "kicker/kicker.hpp"
#include "link/link.hpp"
#include "motion/motion_controller.hpp"
#include "params/param_keeper.hpp"
#include "params/param_table.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/hal/image_flash.hpp"
#include "rd/hal/system_reset.hpp"

namespace rd::fw {

struct RobotHal {
    hal::WheelMotors& wheels;
    hal::DribblerMotor& dribbler;
    hal::IrPairs& ir;
    hal::AnalogInputs& analog;
    hal::Booster& booster;
    hal::Solenoids& solenoids;
    hal::Uart& uart;
    hal::ParamFlash& param_flash;
    hal::ImageFlash& image_flash;  // the inactive image area, where updates are written
    hal::SystemReset& reset;
};

enum class RobotTask : std::uint8_t { Link = 0, BallSense, Kicker, Motion, Dribbler, Telemetry, Params, Update, Count };
inline constexpr std::size_t kRobotTaskCount = static_cast<std::size_t>(RobotTask::Count);
inline constexpr std::uint32_t kMaxBenchDribble_ms = 10000;

// The image the robot runs (from its bootloader): reported as firmware.version and
// firmware.board, and in the updater's status.
struct RunningImage {
    std::uint8_t board_id = 0;
    std::uint32_t version = 0;  // major << 16 | minor << 8 | patch
};

// The answer to a parameter read or write: its status and the value now in effect
// (0 for an unknown id).
struct ParamAnswer {
    codec::ParamStatus status = codec::ParamStatus::Ok;
    float value = 0.0f;
};

class Robot final : private FlashFrameSink {
   public:
    explicit Robot(const RobotHal& hal);

    // Start-up, before configure(): the stored parameters into `config` (unchanged
    // unless Loaded). False from configure_storage: the journal refuses the flash.
    [[nodiscard]] bool configure_storage(const ParamKeeperConfig& config) { return keeper_.configure(config); }
    [[nodiscard]] ParamBoot load_params(RobotConfig& config) { return keeper_.load(config); }
    // Configures every module; false (robot stays inert) if any refuses its config. The
    // running image (set_running_image) must be known first: updates are for its board.
    [[nodiscard]] bool configure(const RobotConfig& config, hal::Micros now_us);
    // Faults known at start-up (watchdog reset, parameter store), carried in telemetry.
    void set_boot_faults(std::uint16_t faults) { boot_faults_ = faults; }
    void set_running_image(const RunningImage& image) { image_ = image; }
    [[nodiscard]] const RunningImage& running_image() const { return image_; }
    // Runs every due module. True when no module had missed its slot (feed the watchdog).
    [[nodiscard]] bool tick(hal::Micros now_us);

    [[nodiscard]] codec::Telemetry telemetry() const;
    [[nodiscard]] std::uint16_t faults() const;

    // Parameter access by table id, as the radio's ParamRead / ParamWrite do it.
    [[nodiscard]] ParamAnswer read_param(std::uint16_t id) const;
    [[nodiscard]] ParamAnswer write_param(std::uint16_t id, float value);
    // The configuration in effect, with every applied parameter write.
    [[nodiscard]] const RobotConfig& config() const { return config_; }
    // Persisted parameters: a counter of applied writes that changed one; the keeper
    // stores the block until it has caught up with it.
    [[nodiscard]] std::uint32_t persisted_changes() const { return persisted_changes_; }
    [[nodiscard]] bool params_dirty() const { return persisted_changes_ != keeper_.status().stored_generation; }
    [[nodiscard]] const ParamKeeper& param_keeper() const { return keeper_; }
    [[nodiscard]] bool bench_dribbling() const { return bench_dribble_; }
    [[nodiscard]] bool bench_wheel_testing() const { return bench_wheel_; }
    [[nodiscard]] const ImageUpdater& updater() const { return updater_; }

    [[nodiscard]] const Link& link() const { return link_; }
    [[nodiscard]] const MotionController& motion() const { return motion_; }
    [[nodiscard]] const Dribbler& dribbler() const { return dribbler_; }
    [[nodiscard]] const BallSense& ball_sense() const { return ball_sense_; }
    [[nodiscard]] const Kicker& kicker() const { return kicker_; }

   private:
    void run_link(hal::Micros now_us);
    void handle(const HostRequest& request, hal::Micros now_us);
    void start_bench_dribble(const codec::BenchDribble& dribble, hal::Micros now_us);
    void stop_bench_dribble();
    void start_bench_wheel(const codec::BenchWheel& wheel, hal::Micros now_us);
    void on_flash_begin(const codec::FlashBegin& frame) override;
    void on_flash_data(const codec::FlashData& frame) override;
    void on_flash_control(const codec::FlashControl& frame) override;
    // Hands config_ (with one field just written) to the module that owns the field.
    [[nodiscard]] bool reconfigure(ParamModule module);
    [[nodiscard]] ParamReadings readings() const;

    // The robot's own state first, the modules after it: every tick reads it, and
    // the SH2A reaches the start of an object with the shortest instructions.
    hal::AnalogInputs& analog_;
    hal::SystemReset& reset_;
    Scheduler<kRobotTaskCount> scheduler_{};
    bool configured_ = false;
    bool telemetry_deferred_ = false;
    bool bench_dribble_ = false;
    bool bench_wheel_ = false;
    float battery_V_ = 0.0f;
    std::uint16_t boot_faults_ = 0;
    RunningImage image_{};
    hal::Micros now_us_ = 0;  // of the last configure or tick
    std::uint32_t ticks_ = 0;
    std::uint32_t persisted_changes_ = 0;
    hal::Micros bench_dribble_until_us_ = 0;
    hal::Micros bench_wheel_until_us_ = 0;
    Link link_;
    MotionController motion_;
    Dribbler dribbler_;
    BallSense ball_sense_;
    Kicker kicker_;
    ParamKeeper keeper_;
    ImageUpdater updater_;
    RobotConfig config_{};
};

}  // namespace rd::fw
