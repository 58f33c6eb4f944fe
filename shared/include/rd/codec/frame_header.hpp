#pragma once
// Layout common to every radio frame (protocol version 1), all fields big-endian:
//
//   offset  size  field
//   0       1     protocol version (kProtocolVersion)
//   1       1     frame type (FrameType)
//   2       1     team id: frames for another team are ignored by the robots
//   3       2     sequence number, wrapping; newer-than is serial-number arithmetic
//   5       ...   type-specific body
//   n-2     2     CRC-16/CCITT-FALSE over bytes [0, n-2)
#include <cstddef>
#include <cstdint>
#include <span>

#include "rd/codec/byte_io.hpp"
#include "rd/codec/codec_error.hpp"

namespace rd::codec {

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderSize = 5;
inline constexpr std::size_t kCrcSize = 2;
inline constexpr std::uint8_t kMaxRobotId = 15;

enum class FrameType : std::uint8_t {
    Command = 0x01,       // host -> robots: motion, dribbler, kick for up to 8 robots
    Telemetry = 0x02,     // robot -> host: voltages, sensors, faults, link state
    BenchKick = 0x10,     // host -> one robot: fire one kick for testing
    BenchDribble = 0x11,  // host -> one robot: run the dribbler for a while
    ParamRead = 0x12,     // host -> one robot: ask for one parameter
    ParamWrite = 0x13,    // host -> one robot: set one parameter
    ParamValue = 0x14,    // robot -> host: a parameter's value, or why not
    BenchWheel = 0x15,    // host -> one robot: turn one wheel for a while
    FlashBegin = 0x20,    // host -> robots: a firmware image is coming (flash_frames.hpp)
    FlashData = 0x21,     // host -> robots: a piece of it
    FlashQuery = 0x22,    // host -> robots: how far are you?
    FlashCommit = 0x23,   // host -> robots: verify and mark the image bootable
    FlashRestart = 0x24,  // host -> robots: restart into the bootloader
    FlashAbort = 0x25,    // host -> robots: forget this transfer
    FlashStatus = 0x26,   // robot -> host: the answer to FlashQuery
};

[[nodiscard]] bool is_known_frame_type(std::uint8_t type);
[[nodiscard]] const char* to_string(FrameType type);

struct FrameHeader {
    FrameType type = FrameType::Command;
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
};

// Checks the envelope of a received frame: minimum size, CRC, version, known type.
// On Ok, `header` holds the header fields. The CRC is checked before the version
// so line noise is reported as BadCrc, not as a protocol mismatch.
[[nodiscard]] DecodeError read_envelope(std::span<const std::uint8_t> frame, FrameHeader& header);

void write_header(ByteWriter& writer, const FrameHeader& header);
// Appends the CRC over everything written so far. Returns the final size, or 0 on overflow.
[[nodiscard]] std::size_t finish_frame(ByteWriter& writer, std::span<std::uint8_t> out);

// True when sequence `a` is newer than `b` (RFC 1982 serial-number arithmetic on 16 bits).
[[nodiscard]] constexpr bool sequence_newer(std::uint16_t a, std::uint16_t b) {
    const auto diff = static_cast<std::uint16_t>(a - b);
    return diff != 0 && diff < 0x8000u;
}

}  // namespace rd::codec
