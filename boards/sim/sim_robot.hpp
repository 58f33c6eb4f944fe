#pragma once
// One robot on the desk: the physical model of the hardware (drive, dribbler, kicker,
// IR, battery, modem, parameter flash) behind the sim board's hal/ implementations,
// and the same firmware as gen5 and sh2a-sim on top, ticked at its 1 kHz.
//
// Each tick (1 ms of model time, ending at `now`): the hardware advances with the
// outputs the firmware set in the tick before (duties, booster, pulses), then the
// firmware runs its tick (run_one_tick), as on a board whose timer interrupt starts it.
//
// Two ways to move the body:
//   - stand-alone, tick(now): the model integrates the body itself on a flat floor;
//   - coupled, tick(now, body): a physics engine owns the body. It hands in the body's
//     actual velocity (robot frame) at the start of the tick and applies drive_forces()
//     (robot frame, constant over the tick) to a body of drive_params().mass_kg and
//     yaw_inertia_kgm2; the model returns the wheels' pushes for that velocity.
// The ball is wherever place_ball() last put it, in the robot frame; kicks() lists the
// solenoid pulses that ended (with the ball's launch, if it was at the kick bar).
//
// Nothing here allocates after construction.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "analog_model.hpp"
#include "app/main_loop.hpp"
#include "app/robot.hpp"
#include "app/start.hpp"
#include "boot/boot_loader.hpp"
#include "dribbler_model.hpp"
#include "drive_model.hpp"
#include "file_param_flash.hpp"
#include "floor_body.hpp"
#include "ir_model.hpp"
#include "kicker_model.hpp"
#include "modem_model.hpp"
#include "sim_hal.hpp"
#include "sim_image_flash.hpp"

namespace rd::simboard {

inline constexpr Nanos kTickNs = 1'000'000;

// What a new robot on the desk runs: the image "installed at the factory" when its
// running area holds none (board sim; the code stays native, the payload is only stored).
inline constexpr std::uint32_t kFactoryImageVersion = codec::make_version(1, 0, 0);
inline constexpr std::uint32_t kFactoryImageBytes = 4096;
// After a power cut the robot is off for this long, then starts again.
inline constexpr Nanos kPowerOffNs = 200'000'000;

struct SimRobotConfig {
    std::uint8_t team_id = 0;
    std::uint8_t robot_id = 0;
    ModemParams modem{};             // this robot's modem (address, baud, retransmissions)
    std::uint16_t host_address = 0;  // where telemetry goes
    std::string flash_path;          // empty: parameters in RAM only
    std::string image_path;          // the image areas' files: path + ".running", ".update"; empty: RAM
    std::uint64_t seed = 1;
    DriveParams drive{};
    DribblerParams dribbler{};
    KickerParams kicker{};
    IrParams ir{};
    BatteryParams battery{};
    Nanos watchdog_timeout_ns = 100'000'000;  // ASSUMED: gen5's watchdog period is not set yet
    bool cable = false;                       // the UART is wired to the host (cable_end()), not to the modem
};

struct BootReport {
    fw::ParamBoot params = fw::ParamBoot::Defaults;
    FlashFile flash = FlashFile::InRam;
    FlashFile image_files = FlashFile::InRam;       // the worse of the two image areas' files
    fw::BootAction boot = fw::BootAction::NoImage;  // the bootloader's decision
    codec::ImageHeader image{};                     // what runs
    bool configured = false;   // false: no image, or the firmware refused every configuration (inert)
    std::uint16_t faults = 0;  // RobotFault bits known at start-up
    fw::RobotConfig config{};  // in effect
};

class SimRobot {
   public:
    explicit SimRobot(const SimRobotConfig& config);
    SimRobot(const SimRobot&) = delete;
    SimRobot& operator=(const SimRobot&) = delete;

    // Power on (or reset) at model time `now`: the bootloader runs (installing a committed
    // update), then the firmware starts as on gen5, loading its parameters from the flash.
    const BootReport& power_on(Nanos now);
    // A power cut during the n-th erase or program of the image areas from now on (the
    // range it hits is left undefined); the robot is off for kPowerOffNs, then starts.
    void cut_power_at_flash_operation(std::uint32_t n) { power_cut_.countdown = n; }
    void tick(Nanos now);
    void tick(Nanos now, const BodyVelocity& body);

    void place_ball(const BallPlacement& ball) { ball_ = ball; }
    // Stand-alone: where the body is; the floor body is reset there at rest.
    void place(const Pose& pose) { floor_.place(pose); }

    // Faults (boards/sim/faults.hpp names them).
    void set_emitter_dead(std::size_t pair, bool dead) { ir_.set_emitter_dead(pair, dead); }
    void set_booster_dead(bool dead) { kicker_.set_booster_dead(dead); }
    void set_wheel_jammed(std::size_t wheel, bool jammed) { drive_.set_jammed(wheel, jammed); }
    void set_booster_ambient_C(float celsius) { kicker_.set_ambient_C(celsius); }
    void set_battery_V(float volts) { battery_.set_open_circuit_V(volts); }
    void set_ambient_light(float counts) { ir_.set_ambient_counts(counts); }

