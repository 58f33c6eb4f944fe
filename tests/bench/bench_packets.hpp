#pragma once
// The benchmarks' match: 2 x 11 robots and a ball seen by 4 cameras over the quadrants,
// one SSL-Vision packet per camera frame, for `seconds` of play.
#include <vector>

#include "rd/loop/packet.hpp"
#include "rd/vision/encode.hpp"
#include "synthetic.hpp"

namespace rd::bench {

inline std::vector<loop::Packet> match_packets(double seconds) {
    std::vector<loop::Packet> out;
    const auto ms = testkit::observe(testkit::match_scene, testkit::quadrant_cameras(), {}, 0.0, seconds);
    for (const auto& m : ms) {
        vision::VisionPacket p;
        p.detection = m.frame;
        out.push_back({static_cast<std::int64_t>((m.frame.t_sent_s + 1000.0) * 1e9), loop::PacketKind::Vision,
                       vision::encode_vision(p)});
    }
    return out;
}

}  // namespace rd::bench
