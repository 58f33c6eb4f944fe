#include "rd/codec/frame_header.hpp"

#include "rd/codec/crc16.hpp"

namespace rd::codec {

bool is_known_frame_type(std::uint8_t type) {
    switch (static_cast<FrameType>(type)) {
        case FrameType::Command:
        case FrameType::Telemetry:
        case FrameType::BenchKick:
        case FrameType::BenchDribble:
        case FrameType::ParamRead:
        case FrameType::ParamWrite:
        case FrameType::ParamValue:
        case FrameType::BenchWheel:
        case FrameType::FlashBegin:
        case FrameType::FlashData:
        case FrameType::FlashQuery:
        case FrameType::FlashCommit:
        case FrameType::FlashRestart:
        case FrameType::FlashAbort:
        case FrameType::FlashStatus: return true;
    }
    return false;
}

const char* to_string(FrameType type) {
    switch (type) {
        case FrameType::Command: return "command";
        case FrameType::Telemetry: return "telemetry";
        case FrameType::BenchKick: return "bench-kick";
        case FrameType::BenchDribble: return "bench-dribble";
        case FrameType::ParamRead: return "param-read";
        case FrameType::ParamWrite: return "param-write";
        case FrameType::ParamValue: return "param-value";
        case FrameType::BenchWheel: return "bench-wheel";
        case FrameType::FlashBegin: return "flash-begin";
        case FrameType::FlashData: return "flash-data";
        case FrameType::FlashQuery: return "flash-query";
        case FrameType::FlashCommit: return "flash-commit";
        case FrameType::FlashRestart: return "flash-restart";
        case FrameType::FlashAbort: return "flash-abort";
        case FrameType::FlashStatus: return "flash-status";
    }
    return "unknown";
}

DecodeError read_envelope(std::span<const std::uint8_t> frame, FrameHeader& header) {
    if (frame.size() < kHeaderSize + kCrcSize) return DecodeError::TooShort;
    const std::size_t body_end = frame.size() - kCrcSize;
    const auto received_crc = static_cast<std::uint16_t>((frame[body_end] << 8) | frame[body_end + 1]);
    if (crc16_ccitt_false(frame.first(body_end)) != received_crc) return DecodeError::BadCrc;

    ByteReader reader(frame);
    if (reader.u8() != kProtocolVersion) return DecodeError::BadVersion;
    const std::uint8_t type = reader.u8();
    if (!is_known_frame_type(type)) return DecodeError::UnknownType;
    header.type = static_cast<FrameType>(type);
    header.team_id = reader.u8();
    header.sequence = reader.u16();
    return DecodeError::Ok;
}

void write_header(ByteWriter& writer, const FrameHeader& header) {
    writer.u8(kProtocolVersion);
    writer.u8(static_cast<std::uint8_t>(header.type));
    writer.u8(header.team_id);
    writer.u16(header.sequence);
}

std::size_t finish_frame(ByteWriter& writer, std::span<std::uint8_t> out) {
    if (writer.overflow() || writer.size() + kCrcSize > out.size()) return 0;
    const std::uint16_t crc = crc16_ccitt_false(out.first(writer.size()));
    writer.u16(crc);
    return writer.overflow() ? 0 : writer.size();
}

}  // namespace rd::codec
