#include "sim_robot.hpp"

#include <cmath>
#include <vector>

#include "rd/codec/crc32.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::simboard {
namespace {

using codec::fault_bit;
using codec::RobotFault;

// ASSUMED: the kick bar and the roller reach a ball whose centre is at most 5 mm further
// out than where it rests when held, and within 30 mm of the middle.
constexpr float kKickReach_m = 0.005f;
constexpr float kKickHalfWidth_m = 0.030f;

std::string area_path(const std::string& image_path, const char* suffix) {
    return image_path.empty() ? std::string() : image_path + suffix;
}

// The bootloader on the model takes no model time: the flash's polls end at once.
class NoWait final : public fw::FlashIdle {
   public:
    void wait() override {}
};

}  // namespace

SimRobot::SimRobot(const SimRobotConfig& config)
    : config_(config),
      rng_(config.seed),
      drive_(config.drive, static_cast<float>(kTickNs) * 1e-9f),
      dribbler_(config.dribbler),
      kicker_(config.kicker),
      ir_(config.ir),
      battery_(config.battery),
      modem_(config.modem),
      flash_(config.flash_path, static_cast<std::uint32_t>(config.seed * 2654435761u)),
      running_area_(kRunningAreaBlocks, area_path(config.image_path, ".running"),
                    static_cast<std::uint32_t>(config.seed * 40503u + 1)),
      update_area_(kUpdateAreaBlocks, area_path(config.image_path, ".update"),
                   static_cast<std::uint32_t>(config.seed * 69069u + 3)),
      cable_(config.modem.baud, config.modem.port_buffer_bytes),
      uart_hal_(config.cable ? cable_.end_a() : static_cast<DtePort&>(modem_), time_) {
    running_area_.share_power_cut(power_cut_);
    update_area_.share_power_cut(power_cut_);
}

fw::RobotConfig SimRobot::board_defaults() const {
    fw::RobotConfig c{};
    c.link.team_id = config_.team_id;
    c.link.robot_id = config_.robot_id;
    c.link.host_address = config_.host_address;
    c.link.modem.baud_rate = config_.modem.baud;
    c.link.modem.own_address = config_.modem.address;
    return c;
}

const BootReport& SimRobot::power_on(Nanos now) {
    if (!powered_) {
        boot_.flash = flash_.open();
        const FlashFile running = running_area_.open();
        const FlashFile update = update_area_.open();
        boot_.image_files = running == FlashFile::Unreadable || update == FlashFile::Unreadable ? FlashFile::Unreadable
                            : running == FlashFile::Loaded                                      ? FlashFile::Loaded
                            : running == FlashFile::Created                                     ? FlashFile::Created
                                                                                                : FlashFile::InRam;
        provision_factory_image();
    }
    powered_ = true;
    start_firmware(now, false);
    return boot_;
}

void SimRobot::provision_factory_image() {
    fw::SlotImage present;
    if (fw::read_slot_header(running_area_, static_cast<std::uint8_t>(codec::BoardId::Sim), present) ==
            hal::FlashStatus::Ok &&
        present.present) {
        return;
    }
    // The factory's programming is not the robot's: no power cut falls in it, and it is not counted.
    const boards::FlashPowerCut armed = power_cut_;
    power_cut_ = {};
    std::vector<std::uint8_t> bytes(codec::kImageHeaderBytes + kFactoryImageBytes);
    for (std::uint32_t i = 0; i < kFactoryImageBytes; ++i)
        bytes[codec::kImageHeaderBytes + i] = static_cast<std::uint8_t>(i * 31u + 7u);
    const codec::ImageHeader header{static_cast<std::uint8_t>(codec::BoardId::Sim), kFactoryImageVersion,
                                    kFactoryImageBytes,
                                    codec::crc32(std::span(bytes).subspan(codec::kImageHeaderBytes)), 0};
    (void)codec::encode_image_header(header, bytes);
    const fw::SlotLayout layout = fw::layout_of(running_area_);
    bytes.resize(layout.image_span(kFactoryImageBytes), 0xFF);
    // As the factory's programmer does it: erase, then program, each to its end.
    const auto settle = [this] {
        while (running_area_.poll() == hal::FlashStatus::Busy) {}
    };
    for (std::uint32_t at = 0; at < bytes.size();) {
        const hal::FlashBlock block = running_area_.block_at(at);
        (void)running_area_.start_erase(block.offset);
        settle();
        at += block.bytes;
    }
    for (std::uint32_t at = 0; at < bytes.size(); at += layout.unit) {
        (void)running_area_.start_program(at, std::span<const std::uint8_t>(bytes).subspan(at, layout.unit));
        settle();
    }
    power_cut_ = armed;
}

