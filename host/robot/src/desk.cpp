#include "rd/robot/desk.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/wire_types.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::robot {
namespace {

using simboard::Nanos;
using Clock = std::chrono::steady_clock;

constexpr Nanos kBallReturnNs = 1'000'000'000;
constexpr float kKickReportMinPulse_s = 1e-3f;  // shorter ones without a ball: safety discharge

std::string fault_names(std::uint16_t faults) {
    if (faults == 0) return "none";
    std::string s;
    for (unsigned bit = 0; bit < static_cast<unsigned>(codec::RobotFault::Count); ++bit)
        if (faults & (1u << bit))
            s += (s.empty() ? "" : ", ") + std::string(codec::to_string(static_cast<codec::RobotFault>(bit)));
    return s;
}

std::string three_digits(unsigned v) {
    char text[8];
    std::snprintf(text, sizeof text, "%03u", v);
    return text;
}

constexpr std::uint32_t kDark = 0x10000;  // a faults value no robot reports: the robot is off

const char* dark_reason(const simboard::SimRobot& r) {
    if (r.off_after_power_cut()) return "power cut";
    if (r.boot().boot == fw::BootAction::NoImage) return "no bootable image";
    if (r.boot().boot == fw::BootAction::FlashError) return "the bootloader's flash failed";
    return "power cut";
}

// One robot as the desk follows it.
struct Watched {
    simboard::SimRobot* robot;
    std::uint32_t faults = 0xFFFF;  // none reported yet; kDark while off
    Nanos ball_back_ns = 0;
    std::uint32_t dry_pulses = 0;
    std::uint32_t kicks = 0;
    std::uint32_t restarts = 0;
};

simboard::AirParams air_of(const DeskOptions& o) {
    simboard::AirParams a{};
    a.loss_probability = static_cast<float>(o.loss);
    a.byte_error_probability = static_cast<float>(o.byte_error);
    a.seed = o.seed;
    return a;
}

class Desk {
   public:
    Desk(const DeskOptions& o, HostPort& port, std::FILE* out)
        : o_(o),
          port_(port),
          out_(out),
          world_(o),
          fleet_(world_.fleet()),
          modem_(&world_.host_modem()),
          dte_(&world_.host_port()) {
        for (simboard::SimRobot* r : world_.robots()) watched_.push_back({r});
        pending_in_.reserve(4096);
        pending_out_.reserve(4096);
    }

