#include "rd/loop/packet.hpp"

namespace rd::loop {

std::string_view name(PacketKind kind) {
    switch (kind) {
        case PacketKind::Vision: return "vision";
        case PacketKind::VisionLegacy: return "vision-2010";
        case PacketKind::Referee: return "referee";
        case PacketKind::Telemetry: return "telemetry";
        case PacketKind::RecordedBatch: return "recorded-batch";
        case PacketKind::GrsimStatus: return "grsim-status";
        case PacketKind::RobotFeedback: return "robot-feedback";
    }
    return "?";
}

bool frame_input(PacketKind kind) {
    return kind == PacketKind::Vision || kind == PacketKind::VisionLegacy || kind == PacketKind::Referee;
}

std::string_view name(SourceError e) {
    switch (e) {
        case SourceError::Receive: return "receive";
        case SourceError::Read: return "read";
    }
    return "?";
}

}  // namespace rd::loop
