#include "rd/radio/simulator_radio.hpp"

#include "rd/codec/command_frame.hpp"
#include "rd/radio/simulator_commands.hpp"
#include "ssl_simulation_robot_feedback.pb.h"

namespace rd::radio {

SimulatorRadio::SimulatorRadio(std::unique_ptr<SerialPort> port, const SimulatorRadioConfig& config)
    : port_(std::move(port)), config_(config) {}

std::string SimulatorRadio::describe() const {
    return std::string(config_.protocol == SimulatorProtocol::Grsim ? "grSim commands" : "simulation protocol") +
           " to " + port_->describe() + " (" + (config_.yellow ? "yellow" : "blue") + ")";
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
    auto r = port_->read(buffer_, wait_ms);
    if (!r)
        return fail(RadioError::Port, r.error() == PortError::NotFound
                                          ? describe() + ": nothing listens there (is the simulator running?)"
                                          : r.message());
    if (r.value() == 0 || config_.protocol != SimulatorProtocol::SimulationProtocol) return Ok{};
    stats_.bytes_in += r.value();
    proto::RobotControlResponse response;
    if (!response.ParsePartialFromArray(buffer_.data(), static_cast<int>(r.value())) || !response.IsInitialized()) {
        ++stats_.receive_errors;
        return Ok{};
    }
    ++stats_.replies_accepted;
    for (const auto& e : response.errors()) {
        std::string text = describe() + ": " + e.code() + ": " + e.message();
        if (text != last_notice_) out.notices.push_back(last_notice_ = std::move(text));
    }
    return Ok{};
}

}  // namespace rd::radio