    int run(const std::atomic<bool>& stop) {
        fleet_.power_on();
        introduce();
        const auto wall_start = Clock::now();
        auto paced_from = wall_start;
        Nanos paced_model = 0;
        const auto duration_ns = static_cast<Nanos>(o_.duration_s * 1e9);
        const auto status_ns = static_cast<Nanos>(o_.status_every_s * 1e9);
        while (!stop.load(std::memory_order_relaxed) && (duration_ns == 0 || fleet_.now() < duration_ns)) {
            if (o_.speed > 0.0) {
                const auto due = paced_from + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                                  static_cast<double>(fleet_.now() - paced_model) / o_.speed));
                const auto now = Clock::now();
                if (now < due) {
                    std::this_thread::sleep_until(due);
                } else if (now - due > std::chrono::milliseconds(200)) {
                    ++behind_;  // the machine cannot keep up: carry on from here
                    paced_from = now;
                    paced_model = fleet_.now();
                }
            }
            from_host();
            fleet_.step_ms(1);
            to_host();
            report(status_ns);
        }
        finish(std::chrono::duration<double>(Clock::now() - wall_start).count());
        return 0;
    }

   private:
    void say(const char* format, auto... args) {
        if (o_.quiet) return;
        std::fprintf(out_, format, args...);
        std::fflush(out_);
    }
    double seconds() const { return static_cast<double>(fleet_.now()) * 1e-9; }

    void introduce() {
        say("rd robot: %zu robot%s, team %d, %s at %u baud, %s%s\n", watched_.size(), watched_.size() == 1 ? "" : "s",
            o_.team, o_.cable ? "a cable to its UART" : ("host modem " + three_digits(o_.host_address)).c_str(),
            o_.baud,
            o_.speed == 0.0   ? "as fast as possible"
            : o_.speed == 1.0 ? "real time"
                              : "scaled time",
            o_.duration_s > 0.0 ? "" : " (Ctrl-C stops)");
        for (auto& w : watched_) {
            const auto& r = *w.robot;
            const auto& boot = r.boot();
            const std::string flash = r.flash().path().empty() ? "in RAM" : r.flash().path();
            say("  robot %d: modem %03u, flash %s (%s), parameters %s%s%s\n", r.config().robot_id,
                r.config().modem.address, flash.c_str(), simboard::to_string(boot.flash), fw::to_string(boot.params),
                boot.configured ? "" : ", REFUSED: the robot is inert",
                r.flash().problem().empty() ? "" : (", " + r.flash().problem()).c_str());
            char version[12];
            if (r.powered()) {
                say("  robot %d: runs image %s for board %s (bootloader: %s)\n", r.config().robot_id,
                    codec::format_version(boot.image.version, version), codec::board_name(boot.image.board),
                    fw::to_string(boot.boot));
            } else {
                say("  robot %d: off (%s)\n", r.config().robot_id, dark_reason(r));
            }
            if (boot.config.link.robot_id != r.config().robot_id || boot.config.link.team_id != r.config().team_id)
                say("  robot %d: its stored parameters make it team %u, robot %u\n", r.config().robot_id,
                    boot.config.link.team_id, boot.config.link.robot_id);
            for (const auto& f : o_.faults)
                if (!f.robot || *f.robot == r.config().robot_id)
                    say("  robot %d: fault %s\n", r.config().robot_id, simboard::fault_name(f.kind));
            if (o_.ball_in_mouth) w.robot->place_ball(simboard::ball_in_mouth());
        }
    }

    void from_host() {
        std::array<std::uint8_t, 1024> buf{};
        if (pending_in_.empty()) {
            const std::size_t n = port_.read(buf);
            pending_in_.assign(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
        }
        if (pending_in_.empty()) return;
        const std::size_t taken = dte_->dte_write(pending_in_, fleet_.now());
        pending_in_.erase(pending_in_.begin(), pending_in_.begin() + static_cast<std::ptrdiff_t>(taken));
    }

    void to_host() {
        if (port_.take_attached()) pending_out_.clear();
        if (pending_out_.empty()) {
            std::array<std::uint8_t, 1024> buf{};
            const std::size_t n = dte_->dte_read(buf, fleet_.now());
            pending_out_.assign(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
        }
        if (pending_out_.empty()) return;
        const std::size_t sent = port_.write(pending_out_);
        pending_out_.erase(pending_out_.begin(), pending_out_.begin() + static_cast<std::ptrdiff_t>(sent));
    }

    void report(Nanos status_ns) {
        for (auto& w : watched_) {
            simboard::SimRobot& r = *w.robot;
            const int id = r.config().robot_id;
            for (const auto& k : r.kicks()) {
                if (!k.ball && k.pulse_s < kKickReportMinPulse_s) {
                    ++w.dry_pulses;
                    continue;
                }
                ++w.kicks;
                const char* kind = k.solenoid == hal::Solenoid::Chip ? "chip" : "straight";
                if (k.ball) {
                    say("t=%.3f robot %d: %s kick, ball away at %.2f m/s (pulse %.2f ms, %.1f V -> %.1f V)\n",
                        seconds(), id, kind, k.speed_mps, k.pulse_s * 1e3, k.before_V, k.after_V);
                    if (o_.ball_in_mouth) w.ball_back_ns = fleet_.now() + kBallReturnNs;
                } else {
                    say("t=%.3f robot %d: %s kick without a ball (pulse %.2f ms, %.1f V -> %.1f V)\n", seconds(), id,
                        kind, k.pulse_s * 1e3, k.before_V, k.after_V);
                }
            }
            r.clear_kicks();
            if (w.ball_back_ns != 0 && fleet_.now() >= w.ball_back_ns) {
                w.ball_back_ns = 0;
                r.place_ball(simboard::ball_in_mouth());
            }
            if (r.restarts() != w.restarts) {
                w.restarts = r.restarts();
                say("t=%.3f robot %d: restarted by its firmware (an update)\n", seconds(), id);
                if (r.powered()) {
                    char version[12];
                    say("t=%.3f robot %d: running %s (bootloader: %s)\n", seconds(), id,
                        codec::format_version(r.boot().image.version, version), fw::to_string(r.boot().boot));
                }
            }
            if (!r.powered()) {
                if (w.faults != kDark) say("t=%.3f robot %d: off (%s)\n", seconds(), id, dark_reason(r));
                w.faults = kDark;
                continue;
            }
            if (w.faults == kDark) {
                char version[12];
                say("t=%.3f robot %d: on, running %s (bootloader: %s)\n", seconds(), id,
                    codec::format_version(r.boot().image.version, version), fw::to_string(r.boot().boot));
                w.faults = 0xFFFF;
            }
            const std::uint16_t faults = r.firmware().faults();
            if (faults != w.faults) {
                say("t=%.3f robot %d: faults %s\n", seconds(), id, fault_names(faults).c_str());
                w.faults = faults;
            }
            if (status_ns != 0 && fleet_.now() % status_ns == 0) status(r);
        }
    }

    void status(const simboard::SimRobot& r) {
        if (!r.powered()) return;
        const auto v = r.body_velocity();
        const auto& link = r.firmware().link().status();
        say("t=%.3f robot %d: v %.2f %.2f m/s %.2f rad/s, capacitor %.0f V %s, battery %.1f V, link %.2f, commands %u, "
            "telemetry %u\n",
            seconds(), r.config().robot_id, v.vx_mps, v.vy_mps, v.omega_radps, r.kicker().capacitor_V(),
            codec::to_string(fw::to_wire(r.firmware().kicker().status().state)), r.battery().voltage(), link.quality,
            link.counters.accepted, link.counters.telemetry_sent);
    }

    void finish(double wall_s) {
        say("rd robot: stopped after %.3f s of model time in %.3f s%s\n", seconds(), wall_s,
            behind_ > 0 ? " (fell behind real time at times)" : "");
        for (const auto& w : watched_) {
            const auto& r = *w.robot;
            if (!r.powered()) {
                say("  robot %d: off (%s)\n", r.config().robot_id, dark_reason(r));
                continue;
            }
            const auto& c = r.firmware().link().status().counters;
            say("  robot %d: %u commands accepted, %u bad CRC, %u telemetry sent, %u kicks, %u discharge pulses, "
                "%u watchdog resets\n",
                r.config().robot_id, c.accepted, c.bad_crc, c.telemetry_sent, w.kicks, w.dry_pulses,
                r.watchdog_resets());
            if (!r.flash().problem().empty())
                say("  robot %d: flash: %s\n", r.config().robot_id, r.flash().problem().c_str());
        }
        if (o_.cable) return;  // no host modem
        const auto& m = modem_->stats();
        say("  host modem: %u sends (P1), %u P0, %u N1, %u N3, %u N0, %u ignored while busy, %u packets delivered\n",
            m.commands, m.done, m.no_answer, m.buffer_full, m.command_errors, m.ignored_busy, m.delivered);
    }

    const DeskOptions& o_;
    HostPort& port_;
    std::FILE* out_;
    DeskWorld world_;
    simboard::SimFleet& fleet_;
    simboard::FutabaModemModel* modem_ = nullptr;
    simboard::DtePort* dte_ = nullptr;  // the host modem, or the robot's cable
    std::vector<Watched> watched_;
    std::vector<std::uint8_t> pending_in_;
    std::vector<std::uint8_t> pending_out_;
    std::uint32_t behind_ = 0;
};

}  // namespace

