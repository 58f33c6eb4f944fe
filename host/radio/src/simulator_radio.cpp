#include "rd/radio/simulator_radio.hpp"

#include "grsim_robotstatus.pb.h"
#include "rd/codec/command_frame.hpp"
#include "rd/radio/simulator_commands.hpp"
#include "ssl_simulation_robot_feedback.pb.h"

namespace rd::radio {

namespace {

constexpr int kMaxStatusPerPoll = 64;  // grSim sends at most one per team and step

bool is_robots_status(std::span<const std::uint8_t> bytes) {
    proto::Robots_Status m;
    return m.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) && m.IsInitialized();
}

}  // namespace

SimulatorRadio::SimulatorRadio(std::unique_ptr<SerialPort> port, std::unique_ptr<SerialPort> status,
                               const SimulatorRadioConfig& config)
    : port_(std::move(port)), status_(std::move(status)), config_(config) {}

std::string SimulatorRadio::describe() const {
    return std::string(config_.protocol == SimulatorProtocol::Grsim ? "grSim commands" : "simulation protocol") +
           " to " + port_->describe() + " (" + (config_.yellow ? "yellow" : "blue") + ")" +
           (status_ ? ", robot status on " + status_->describe() : std::string());
}

SendId SimulatorRadio::send_command(std::span<const std::uint8_t> frame) {
    const SendId id = next_id_++;
    if (pending_) {
        ++stats_.replaced;
        refused_.push_back({pending_->id, SendOutcome::Replaced, 0});
    }
    pending_ = Pending{id, {frame.begin(), frame.end()}};
    return id;
}

Result<SendId, RadioError> SimulatorRadio::send(std::optional<std::uint8_t> /*robot_id*/,
                                                std::span<const std::uint8_t> /*frame*/) {
    return fail(RadioError::Port, describe() +
                                      ": a simulator takes command frames only (no bench, parameter or "
                                      "flash frames)");
}

Result<Ok, RadioError> SimulatorRadio::poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) {
    for (SendDone& d : refused_) {
        d.at_ns = now_ns;
        out.sends.push_back(d);
    }
    refused_.clear();
    if (pending_) {
        const Pending p = std::move(*pending_);
        pending_.reset();
        codec::CommandFrame frame;
        if (codec::decode_command(p.frame, frame) != codec::DecodeError::Ok) {
            ++stats_.command_errors;
            out.sends.push_back({p.id, SendOutcome::CommandError, now_ns});
        } else {
            const std::vector<std::uint8_t> bytes =
                config_.protocol == SimulatorProtocol::Grsim
                    ? grsim_packet(frame, config_.yellow, config_.chip_angle_deg, static_cast<double>(now_ns) * 1e-9)
                    : robot_control(frame, config_.chip_angle_deg);
            if (auto w = port_->write(bytes); !w) {
                ++stats_.no_reply;
                out.sends.push_back({p.id, SendOutcome::NoReply, now_ns});
                return fail(RadioError::Port, w.error() == PortError::NotFound
                                                  ? describe() + ": nothing listens there (is the simulator running?)"
                                                  : w.message());
            }
            ++stats_.sent;
            ++stats_.delivered;
            stats_.bytes_out += bytes.size();
            out.sends.push_back({p.id, SendOutcome::Delivered, now_ns});
        }
        wait_ms = 0;  // look for an answer, do not wait for one
    }
    // grSim answers nothing on the command socket (reading it tells whether anything
    // listens there); its robot status comes to the status port, so that is where to wait.
    auto r = port_->read(buffer_, status_ ? 0 : wait_ms);
    if (!r)
        return fail(RadioError::Port, r.error() == PortError::NotFound
                                          ? describe() + ": nothing listens there (is the simulator running?)"
                                          : r.message());
    if (r.value() > 0 && config_.protocol == SimulatorProtocol::SimulationProtocol)
        on_response(std::span(buffer_).first(r.value()), now_ns, out);
    if (status_) read_status(now_ns, wait_ms, out);
    return Ok{};
}

void SimulatorRadio::on_response(std::span<const std::uint8_t> bytes, std::int64_t now_ns, RadioEvents& out) {
    stats_.bytes_in += bytes.size();
    proto::RobotControlResponse response;
    if (!response.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !response.IsInitialized()) {
        ++stats_.receive_errors;
        return;
    }
    ++stats_.replies_accepted;
    for (const auto& e : response.errors()) {
        std::string text = describe() + ": " + e.code() + ": " + e.message();
        if (text != last_notice_) out.notices.push_back(last_notice_ = std::move(text));
    }
    if (response.feedback_size() == 0) return;
    ++stats_.frames_received;
    out.frames.push_back({now_ns, 0, {bytes.begin(), bytes.end()}, FrameOrigin::RobotFeedback});
}

void SimulatorRadio::read_status(std::int64_t now_ns, int wait_ms, RadioEvents& out) {
    for (int i = 0; i < kMaxStatusPerPoll; ++i) {
        auto r = status_->read(buffer_, i == 0 ? wait_ms : 0);
        if (!r || r.value() == 0) return;
        const std::span<const std::uint8_t> bytes(buffer_.data(), r.value());
        stats_.bytes_in += bytes.size();
        if (!is_robots_status(bytes)) {  // counted, and the next one read
            ++stats_.receive_errors;
            continue;
        }
        ++stats_.frames_received;
        out.frames.push_back({now_ns, 0, {bytes.begin(), bytes.end()}, FrameOrigin::GrsimStatus});
    }
}

}  // namespace rd::radio
