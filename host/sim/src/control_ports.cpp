#include "rd/sim/control_ports.hpp"

#include <arpa/inet.h>
#include <poll.h>

#include "rd/sim/grsim_decoder.hpp"
#include "rd/sim/sim_protocol.hpp"

namespace rd::sim {

namespace {

constexpr std::size_t kPorts = 4;

}  // namespace

Result<std::unique_ptr<ControlPorts>, SendError> ControlPorts::open(const ControlPortsConfig& config,
                                                                    RemoteDriver& driver) {
    std::vector<UdpEndpoint> endpoints;
    for (const std::uint16_t port : {config.grsim, config.simulator, config.blue, config.yellow}) {
        auto e = UdpEndpoint::bind(config.bind_ip, port);
        if (!e) return fail(e.error(), e.message());
        endpoints.push_back(std::move(e.value()));
    }
    return std::unique_ptr<ControlPorts>(new ControlPorts(config, driver, std::move(endpoints)));
}

void ControlPorts::poll() {
    std::array<pollfd, kPorts> fds{};
    for (std::size_t i = 0; i < kPorts; ++i) fds[i] = {endpoints_[i].fd(), POLLIN, 0};
    if (::poll(fds.data(), fds.size(), 0) <= 0) return;
    for (std::size_t i = 0; i < kPorts; ++i) {
        if ((fds[i].revents & POLLIN) == 0) continue;
        Peer from;
        while (const auto n = endpoints_[i].receive(buffer_, from)) {
            if (*n > buffer_.size()) {  // truncated: not a message we can read
                ++stats_.malformed;
                continue;
            }
            const std::span<const std::uint8_t> bytes(buffer_.data(), *n);
            switch (static_cast<ControlPort>(i)) {
                case ControlPort::Grsim: on_grsim(bytes, from); break;
                case ControlPort::Simulator: on_simulator(bytes, from); break;
                case ControlPort::Blue: on_robot_control(bytes, from, TeamColor::Blue); break;
                case ControlPort::Yellow: on_robot_control(bytes, from, TeamColor::Yellow); break;
            }
        }
    }
}

void ControlPorts::on_grsim(std::span<const std::uint8_t> bytes, const Peer& from) {
    ++stats_.grsim_packets;
    grsim_sender_ = from;
    auto p = decode_grsim_packet(bytes);
    if (!p) {
        ++stats_.malformed;
        note({"DECODE", "grSim: " + p.message()});
        return;
    }
    for (const RemoteCommand& c : p.value().commands)
        if (auto issue = driver_.command(c)) note(*issue);
    if (p.value().ball) driver_.teleport_ball(*p.value().ball);
    for (const RobotTeleport& t : p.value().robots)
        if (auto issue = driver_.teleport_robot(t)) note(*issue);
}

void ControlPorts::send_status(std::span<const KickRecord> kicks) {
    if (!grsim_sender_) return;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        now_.assign(driver_.robots_per_team(), {});
        for (std::size_t id = 0; id < now_.size(); ++id)
            now_[id].infrared = driver_.ball_contact(team, static_cast<std::uint32_t>(id));
        for (const KickRecord& k : kicks) {
            if (k.team != team || k.robot_id >= now_.size()) continue;
            (k.chip ? now_[k.robot_id].chip_kick : now_[k.robot_id].flat_kick) = true;
        }
        const auto bytes = status_.changes(team, now_);
        if (bytes.empty()) continue;
        const std::uint16_t port = team == TeamColor::Blue ? config_.grsim_status_blue : config_.grsim_status_yellow;
        endpoints_[static_cast<std::size_t>(ControlPort::Grsim)].answer({grsim_sender_->address, htons(port)}, bytes);
        ++stats_.grsim_status;
    }
}

void ControlPorts::on_simulator(std::span<const std::uint8_t> bytes, const Peer& from) {
    ++stats_.simulator_commands;
    std::vector<RemoteIssue> errors;
    auto r = decode_simulator_command(bytes);
    if (!r) {
        ++stats_.malformed;
        errors.push_back({"DECODE", r.message()});
    } else {
        SimulatorRequest& q = r.value();
        if (q.ball) driver_.teleport_ball(*q.ball);
        for (const RobotTeleport& t : q.robots)
            if (auto issue = driver_.teleport_robot(t)) errors.push_back(*issue);
        if (q.speed) speed_ = q.speed;
        errors.insert(errors.end(), q.unsupported.begin(), q.unsupported.end());
    }
    if (!errors.empty()) note(errors.back());
    endpoints_[static_cast<std::size_t>(ControlPort::Simulator)].answer(from, encode_simulator_response(errors));
}

void ControlPorts::on_robot_control(std::span<const std::uint8_t> bytes, const Peer& from, TeamColor team) {
    ++stats_.robot_controls;
    std::vector<RemoteIssue> errors;
    std::vector<RobotFeedback> feedback;
    auto r = decode_robot_control(bytes, team);
    if (!r) {
        ++stats_.malformed;
        errors.push_back({"DECODE", r.message()});
    } else {
        for (const RemoteCommand& c : r.value()) {
            if (auto issue = driver_.command(c)) {
                errors.push_back(*issue);
                continue;
            }
            feedback.push_back({c.id, driver_.ball_contact(team, c.id)});
        }
    }
    if (!errors.empty()) note(errors.back());
    const auto port = team == TeamColor::Blue ? ControlPort::Blue : ControlPort::Yellow;
    endpoints_[static_cast<std::size_t>(port)].answer(from, encode_robot_control_response(errors, feedback));
}

}  // namespace rd::sim
