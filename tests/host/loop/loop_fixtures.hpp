#pragma once
// Inputs for the host loop tests: a synthetic match as the packets a live host would
// receive (4 cameras, 2 x 11 robots, ball, referee, hostile packets, our robots'
// telemetry), logs written from packets, and replays of them.
#include <string>
#include <vector>

#include "rd/loop/host_loop.hpp"
#include "rd/loop/log_source.hpp"

namespace rd::testkit {

inline constexpr std::uint8_t kTeamId = 1;

// Host clock = vision clock + 1000 s + 2 ms network delay.
[[nodiscard]] std::int64_t receive_ns(double t_sent_s);

// `seconds` of the busy match scene as packets in arrival order. With telemetry, robots
// 0..5 report every 50 ms, and a robot of another team id now and then.
[[nodiscard]] std::vector<loop::Packet> match_packets(double seconds, bool telemetry);

[[nodiscard]] std::string temp_path(const std::string& tag);
// gzip when the name ends in .gz; the writer adds the index record.
void write_log(const std::vector<loop::Packet>& packets, const std::string& path);

perception::PipelineConfig pipeline_config();

struct ReplayResult {
    loop::LoopStats stats;
    loop::LogSourceStats source;
    std::vector<std::uint64_t> snapshot_digests;
    std::vector<loop::CommandBatch> batches;  // the controller's, in order
};
// Replays a log through a fresh pipeline and loop (controller may be null).
[[nodiscard]] ReplayResult replay_log(const std::string& path, soccer::Controller* controller);

}  // namespace rd::testkit
