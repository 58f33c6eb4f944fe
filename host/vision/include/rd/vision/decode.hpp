#pragma once
// SSL_WrapperPacket bytes -> VisionPacket (SI units). Hostile input is refused with a
// reason. The detection and the geometry of one packet stand or fall on their own: a
// bad geometry never costs the detection beside it (and the other way round); what was
// refused is said in the packet. Single bad detections inside an otherwise good frame
// are dropped and counted.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rd/result.hpp"
#include "rd/vision/types.hpp"

namespace rd::vision {

enum class DecodeError : std::uint8_t {
    TooLarge,      // bigger than a UDP datagram
    NotProtobuf,   // does not parse as SSL_WrapperPacket
    Empty,         // neither detection nor geometry
    BadTimestamp,  // t_capture / t_sent not finite or negative
    BadCameraId,
    TooManyObjects,
    BadGeometry,  // non-positive or absurd sizes, lines, calibrations or ball models
};
inline constexpr std::size_t kDecodeErrorCount = 7;
[[nodiscard]] std::string_view name(DecodeError e);
// SSL-Vision's name of a field shape ("LeftGoalLine", ...); "Undefined" for none.
[[nodiscard]] std::string_view name(FieldShape s);

inline constexpr std::size_t kMaxPacketBytes = 65507;  // largest UDP/IPv4 payload

// Detections dropped from frames that were otherwise accepted.
struct DroppedDetections {
    std::uint32_t non_finite = 0;
    std::uint32_t out_of_field = 0;
    std::uint32_t bad_robot_id = 0;
};

// The half of an accepted packet that was refused.
struct RefusedPart {
    DecodeError error = DecodeError::BadGeometry;
    std::string message;
};

struct DecodedPacket : VisionPacket {
    std::optional<RefusedPart> refused_detection;
    std::optional<RefusedPart> refused_geometry;
};

// A packet is accepted when its detection or its geometry is usable.
[[nodiscard]] Result<DecodedPacket, DecodeError> decode_vision(std::span<const std::uint8_t> bytes,
                                                               DroppedDetections* dropped = nullptr,
                                                               Format format = Format::Current);

// The format of a packet of unknown origin (log record type 1), guessed by parsing:
// the 2010 geometry has 14 required sizes that the current message cannot satisfy, the
// current one has lines and arcs where the 2010 one has sizes. Detection-only packets
// are the same in both (Current). nullopt: not an SSL-Vision packet.
[[nodiscard]] std::optional<Format> guess_vision_format(std::span<const std::uint8_t> bytes);

// Counters of what the receiver saw; cheap to copy into status displays.
struct VisionStats {
    std::uint64_t accepted = 0;
    std::array<std::uint64_t, kDecodeErrorCount> refused{};        // whole packets
    std::array<std::uint64_t, kDecodeErrorCount> parts_refused{};  // halves of accepted packets
    std::uint64_t unknown_source = 0;                              // wrapper sources this build does not know
    DroppedDetections dropped;
    void count(DecodeError e) { ++refused[static_cast<std::size_t>(e)]; }
    void count_accepted(const DecodedPacket& p);
    [[nodiscard]] std::uint64_t refused_total() const;
};

}  // namespace rd::vision
