#include "app/robot.hpp"

#include <algorithm>
#include <bit>

#include "app/wire_types.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::fw {

using codec::fault_bit;
using codec::ParamStatus;
using codec::RobotFault;

namespace {

constexpr std::uint32_t telemetry_slack_us(std::uint32_t tick_us) { return tick_us + tick_us / 2; }

std::uint32_t to_micros(float seconds) {
    return static_cast<std::uint32_t>(std::clamp(seconds, 0.0f, 4000.0f) * 1e6f + 0.5f);
}

}  // namespace

Robot::Robot(const RobotHal& hal)
    : analog_(hal.analog),
      reset_(hal.reset),
      link_(hal.uart),
      motion_(hal.wheels),
      dribbler_(hal.dribbler),
      ball_sense_(hal.ir),
      kicker_(KickerIo{hal.booster, hal.solenoids, hal.analog}),
      keeper_(hal.param_flash),
      updater_(hal.image_flash) {
    link_.set_flash_sink(this);
}

bool Robot::configure(const RobotConfig& config, hal::Micros now_us) {
    configured_ = false;
    if (config.tick_us == 0) return false;
    if (!link_.configure(config.link) || !motion_.configure(config.motion) || !dribbler_.configure(config.dribbler) ||
        !ball_sense_.configure(config.ballsense) || !kicker_.configure(config.kicker)) {
        return false;
    }
    // Without a usable image area the robot runs on and refuses updates (FlashError).
    (void)updater_.configure({image_.board_id});
    config_ = config;
    const std::uint32_t t = config.tick_us;
    const std::uint32_t half = t / 2;
    // Telemetry may be deferred by one tick (see tick()), so it gets one tick more slack.
    scheduler_.configure(
        {t, t, t, config.motion.period_us, config.dribbler.period_us, config.telemetry_period_ms * 1000u, t, t},
        {half, half, half, half, half, telemetry_slack_us(t), half, half}, t, now_us);
    telemetry_deferred_ = false;
    bench_dribble_ = false;
    bench_wheel_ = false;
    battery_V_ = analog_.read(hal::AnalogChannel::Battery_V);  // no battery-low before the first telemetry
    now_us_ = now_us;
    configured_ = true;
    return true;
}

void Robot::run_link(hal::Micros now_us) {
    link_.step(now_us);
    codec::RobotCommand command{};
    if (link_.take_command(command)) {
        const bool moves = command.vx_mps != 0.0f || command.vy_mps != 0.0f || command.omega_radps != 0.0f;
        if (moves && bench_wheel_) {  // the command wins
            bench_wheel_ = false;
            motion_.end_wheel_test();
        }
        motion_.set_target({command.vx_mps, command.vy_mps, command.omega_radps});
        if (command.dribbler_radps != 0.0f) stop_bench_dribble();  // the command wins
        if (!bench_dribble_) dribbler_.set_target(command.dribbler_radps);
        kicker_.command(kicker_command(command), now_us);
    }
    if (link_.has_request()) {  // rare: keep the common tick free of the request copy
        HostRequest request{};
        while (link_.take_request(request)) handle(request, now_us);
    }
    if (bench_dribble_ && !hal::is_before(now_us, bench_dribble_until_us_)) {
        stop_bench_dribble();
        dribbler_.set_target(0.0f);
    }
    if (bench_wheel_ && !hal::is_before(now_us, bench_wheel_until_us_)) {
        bench_wheel_ = false;
        motion_.end_wheel_test();
    }
    // The failsafe rule (link/failsafe.hpp).
    if (!link_.ok()) stop_bench_dribble();
    if (!link_.commanded()) {
        motion_.brake();  // ends a wheel test too
        bench_wheel_ = false;
        if (!bench_dribble_) dribbler_.set_target(0.0f);
        kicker_.disarm();
    }
    kicker_.set_link_ok(link_.ok());
}

void Robot::handle(const HostRequest& request, hal::Micros now_us) {
    switch (request.kind) {
        case HostRequestKind::BenchKick:
            if (request.kick.mode == codec::BenchKickMode::ByPulseWidth) {
                kicker_.bench_kick_pulse(from_wire(request.kick.kind), to_micros(request.kick.pulse_width_s));
            } else {
                kicker_.bench_kick_speed(from_wire(request.kick.kind), request.kick.speed_mps);
            }
            break;
        case HostRequestKind::BenchDribble: start_bench_dribble(request.dribble, now_us); break;
        case HostRequestKind::BenchWheel: start_bench_wheel(request.wheel, now_us); break;
        case HostRequestKind::ParamRead: {
            const ParamAnswer a = read_param(request.parameter_id);
            (void)link_.send_param_value(request, a.status, a.value, now_us);  // a drop is counted by the link
            break;
        }
        case HostRequestKind::ParamWrite: {
            // The reply goes out under the identity the request was sent to, even if
            // this write changes it.
            const ParamAnswer a = write_param(request.parameter_id, request.value);
            (void)link_.send_param_value(request, a.status, a.value, now_us);
            break;
        }
    }
}

