#pragma once
// Host requests: bench and parameter frames (BenchKick, BenchDribble, BenchWheel,
// ParamRead, ParamWrite) for our team and robot, decoded and queued for the robot
// (kHostRequestQueue of them), and resend detection.
//
// The host may resend a frame it got no answer to: a BenchKick, BenchDribble,
// BenchWheel or ParamWrite with the same sequence and CRC as the last accepted one of
// its kind, within duplicate_window_ms of it, is a resend and is not acted on again.
// A resent ParamWrite is answered with the reply the original got (kept here), even
// if that write changed our team or robot id, so a host that lost the reply still
// hears it, from the identity it wrote to. A ParamRead has no side effect and is
// simply answered again.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "config/link_config.hpp"
#include "control/timing.hpp"
#include "link/link_counters.hpp"
#include "link/reply_channel.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/hal/clock.hpp"

namespace rd::fw {

enum class HostRequestKind : std::uint8_t { BenchKick = 0, BenchDribble, ParamRead, ParamWrite, BenchWheel };

// One bench or parameter frame for our robot. team_id and robot_id are the identity
// the host addressed: the reply goes out under it, even if the request changes it.
struct HostRequest {
    HostRequestKind kind = HostRequestKind::ParamRead;
    std::uint8_t team_id = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t sequence = 0;
    codec::BenchKick kick{};         // kind == BenchKick
    codec::BenchDribble dribble{};   // kind == BenchDribble
    codec::BenchWheel wheel{};       // kind == BenchWheel
    std::uint16_t parameter_id = 0;  // ParamRead, ParamWrite
    float value = 0.0f;              // ParamWrite
};

inline constexpr std::size_t kHostRequestQueue = 4;

// Malformed and NotAddressed are the link's to count; an Addressed frame was queued,
// recognised as a resend or dropped for a full queue, and counted here.
enum class HostFrameVerdict : std::uint8_t { Addressed = 0, Malformed, NotAddressed };

class HostRequests {
   public:
    void reset();
    // One bench or parameter frame of our team; `crc` is the frame's own. The robot id
    // and duplicate_window_ms come from `config`.
    [[nodiscard]] HostFrameVerdict on_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header,
                                            std::uint16_t crc, const LinkConfig& config, hal::Micros now_us,
                                            LinkCounters& counters);
    // A ParamWrite frame resending the last accepted one (checked before the team, as
    // the original may have changed it).
    [[nodiscard]] bool resends_write(std::uint16_t sequence, std::uint16_t crc, hal::Micros now_us,
                                     std::uint32_t duplicate_window_ms) const {
        return repeats(last_write_, sequence, crc, now_us, duplicate_window_ms);
    }
    // The reply the last accepted ParamWrite got; nullptr until it has one.
    [[nodiscard]] const ReplyFrame* write_reply() const { return write_reply_ready_ ? &write_reply_ : nullptr; }
    // Keeps `frame` as the reply to `request` if that is the last accepted ParamWrite.
    void remember_reply(const HostRequest& request, const ReplyFrame& frame) {
        if (request.kind != HostRequestKind::ParamWrite || !last_write_.valid ||
            last_write_.sequence != request.sequence) {
            return;
        }
        write_reply_ = frame;
        write_reply_ready_ = true;
    }

    // The oldest request not yet taken; false if none.
    [[nodiscard]] bool take(HostRequest& out);
    [[nodiscard]] bool any() const { return count_ != 0; }

   private:
    // The last accepted frame of one kind, to tell a resend.
    struct SeenFrame {
        bool valid = false;
        std::uint16_t sequence = 0;
        std::uint16_t crc = 0;
        hal::Micros at_us = 0;
    };
    [[nodiscard]] static bool repeats(const SeenFrame& frame, std::uint16_t sequence, std::uint16_t crc,
                                      hal::Micros now_us, std::uint32_t duplicate_window_ms) {
        return frame.valid && frame.sequence == sequence && frame.crc == crc &&
               !timed_out(now_us, frame.at_us, duplicate_window_ms);
    }

    std::array<HostRequest, kHostRequestQueue> queue_{};
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    SeenFrame last_kick_{};
    SeenFrame last_dribble_{};
    SeenFrame last_wheel_{};
    SeenFrame last_write_{};
    ReplyFrame write_reply_{};  // the answer to last_write_, resent for a resend
    bool write_reply_ready_ = false;
};

}  // namespace rd::fw
