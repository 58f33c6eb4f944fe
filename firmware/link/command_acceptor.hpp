#pragma once
// Command acceptance: a command frame (CRC already checked, our team) is accepted
// only if it carries an entry for our robot and its sequence is newer than the last
// accepted one's. While the link is not commanded (failsafe.hpp) any sequence is
// accepted again, so a restarted host (whose sequence starts over) is not locked out.
#include <cstdint>
#include <span>

#include "rd/codec/command_frame.hpp"

namespace rd::fw {

enum class CommandVerdict : std::uint8_t { Accepted = 0, Malformed, Stale, NotAddressed };

class CommandAcceptor {
   public:
    // Forgets the last sequence and any command not yet taken (start-up, a new identity).
    void forget() {
        fresh_ = false;
        have_sequence_ = false;
    }
    // `commanded`: the failsafe's; `last_sequence`: the last accepted frame's.
    [[nodiscard]] CommandVerdict accept(std::span<const std::uint8_t> message, const codec::FrameHeader& header,
                                        std::uint8_t robot_id, bool commanded, std::uint16_t last_sequence) {
        if (codec::decode_command_body(message, header, frame_) != codec::DecodeError::Ok)
            return CommandVerdict::Malformed;
        // Stale check first: an old frame says nothing about our robot now.
        if (have_sequence_ && commanded && !codec::sequence_newer(frame_.sequence, last_sequence)) {
            return CommandVerdict::Stale;
        }
        for (const auto& robot : frame_.active()) {
            if (robot.robot_id != robot_id) continue;
            command_ = robot;
            fresh_ = true;
            have_sequence_ = true;
            return CommandVerdict::Accepted;
        }
        return CommandVerdict::NotAddressed;
    }
    // The sequence of the frame accept() last decoded.
    [[nodiscard]] std::uint16_t sequence() const { return frame_.sequence; }
    // The newest accepted command for our robot, once; false if none since last call.
    [[nodiscard]] bool take(codec::RobotCommand& out) {
        if (!fresh_) return false;
        fresh_ = false;
        out = command_;
        return true;
    }

   private:
    codec::CommandFrame frame_{};  // decode scratch: large, kept out of the stack
    codec::RobotCommand command_{};
    bool fresh_ = false;
    bool have_sequence_ = false;
};

}  // namespace rd::fw
