#include "rd/radio/loop_radio.hpp"

#include "rd/codec/frame_header.hpp"

namespace rd::radio {

LoopRadio::LoopRadio(std::unique_ptr<Radio> radio, const loop::Clock& clock, std::size_t telemetry_capacity)
    : telemetry_(telemetry_capacity),
      thread_(
          std::move(radio), [&clock] { return clock.now_ns(); }, [this](const ReceivedFrame& f) { on_frame(f); }) {}

Result<Ok, loop::SinkError> LoopRadio::send(const loop::CommandBatch& batch) {
    if (!thread_.transport_up()) {
        ++batches_refused_;
        return fail(loop::SinkError::Unavailable, "the radio's transport is down: " + thread_.describe());
    }
    thread_.send_command(batch.encoded());
    ++batches_sent_;
    return Ok{};
}

void LoopRadio::on_frame(const ReceivedFrame& frame) {
    if (frame.origin != FrameOrigin::Robot) {
        ++simulator_reports_;
        const auto kind =
            frame.origin == FrameOrigin::GrsimStatus ? loop::PacketKind::GrsimStatus : loop::PacketKind::RobotFeedback;
        (void)telemetry_.push({frame.at_ns, kind, frame.bytes});  // decoded, or refused and counted, by the loop
        return;
    }
    codec::FrameHeader header{};
    if (codec::read_envelope(frame.bytes, header) != codec::DecodeError::Ok ||
        header.type != codec::FrameType::Telemetry) {
        ++other_frames_;
        return;
    }
    ++telemetry_count_;
    (void)telemetry_.push({frame.at_ns, loop::PacketKind::Telemetry, frame.bytes});  // a full queue counts it
}

LoopRadioStats LoopRadio::stats() const {
    LoopRadioStats s;
    s.batches_sent = batches_sent_.load();
    s.batches_refused = batches_refused_.load();
    s.telemetry = telemetry_count_.load();
    s.simulator_reports = simulator_reports_.load();
    s.telemetry_dropped = telemetry_.dropped();
    s.other_frames = other_frames_.load();
    s.radio = thread_.stats();
    return s;
}

}  // namespace rd::radio
