#include "rd/codec/flash_frames.hpp"

#include "rd/codec/byte_io.hpp"

namespace rd::codec {
namespace {

DecodeError open_frame(std::span<const std::uint8_t> in, FrameHeader& header, ByteReader& body) {
    if (const DecodeError e = read_envelope(in, header); e != DecodeError::Ok) return e;
    body = ByteReader(in.subspan(kHeaderSize, in.size() - kHeaderSize - kCrcSize));
    return DecodeError::Ok;
}

DecodeError check_size(std::span<const std::uint8_t> in, std::size_t size) {
    if (in.size() < size) return DecodeError::TooShort;
    if (in.size() > size) return DecodeError::TooLong;
    return DecodeError::Ok;
}

EncodeResult close(ByteWriter& w, std::span<std::uint8_t> out, std::size_t size) {
    const std::size_t written = finish_frame(w, out);
    if (written != size) return {EncodeError::BufferTooSmall, 0, 0};
    return {EncodeError::Ok, written, 0};
}

}  // namespace

const char* to_string(FlashState state) {
    switch (state) {
        case FlashState::Idle: return "idle";
        case FlashState::Erasing: return "erasing";
        case FlashState::Receiving: return "receiving";
        case FlashState::Verifying: return "verifying";
        case FlashState::Committed: return "committed";
        case FlashState::Failed: return "failed";
        case FlashState::Restarting: return "restarting";
    }
    return "?";
}

const char* to_string(FlashFault fault) {
    switch (fault) {
        case FlashFault::None: return "none";
        case FlashFault::WrongBoard: return "image built for another board";
        case FlashFault::TooLarge: return "image larger than the robot's image area";
        case FlashFault::BadChunk: return "bad chunk size";
        case FlashFault::FlashError: return "flash erase/program/read failed";
        case FlashFault::VerifyFailed: return "stored image does not match its CRC-32";
        case FlashFault::Incomplete: return "commit before every byte arrived";
        case FlashFault::NotCommitted: return "restart without a committed image";
        case FlashFault::Busy: return "robot is being driven";
        case FlashFault::Unknown: return "unknown session";
    }
    return "?";
}

EncodeResult encode_flash_begin(const FlashBegin& f, std::span<std::uint8_t> out) {
    if (f.chunk_bytes == 0 || f.chunk_bytes > kMaxFlashChunkBytes) return {EncodeError::BadEnum, 0, 0};
    if (out.size() < kFlashBeginFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::FlashBegin, f.team_id, f.sequence});
    w.u16(f.robots);
    w.u16(f.session);
    w.u8(f.chunk_bytes);
    std::uint8_t header[kImageHeaderBytes];
    if (!encode_image_header(f.image, header)) return {EncodeError::BadEnum, 0, 0};
    for (const std::uint8_t b : header) w.u8(b);
    return close(w, out, kFlashBeginFrameBytes);
}

DecodeError decode_flash_begin(std::span<const std::uint8_t> in, FlashBegin& frame) {
    FrameHeader h;
    ByteReader r(in);
    if (const DecodeError e = open_frame(in, h, r); e != DecodeError::Ok) return e;
    if (h.type != FrameType::FlashBegin) return DecodeError::WrongType;
    if (const DecodeError e = check_size(in, kFlashBeginFrameBytes); e != DecodeError::Ok) return e;
    FlashBegin f;
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.robots = r.u16();
    f.session = r.u16();
    f.chunk_bytes = r.u8();
    if (f.chunk_bytes == 0 || f.chunk_bytes > kMaxFlashChunkBytes) return DecodeError::ReservedValue;
    if (decode_image_header(in.subspan(kHeaderSize + 5, kImageHeaderBytes), f.image) != ImageError::Ok) {
        return DecodeError::ReservedValue;
    }
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_flash_data(const FlashData& f, std::span<std::uint8_t> out) {
    if (f.data.empty() || f.data.size() > kMaxFlashChunkBytes) return {EncodeError::BadEnum, 0, 0};
    const std::size_t size = kFlashDataOverheadBytes + f.data.size();
    if (out.size() < size) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::FlashData, f.team_id, f.sequence});
    w.u16(f.session);
    w.u32(f.offset);
    for (const std::uint8_t b : f.data) w.u8(b);
    return close(w, out, size);
}

DecodeError decode_flash_data(std::span<const std::uint8_t> in, FlashData& frame) {
    FrameHeader h;
    ByteReader r(in);
    if (const DecodeError e = open_frame(in, h, r); e != DecodeError::Ok) return e;
    if (h.type != FrameType::FlashData) return DecodeError::WrongType;
    if (in.size() < kFlashDataOverheadBytes + 1) return DecodeError::TooShort;
    if (in.size() > kMaxFlashDataFrameBytes) return DecodeError::TooLong;
    FlashData f;
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.session = r.u16();
    f.offset = r.u32();
    f.data = in.subspan(kHeaderSize + 6, in.size() - kFlashDataOverheadBytes);
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_flash_control(const FlashControl& f, std::span<std::uint8_t> out) {
    if (!is_flash_control(f.type)) return {EncodeError::BadEnum, 0, 0};
    if (out.size() < kFlashControlFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {f.type, f.team_id, f.sequence});
    w.u16(f.robots);
    w.u16(f.session);
    return close(w, out, kFlashControlFrameBytes);
}

DecodeError decode_flash_control(std::span<const std::uint8_t> in, FlashControl& frame) {
    FrameHeader h;
    ByteReader r(in);
    if (const DecodeError e = open_frame(in, h, r); e != DecodeError::Ok) return e;
    if (!is_flash_control(h.type)) return DecodeError::WrongType;
    if (const DecodeError e = check_size(in, kFlashControlFrameBytes); e != DecodeError::Ok) return e;
    FlashControl f;
    f.type = h.type;
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.robots = r.u16();
    f.session = r.u16();
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_flash_status(const FlashStatus& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (static_cast<std::uint8_t>(f.state) >= kFlashStateCount ||
        static_cast<std::uint8_t>(f.fault) >= kFlashFaultCount)
        return {EncodeError::BadEnum, 0, 0};
    if (out.size() < kFlashStatusFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::FlashStatus, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u16(f.session);
    w.u8(static_cast<std::uint8_t>(f.state));
    w.u8(static_cast<std::uint8_t>(f.fault));
    w.u8(f.board);
    w.u32(f.running_version);
    w.u32(f.received);
    w.u32(f.staged_version);
    return close(w, out, kFlashStatusFrameBytes);
}

DecodeError decode_flash_status(std::span<const std::uint8_t> in, FlashStatus& frame) {
    FrameHeader h;
    ByteReader r(in);
    if (const DecodeError e = open_frame(in, h, r); e != DecodeError::Ok) return e;
    if (h.type != FrameType::FlashStatus) return DecodeError::WrongType;
    if (const DecodeError e = check_size(in, kFlashStatusFrameBytes); e != DecodeError::Ok) return e;
    FlashStatus f;
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.robot_id = r.u8();
    if (f.robot_id > kMaxRobotId) return DecodeError::BadRobotId;
    f.session = r.u16();
    const std::uint8_t state = r.u8();
    const std::uint8_t fault = r.u8();
    if (state >= kFlashStateCount || fault >= kFlashFaultCount) return DecodeError::ReservedValue;
    f.state = static_cast<FlashState>(state);
    f.fault = static_cast<FlashFault>(fault);
    f.board = r.u8();
    f.running_version = r.u32();
    f.received = r.u32();
    f.staged_version = r.u32();
    frame = f;
    return DecodeError::Ok;
}

}  // namespace rd::codec