void Robot::start_bench_dribble(const codec::BenchDribble& dribble, hal::Micros now_us) {
    const std::uint32_t duration_us = std::min(to_micros(dribble.duration_s), kMaxBenchDribble_ms * 1000u);
    if (dribble.roller_speed_radps == 0.0f || duration_us == 0) {
        stop_bench_dribble();
        dribbler_.set_target(0.0f);
        return;
    }
    bench_dribble_ = true;
    bench_dribble_until_us_ = static_cast<hal::Micros>(now_us + duration_us);
    dribbler_.set_target(dribble.roller_speed_radps);
}

void Robot::stop_bench_dribble() { bench_dribble_ = false; }

void Robot::start_bench_wheel(const codec::BenchWheel& wheel, hal::Micros now_us) {
    const std::uint32_t duration_us = std::min(to_micros(wheel.duration_s), kMaxBenchDribble_ms * 1000u);
    if (duration_us == 0 || !link_.commanded()) {
        bench_wheel_ = false;
        motion_.end_wheel_test();
        return;
    }
    bench_wheel_ = true;
    bench_wheel_until_us_ = static_cast<hal::Micros>(now_us + duration_us);
    motion_.start_wheel_test(wheel.wheel, wheel.speed_radps);
}

void Robot::on_flash_begin(const codec::FlashBegin& frame) { updater_.begin(frame, link_.commanded(), now_us_); }

void Robot::on_flash_data(const codec::FlashData& frame) { updater_.data(frame); }

void Robot::on_flash_control(const codec::FlashControl& frame) {
    if (frame.type != codec::FrameType::FlashQuery) {
        updater_.control(frame, now_us_);
        return;
    }
    const UpdaterStatus& u = updater_.status();
    codec::FlashStatus answer{};
    answer.session = u.session;
    answer.state = u.state;
    answer.fault = u.fault;
    answer.board = image_.board_id;
    answer.running_version = image_.version;
    answer.received = u.received;
    answer.staged_version = u.image.version;
    (void)link_.send_flash_status(answer, frame.sequence, now_us_);  // a drop is counted; the host asks again
}

ParamReadings Robot::readings() const {
    ParamReadings r{};
    // ticks · tick_us / 1000 without overflowing 32 bits (or needing a 64-bit divide).
    r.uptime_ms = ticks_ / 1000u * config_.tick_us + ticks_ % 1000u * config_.tick_us / 1000u;
    r.frames_accepted = link_.status().counters.accepted;
    r.frames_bad_crc = link_.status().counters.bad_crc;
    r.kicks = kicker_.status().kicks;
    r.kicks_refused = kicker_.status().refused_kicks;
    r.firmware_version = image_.version;
    r.board_id = image_.board_id;
    r.dribbler_speed_radps = dribbler_.status().speed_radps;
    return r;
}

ParamAnswer Robot::read_param(std::uint16_t id) const {
    const ParamDef* p = find_param(id);
    if (p == nullptr) return {ParamStatus::UnknownParameter, 0.0f};
    return {ParamStatus::Ok, p->get(config_, readings())};
}

ParamAnswer Robot::write_param(std::uint16_t id, float value) {
    const ParamDef* p = find_param(id);
    if (p == nullptr) return {ParamStatus::UnknownParameter, 0.0f};
    const float old_value = p->get(config_, readings());
    if (p->has(ParamFlag::ReadOnly) || p->set == nullptr) return {ParamStatus::ReadOnly, old_value};
    if (!param_value_valid(*p, value)) return {ParamStatus::OutOfRange, old_value};
    // Written in place and put back if the module refuses: old_value is exact (every
    // field's value converts to float and back unchanged), and this spares copying the
    // whole configuration twice in a tick.
    p->set(config_, value);
    if (!reconfigure(p->module)) {
        p->set(config_, old_value);
        return {ParamStatus::OutOfRange, old_value};
    }
    const float new_value = p->get(config_, readings());
    if (!p->has(ParamFlag::Persisted)) return {ParamStatus::Ok, new_value};
    if (std::bit_cast<std::uint32_t>(new_value) != std::bit_cast<std::uint32_t>(old_value)) ++persisted_changes_;
    // In effect now, but it will not survive a restart: the flash is unusable.
    if (!keeper_.usable()) return {ParamStatus::StorageError, new_value};
    return {ParamStatus::Ok, new_value};
}