DeskWorld::DeskWorld(const DeskOptions& o) : fleet_(air_of(o)) {
    simboard::ModemParams host{};
    host.address = o.host_address;
    host.baud = o.baud;
    host.retransmissions = static_cast<std::uint8_t>(o.retransmissions);
    modem_ = &fleet_.add_host_modem(host);
    for (const int id : o.ids) {
        simboard::SimRobotConfig c{};
        c.team_id = static_cast<std::uint8_t>(o.team);
        c.robot_id = static_cast<std::uint8_t>(id);
        c.modem.address = static_cast<std::uint16_t>(o.address_base + id);
        c.modem.baud = o.baud;
        c.modem.retransmissions = host.retransmissions;
        c.host_address = o.host_address;
        c.seed = o.seed * 1000u + static_cast<unsigned>(id);
        c.drive.floor_friction = static_cast<float>(o.floor_friction);
        c.battery.open_circuit_V = static_cast<float>(o.battery_V);
        c.cable = o.cable;
        if (!o.flash_dir.empty()) {
            c.flash_path = flash_path(o.flash_dir, o.team, id);
            c.image_path = image_path(o.flash_dir, o.team, id);
        }
        robots_.push_back(&fleet_.add_robot(c));
    }
    for (const auto& f : o.faults) {
        simboard::apply_fault(f, fleet_.air());
        for (simboard::SimRobot* r : robots_) (void)simboard::apply_fault(f, *r);
    }
    port_ = o.cable && robots_.size() == 1 ? &robots_.front()->cable_end() : static_cast<simboard::DtePort*>(modem_);
}

simboard::SimRobot* DeskWorld::robot(int id) const {
    for (simboard::SimRobot* r : robots_)
        if (r->config().robot_id == id) return r;
    return nullptr;
}

std::string image_path(const std::string& dir, int team, int id) {
    return (std::filesystem::path(dir) / ("team" + std::to_string(team) + "-robot" + std::to_string(id) + ".image"))
        .string();
}

std::string flash_path(const std::string& dir, int team, int id) {
    return (std::filesystem::path(dir) / ("team" + std::to_string(team) + "-robot" + std::to_string(id) + ".flash"))
        .string();
}

int run_desk(const DeskOptions& options, HostPort& port, const std::atomic<bool>& stop, std::FILE* out) {
    Desk desk(options, port, out);
    return desk.run(stop);
}

}  // namespace rd::robot
