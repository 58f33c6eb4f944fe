#pragma once
// The flashing protocol: the host puts a firmware image (firmware_image.hpp) on one or
// more robots over the radio, broadcasting the data once for all of them and asking each
// robot in turn how far it got. Bodies after the 5-byte header, all big-endian:
//
//   FlashBegin   robots u16 | session u16 | chunk bytes u8 | image header (32 bytes) -> 44 bytes
//   FlashData    session u16 | offset u32 | data (1..kMaxFlashChunkBytes)          -> 13 + n
//   FlashQuery   robots u16 | session u16                                         -> 11
//   FlashCommit  robots u16 | session u16                                         -> 11
//   FlashRestart robots u16 | session u16                                         -> 11
//   FlashAbort   robots u16 | session u16                                         -> 11
//   FlashStatus  robot u8 | session u16 | state u8 | fault u8 | board u8
//                | running version u32 | bytes received u32 | staged version u32    -> 25
//
// `robots` is a mask (bit i: robot id i takes part); the team id is the header's. A
// session names one transfer: FlashBegin with a new session starts over (the robot
// checks the header, then erases its inactive area), the same session again changes
// nothing. FlashData carries the payload at `offset`; a robot stores only the bytes that
// continue where it is (its `received`), so the host resends from the lowest robot's
// `received`. FlashCommit asks for the verify (CRC-32 of what was stored against the
// header) and, if it holds, for the mark that makes the image bootable; FlashRestart
// restarts a robot into its bootloader, which installs the committed image. Every robot
// answers FlashQuery (only) with FlashStatus, to the host's modem.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rd/codec/command_frame.hpp"
#include "rd/codec/firmware_image.hpp"

namespace rd::codec {

inline constexpr std::size_t kFlashBeginFrameBytes = kHeaderSize + 5 + kImageHeaderBytes + kCrcSize;
inline constexpr std::size_t kFlashDataOverheadBytes = kHeaderSize + 6 + kCrcSize;
inline constexpr std::size_t kMaxFlashChunkBytes = 240;  // the frame stays within one modem packet
inline constexpr std::size_t kMaxFlashDataFrameBytes = kFlashDataOverheadBytes + kMaxFlashChunkBytes;
inline constexpr std::size_t kFlashControlFrameBytes = kHeaderSize + 4 + kCrcSize;
inline constexpr std::size_t kFlashStatusFrameBytes = kHeaderSize + 18 + kCrcSize;
static_assert(kMaxFlashDataFrameBytes <= 255);

enum class FlashState : std::uint8_t {
    Idle = 0,   // no transfer (or the last one was given up)
    Erasing,    // erasing the inactive area for the announced image
    Receiving,  // storing data; `received` says how far
    Verifying,  // reading back and checking the CRC-32
    Committed,  // verified and marked bootable: installed at the next restart
    Failed,     // the transfer stopped: `fault` says why
    Restarting,
};
inline constexpr std::uint8_t kFlashStateCount = 7;
[[nodiscard]] const char* to_string(FlashState state);

enum class FlashFault : std::uint8_t {
    None = 0,
    WrongBoard,    // the image is built for another board: refused before anything was erased
    TooLarge,      // longer than the robot's image area
    BadChunk,      // a chunk size of 0 or above kMaxFlashChunkBytes
    FlashError,    // erase, program or read failed
    VerifyFailed,  // what was stored does not match the header's CRC-32
    Incomplete,    // commit asked before every byte arrived
    NotCommitted,  // restart asked without a committed image
    Busy,          // the robot is being driven (command frames): no flashing now
    Unknown,       // FlashQuery for a session the robot never saw
};
inline constexpr std::uint8_t kFlashFaultCount = 10;
[[nodiscard]] const char* to_string(FlashFault fault);

struct FlashBegin {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint16_t robots = 0;
    std::uint16_t session = 0;
    std::uint8_t chunk_bytes = 0;
    ImageHeader image{};
};

struct FlashData {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint16_t session = 0;
    std::uint32_t offset = 0;
    std::span<const std::uint8_t> data{};  // into the decoded frame's bytes
};

// FlashQuery, FlashCommit, FlashRestart, FlashAbort: the type says which.
struct FlashControl {
    FrameType type = FrameType::FlashQuery;
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint16_t robots = 0;
    std::uint16_t session = 0;
};

struct FlashStatus {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t session = 0;
    FlashState state = FlashState::Idle;
    FlashFault fault = FlashFault::None;
    std::uint8_t board = 0;
    std::uint32_t running_version = 0;
    std::uint32_t received = 0;
    std::uint32_t staged_version = 0;
};

[[nodiscard]] constexpr bool robot_in_mask(std::uint16_t robots, std::uint8_t robot_id) {
    return robot_id <= kMaxRobotId && ((robots >> robot_id) & 1u) != 0;
}
[[nodiscard]] constexpr bool is_flash_control(FrameType type) {
    return type == FrameType::FlashQuery || type == FrameType::FlashCommit || type == FrameType::FlashRestart ||
           type == FrameType::FlashAbort;
}

[[nodiscard]] EncodeResult encode_flash_begin(const FlashBegin& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_flash_begin(std::span<const std::uint8_t> in, FlashBegin& frame);
[[nodiscard]] EncodeResult encode_flash_data(const FlashData& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_flash_data(std::span<const std::uint8_t> in, FlashData& frame);
[[nodiscard]] EncodeResult encode_flash_control(const FlashControl& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_flash_control(std::span<const std::uint8_t> in, FlashControl& frame);
[[nodiscard]] EncodeResult encode_flash_status(const FlashStatus& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_flash_status(std::span<const std::uint8_t> in, FlashStatus& frame);

}  // namespace rd::codec
