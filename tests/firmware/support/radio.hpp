#pragma once
// Builds the bytes a robot's modem hands its UART: "RBN" sss lll <frame> CR LF, and
// reads back what the robot sent its modem: "@TBN" ddd lll <frame> CR LF.
#include <cstdint>
#include <cstdio>
#include <span>
#include <vector>

#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/crc16.hpp"

namespace rd::fw::test {

inline std::vector<std::uint8_t> rbn_wrap(const std::vector<std::uint8_t>& message, unsigned source = 0) {
    char head[16];
    std::snprintf(head, sizeof head, "RBN%03u%03u", source, static_cast<unsigned>(message.size()));
    std::vector<std::uint8_t> out;
    out.reserve(9 + message.size() + 2);
    for (int i = 0; i < 9; ++i) out.push_back(static_cast<std::uint8_t>(head[i]));
    for (auto b : message) out.push_back(b);  // (vector::insert trips GCC 12's -Warray-bounds here)
    out.push_back('\r');
    out.push_back('\n');
    return out;
}

inline std::vector<std::uint8_t> command_bytes(const codec::CommandFrame& frame) {
    std::vector<std::uint8_t> buf(codec::kMaxCommandFrameBytes);
    const auto r = codec::encode_command(frame, buf);
    buf.resize(r.error == codec::EncodeError::Ok ? r.size : 0);
    return buf;
}

// One command frame for one robot.
inline codec::CommandFrame one_robot_frame(std::uint8_t team, std::uint16_t sequence, const codec::RobotCommand& c) {
    codec::CommandFrame f{};
    f.team_id = team;
    f.sequence = sequence;
    f.robot_count = 1;
    f.robots[0] = c;
    return f;
}

// The encoded bytes of one bench or parameter frame (empty if the encoder refused it).
template <typename Frame, typename Encode>
std::vector<std::uint8_t> frame_bytes(const Frame& frame, Encode encode) {
    std::vector<std::uint8_t> buf(32);
    const auto r = encode(frame, std::span<std::uint8_t>(buf));
    buf.resize(r.error == codec::EncodeError::Ok ? r.size : 0);
    return buf;
}
inline std::vector<std::uint8_t> bench_kick_bytes(const codec::BenchKick& f) {
    return frame_bytes(f, codec::encode_bench_kick);
}
inline std::vector<std::uint8_t> bench_dribble_bytes(const codec::BenchDribble& f) {
    return frame_bytes(f, codec::encode_bench_dribble);
}
inline std::vector<std::uint8_t> param_read_bytes(const codec::ParamRead& f) {
    return frame_bytes(f, codec::encode_param_read);
}
inline std::vector<std::uint8_t> param_write_bytes(const codec::ParamWrite& f) {
    return frame_bytes(f, codec::encode_param_write);
}

// Rewrites a frame's CRC after the test changed its bytes (to reach the body decoder).
inline void fix_crc(std::vector<std::uint8_t>& frame) {
    const std::size_t n = frame.size();
    const auto crc = codec::crc16_ccitt_false(std::span<const std::uint8_t>(frame).first(n - 2));
    frame[n - 2] = static_cast<std::uint8_t>(crc >> 8);
    frame[n - 1] = static_cast<std::uint8_t>(crc);
}

// The messages of the "@TBN" packets in what the robot wrote to its modem, in order
// (parsing stops at the first byte that does not start a well-formed packet).
inline std::vector<std::vector<std::uint8_t>> tbn_messages(std::span<const std::uint8_t> tx) {
    std::vector<std::vector<std::uint8_t>> out;
    std::size_t i = 0;
    const auto digits = [&](std::size_t at) {
        unsigned v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = v * 10u + static_cast<unsigned>(tx[at + k] - '0');
        return v;
    };
    while (i + 12 <= tx.size() && tx[i] == '@' && tx[i + 1] == 'T' && tx[i + 2] == 'B' && tx[i + 3] == 'N') {
        const std::size_t len = digits(i + 7);
        if (i + 10 + len + 2 > tx.size()) break;
        out.emplace_back(tx.begin() + static_cast<std::ptrdiff_t>(i + 10),
                         tx.begin() + static_cast<std::ptrdiff_t>(i + 10 + len));
        i += 10 + len + 2;
    }
    return out;
}

// Every ParamValue frame the robot sent, decoded (frames that do not decode are left out).
inline std::vector<codec::ParamValue> param_values(std::span<const std::uint8_t> tx) {
    std::vector<codec::ParamValue> out;
    for (const auto& m : tbn_messages(tx)) {
        codec::ParamValue v{};
        if (codec::decode_param_value(m, v) == codec::DecodeError::Ok) out.push_back(v);
    }
    return out;
}

}  // namespace rd::fw::test
