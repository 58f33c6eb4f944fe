#pragma once
// What comes into the host: packets with their receive time, from one interface whatever
// their origin (UDP sockets live, a log file in replay, an in-process queue from the
// simulator or the radio's receive thread).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rd/result.hpp"

namespace rd::loop {

enum class PacketKind : std::uint8_t {
    Vision,         // SSL_WrapperPacket (SSL-Vision 2014 wrapper)
    VisionLegacy,   // SSL-Vision 2010 wrapper and geometry (port 10005, log type 2)
    Referee,        // game controller Referee message
    Telemetry,      // one robot's telemetry frame (shared/ codec bytes)
    RecordedBatch,  // a command batch we sent, from a recorded log (rd_record_types.hpp)
    GrsimStatus,    // grSim's Robots_Status about our robots (rd on grSim: the grsim: radio)
    RobotFeedback,  // the simulation protocol's RobotControlResponse (the simctl: radio)
};
inline constexpr std::size_t kPacketKinds = 7;
[[nodiscard]] std::string_view name(PacketKind kind);

// Whether other packets came in with this one: a frame's other cameras, read in the same
// system call and stamped with the same receive time. A tick due on a packet waits for the
// rest of its arrival, so a decision sees the whole frame, not its first camera.
enum class Arrival : std::uint8_t {
    Last,  // nothing more came with it (also what a source says that cannot tell)
    More,  // the source's next packet is of the same arrival
};

struct Packet {
    std::int64_t receive_ns = 0;  // host clock
    PacketKind kind = PacketKind::Vision;
    std::vector<std::uint8_t> bytes;
    Arrival arrival = Arrival::Last;
};

// Vision or referee: what a frame's arrival is made of (and what a tick waits for).
[[nodiscard]] bool frame_input(PacketKind kind);

enum class SourceStatus : std::uint8_t {
    Packet,  // `out` holds the next packet
    Idle,    // nothing arrived in the time allowed
    End,     // nothing more will come
};

enum class SourceError : std::uint8_t {
    Receive,  // one datagram lost; the source goes on
    Read,     // the source is broken (a damaged log) and cannot go on
};
[[nodiscard]] std::string_view name(SourceError e);

class PacketSource {
   public:
    virtual ~PacketSource() = default;
    // Waits at most wait_ms for the next packet. `out`'s buffer is reused between calls.
    [[nodiscard]] virtual Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) = 0;
};

}  // namespace rd::loop
