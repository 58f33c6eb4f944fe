#include "link/host_requests.hpp"

namespace rd::fw {

void HostRequests::reset() {
    count_ = 0;
    last_kick_ = last_dribble_ = last_wheel_ = last_write_ = {};
    write_reply_ready_ = false;
}

HostFrameVerdict HostRequests::on_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header,
                                        std::uint16_t crc, const LinkConfig& config, hal::Micros now_us,
                                        LinkCounters& counters) {
    HostRequest r{};
    r.team_id = header.team_id;
    r.sequence = header.sequence;
    codec::DecodeError e = codec::DecodeError::Ok;
    SeenFrame* memory = nullptr;  // kinds whose resends must not act twice
    std::uint32_t* counter = nullptr;
    switch (header.type) {
        case codec::FrameType::BenchKick:
            r.kind = HostRequestKind::BenchKick;
            e = codec::decode_bench_kick(message, r.kick);
            r.robot_id = r.kick.robot_id;
            memory = &last_kick_;
            counter = &counters.bench_kicks;
            break;
        case codec::FrameType::BenchDribble:
            r.kind = HostRequestKind::BenchDribble;
            e = codec::decode_bench_dribble(message, r.dribble);
            r.robot_id = r.dribble.robot_id;
            memory = &last_dribble_;
            counter = &counters.bench_dribbles;
            break;
        case codec::FrameType::BenchWheel:
            r.kind = HostRequestKind::BenchWheel;
            e = codec::decode_bench_wheel(message, r.wheel);
            r.robot_id = r.wheel.robot_id;
            memory = &last_wheel_;
            counter = &counters.bench_wheels;
            break;
        case codec::FrameType::ParamRead: {
            r.kind = HostRequestKind::ParamRead;
            codec::ParamRead read{};
            e = codec::decode_param_read(message, read);
            r.robot_id = read.robot_id;
            r.parameter_id = read.parameter_id;
            counter = &counters.param_reads;
            break;
        }
        default: {  // ParamWrite
            r.kind = HostRequestKind::ParamWrite;
            codec::ParamWrite write{};
            e = codec::decode_param_write(message, write);
            r.robot_id = write.robot_id;
            r.parameter_id = write.parameter_id;
            r.value = write.value;
            memory = &last_write_;
            counter = &counters.param_writes;
            break;
        }
    }
    if (e != codec::DecodeError::Ok) return HostFrameVerdict::Malformed;
    if (r.robot_id != config.robot_id) return HostFrameVerdict::NotAddressed;
    if (memory != nullptr && repeats(*memory, header.sequence, crc, now_us, config.duplicate_window_ms)) {
        ++counters.duplicates;
        return HostFrameVerdict::Addressed;
    }
    if (count_ == kHostRequestQueue) {
        ++counters.requests_dropped;  // not remembered either: the host's resend will be acted on
        return HostFrameVerdict::Addressed;
    }
    queue_[(head_ + count_) % kHostRequestQueue] = r;
    ++count_;
    if (memory != nullptr) *memory = {true, header.sequence, crc, now_us};
    if (memory == &last_write_) write_reply_ready_ = false;
    ++*counter;
    return HostFrameVerdict::Addressed;
}

bool HostRequests::take(HostRequest& out) {
    if (count_ == 0) return false;
    out = queue_[head_];
    head_ = (head_ + 1) % kHostRequestQueue;
    --count_;
    return true;
}

}  // namespace rd::fw