bool Robot::reconfigure(ParamModule module) {
    const RobotConfig& c = config_;
    switch (module) {
        case ParamModule::Robot:
            if (c.telemetry_period_ms == 0) return false;
            scheduler_.set_period(static_cast<std::size_t>(RobotTask::Telemetry), c.telemetry_period_ms * 1000u,
                                  telemetry_slack_us(c.tick_us), now_us_);
            return true;
        case ParamModule::Link: return link_.reconfigure(c.link);
        case ParamModule::Motion: return motion_.reconfigure(c.motion);
        case ParamModule::Dribbler: return dribbler_.reconfigure(c.dribbler);
        case ParamModule::BallSense: return ball_sense_.reconfigure(c.ballsense);
        case ParamModule::Kicker: return kicker_.reconfigure(c.kicker);
        case ParamModule::None:
        case ParamModule::Count: break;
    }
    return false;
}

bool Robot::tick(hal::Micros now_us) {
    if (!configured_) return false;
    now_us_ = now_us;
    ++ticks_;
    const bool on_time = scheduler_.all_on_time(now_us);
    const auto run = [&](RobotTask task, auto&& body) {
        const auto i = static_cast<std::size_t>(task);
        if (!scheduler_.due(i, now_us)) return;
        body();
        scheduler_.ran(i, now_us);
    };
    run(RobotTask::Link, [&] { run_link(now_us); });
    run(RobotTask::BallSense, [&] { ball_sense_.step(now_us); });
    run(RobotTask::Kicker, [&] { kicker_.step(now_us, ball_sense_.status().ball_detected); });
    run(RobotTask::Motion, [&] { motion_.step(now_us); });
    run(RobotTask::Dribbler, [&] { dribbler_.step(now_us); });
    // Decoding a frame and encoding telemetry are the two costly jobs; they never share
    // a tick: telemetry waits one tick if a frame was decoded in this one.
    const auto telemetry_task = static_cast<std::size_t>(RobotTask::Telemetry);
    bool light_tick = link_.packets_this_step() == 0;
    if (scheduler_.due(telemetry_task, now_us)) {
        if (link_.packets_this_step() > 0 && !telemetry_deferred_) {
            telemetry_deferred_ = true;
        } else {
            battery_V_ = analog_.read(hal::AnalogChannel::Battery_V);
            (void)link_.send_telemetry(telemetry(), now_us);  // a skipped packet is counted by the link
            scheduler_.ran(telemetry_task, now_us);
            telemetry_deferred_ = false;
            light_tick = false;
        }
    }
    // Starting a store encodes the whole block: only in a tick with room for it.
    run(RobotTask::Params, [&] { keeper_.step(now_us, config_, persisted_changes_, light_tick); });
    // An update's flash operations and read-back likewise (nothing while idle).
    run(RobotTask::Update, [&] {
        if (light_tick && updater_.working()) updater_.step(now_us);
        if (updater_.restart_due(now_us)) reset_.restart();
    });
    return on_time;
}

std::uint16_t Robot::faults() const {
    std::uint16_t f = static_cast<std::uint16_t>(boot_faults_ | kicker_.status().faults);
    const auto add = [&f](RobotFault fault, bool on) {
        if (on) f = static_cast<std::uint16_t>(f | fault_bit(fault));
    };
    const auto& ball = ball_sense_.status();
    add(RobotFault::IrEmitterDead, ball.emitter_dead_mask != 0);
    add(RobotFault::IrReceiverDead, ball.receiver_dead_mask != 0);
    add(RobotFault::WheelMotorFault, motion_.status().wheel_fault);
    add(RobotFault::DribblerFault, dribbler_.status().fault);
    add(RobotFault::BatteryLow, battery_V_ < config_.battery_low_V);
    add(RobotFault::LinkLost, !link_.ok());
    add(RobotFault::ParameterStoreFailed, keeper_.status().store_failed);
    return f;
}

codec::Telemetry Robot::telemetry() const {
    codec::Telemetry t{};
    t.battery_V = battery_V_;
    t.capacitor_V = kicker_.status().capacitor_V;
    t.ir_pairs_blocked = ball_sense_.status().blocked_mask;
    t.ball_detected = ball_sense_.status().ball_detected;
    t.kicker_state = to_wire(kicker_.status().state);
    t.wheel_speed_radps = motion_.status().wheel_speed_radps;
    t.faults = faults();
    return t;  // team, robot, sequences and link quality are filled in by the link
}

}  // namespace rd::fw