    // Outputs.
    [[nodiscard]] BodyVelocity body_velocity() const {
        return coupled_ ? drive_.body_after(coupled_body_) : floor_.velocity();
    }
    [[nodiscard]] const Pose& pose() const { return floor_.pose(); }
    [[nodiscard]] const DriveForces& drive_forces() const { return drive_.forces(); }
    [[nodiscard]] const DriveParams& drive_params() const { return drive_.params(); }
    [[nodiscard]] const DribblerOutput& dribbler() const { return dribbler_.output(); }
    [[nodiscard]] std::span<const KickEvent> kicks() const {
        return std::span<const KickEvent>(kicks_).first(kick_count_);
    }
    void clear_kicks() { kick_count_ = 0; }
    [[nodiscard]] std::uint32_t kicks_dropped() const { return kicks_dropped_; }
    [[nodiscard]] const BallPlacement& ball() const { return ball_; }

    [[nodiscard]] const DriveModel& drive() const { return drive_; }
    [[nodiscard]] const DribblerModel& dribbler_model() const { return dribbler_; }
    [[nodiscard]] const KickerModel& kicker() const { return kicker_; }
    [[nodiscard]] const IrModel& ir() const { return ir_; }
    [[nodiscard]] const Battery& battery() const { return battery_; }
    [[nodiscard]] FutabaModemModel& modem() { return modem_; }
    // The host's end of the cable to the UART (config.cable).
    [[nodiscard]] DtePort& cable_end() { return cable_.end_b(); }
    [[nodiscard]] const FileParamFlash& flash() const { return flash_; }
    [[nodiscard]] const SimImageFlash& running_area() const { return running_area_; }
    [[nodiscard]] const SimImageFlash& update_area() const { return update_area_; }
    [[nodiscard]] std::uint32_t flash_operations() const { return power_cut_.operations; }
    [[nodiscard]] bool powered() const { return robot_.has_value(); }
    // Off since a power cut, until kPowerOffNs have passed.
    [[nodiscard]] bool off_after_power_cut() const { return power_back_ns_ != 0; }
    [[nodiscard]] const fw::Robot& firmware() const { return *robot_; }
    [[nodiscard]] const BootReport& boot() const { return boot_; }
    [[nodiscard]] std::uint32_t watchdog_resets() const { return watchdog_resets_; }
    [[nodiscard]] std::uint32_t restarts() const { return restarts_; }  // asked by the firmware (updates)
    [[nodiscard]] std::uint32_t power_cuts() const { return power_cuts_; }
    [[nodiscard]] const SimRobotConfig& config() const { return config_; }
    // Whether the ball touches the kick bar and the roller (the mouth's inner zone).
    [[nodiscard]] bool ball_at_kick_bar() const;

   private:
    void advance_hardware(Nanos now, const BodyVelocity& body);
    void run_firmware(Nanos now);
    void start_firmware(Nanos now, bool by_watchdog);
    void provision_factory_image();
    [[nodiscard]] fw::RobotConfig board_defaults() const;

    SimRobotConfig config_;
    BoardTime time_{};
    Rng rng_;
    DriveModel drive_;
    FloorBody floor_{};
    DribblerModel dribbler_;
    KickerModel kicker_;
    IrModel ir_;
    Battery battery_;
    FutabaModemModel modem_;
    FileParamFlash flash_;
    SimImageFlash running_area_;
    SimImageFlash update_area_;
    boards::FlashPowerCut power_cut_{};
    SimReset reset_hal_{};
    SimWheels wheels_hal_{drive_};
    SimDribblerMotor dribbler_hal_{dribbler_};
    SimIrPairs ir_hal_{ir_, rng_};
    SimAnalog analog_hal_{battery_, kicker_, rng_};
    SimKickerIo kicker_hal_{kicker_, time_};
    SerialCable cable_;
    SimUart uart_hal_;
    SimClock clock_hal_{time_};
    SimWatchdog watchdog_hal_{time_};
    std::optional<fw::Robot> robot_;
    BootReport boot_{};
    BallPlacement ball_{};
    bool coupled_ = false;
    BodyVelocity coupled_body_{};
    std::array<KickEvent, 16> kicks_{};
    std::size_t kick_count_ = 0;
    std::uint32_t kicks_dropped_ = 0;
    std::uint32_t watchdog_resets_ = 0;
    std::uint32_t restarts_ = 0;
    std::uint32_t power_cuts_ = 0;
    Nanos power_back_ns_ = 0;  // off after a power cut until then
    bool powered_ = false;
};

}  // namespace rd::simboard