// The bootloader as on gen5 (firmware/boot), then the start-up policy every board
// follows (firmware/app/start.hpp) on this board's defaults.
void SimRobot::start_firmware(Nanos now, bool by_watchdog) {
    time_.now_ns = now;
    time_.boot_ns = now;
    wheels_hal_.stop();
    dribbler_hal_.stop();
    kicker_.set_charge_enable(false);
    watchdog_hal_.restarted(by_watchdog, now);
    reset_hal_.requested = false;
    robot_.reset();
    NoWait idle;
    const fw::BootResult loaded =
        fw::run_bootloader(running_area_, update_area_, {static_cast<std::uint8_t>(codec::BoardId::Sim)}, idle);
    boot_.boot = loaded.action;
    boot_.image = loaded.image;
    if (power_cut_.tripped) {  // cut while the bootloader installed: off, and again later
        power_cut_.tripped = false;
        ++power_cuts_;
        power_back_ns_ = now + kPowerOffNs;
        boot_.configured = false;
        return;
    }
    if (loaded.action != fw::BootAction::Run && loaded.action != fw::BootAction::Installed) {
        boot_.configured = false;  // nothing to run: the robot stays dark
        return;
    }
    robot_.emplace(fw::RobotHal{wheels_hal_, dribbler_hal_, ir_hal_, analog_hal_, kicker_hal_, kicker_hal_, uart_hal_,
                                flash_, update_area_, reset_hal_});
    fw::StartInputs inputs;
    inputs.param_store_lost = boot_.flash == FlashFile::Unreadable;
    inputs.image = {loaded.image.board, loaded.image.version};
    const fw::StartReport started = fw::start_robot(*robot_, board_defaults(), inputs, clock_hal_, watchdog_hal_);
    boot_.params = started.params;
    boot_.configured = started.configured;
    boot_.faults = started.faults;
    boot_.config = started.config;
}

bool SimRobot::ball_at_kick_bar() const {
    if (!ball_.present) return false;
    const float held_x = ball_in_mouth().x_m;
    return ball_.x_m <= held_x + kKickReach_m && ball_.x_m >= held_x - kKickReach_m &&
           std::fabs(ball_.y_m) <= kKickHalfWidth_m;
}

void SimRobot::advance_hardware(Nanos now, const BodyVelocity& body) {
    const Nanos start = now - kTickNs;
    const float h = drive_.step_s();
    const float volts = battery_.voltage();
    const bool at_bar = ball_at_kick_bar();
    drive_.step(wheels_hal_.duty(), volts, body);
    dribbler_.step(dribbler_hal_.duty(), volts, at_bar, h);
    KickEvent kick{};
    if (kicker_.advance(start, kTickNs, volts, at_bar, kick)) {
        if (kick_count_ < kicks_.size()) {
            kicks_[kick_count_++] = kick;
        } else {
            ++kicks_dropped_;
        }
        if (kick.ball && !coupled_) ball_.present = false;  // stand-alone: the ball has flown
    }
    ir_.place_ball(ball_);
    battery_.load(drive_.supply_current_A() + dribbler_.supply_current_A() + kicker_.supply_current_A());
}

void SimRobot::run_firmware(Nanos now) {
    time_.now_ns = now;
    if (power_back_ns_ != 0) {
        if (now < power_back_ns_) return;
        power_back_ns_ = 0;
        running_area_.power_on();
        update_area_.power_on();
        start_firmware(now, false);
        return;
    }
    if (!robot_) return;
    (void)fw::run_one_tick(*robot_, clock_hal_, watchdog_hal_);
    if (power_cut_.tripped) {
        // The power went during a flash operation: everything stops, as on the board.
        power_cut_.tripped = false;
        ++power_cuts_;
        robot_.reset();
        wheels_hal_.stop();
        dribbler_hal_.stop();
        kicker_.set_charge_enable(false);
        power_back_ns_ = now + kPowerOffNs;
        return;
    }
    if (reset_hal_.requested) {
        ++restarts_;
        start_firmware(now, false);
        return;
    }
    if (watchdog_hal_.expired(now, config_.watchdog_timeout_ns)) {
        ++watchdog_resets_;
        start_firmware(now, true);
    }
}

void SimRobot::tick(Nanos now) {
    coupled_ = false;
    advance_hardware(now, floor_.velocity());
    floor_.integrate(drive_.forces(), drive_.params().mass_kg, drive_.params().yaw_inertia_kgm2, drive_.step_s());
    run_firmware(now);
}

void SimRobot::tick(Nanos now, const BodyVelocity& body) {
    coupled_ = true;
    coupled_body_ = body;
    advance_hardware(now, body);
    run_firmware(now);
}

}  // namespace rd::simboard
