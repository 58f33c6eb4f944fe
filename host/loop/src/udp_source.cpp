#include "rd/loop/udp_source.hpp"

#include <algorithm>

namespace rd::loop {

Result<SourceStatus, SourceError> UdpSource::take(vision::UdpReceiver& rx, PacketKind kind, Packet& out) {
    auto got = rx.receive(buffer_, 0);
    if (!got) return fail(SourceError::Receive, got.message());
    if (!got.value()) return SourceStatus::Idle;
    out.receive_ns = clock_.now_ns();
    out.kind = kind;
    out.bytes.assign(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(*got.value()));
    out.arrival = Arrival::Last;
    return SourceStatus::Packet;
}

Result<SourceStatus, SourceError> UdpSource::next(Packet& out, int wait_ms) {
    for (int attempt = 0; attempt < 2; ++attempt) {
        // The rest of what one read of the vision socket gave comes first: one arrival.
        if (vision_ahead_.count > 0)
            return take_ahead(vision_, vision_ahead_, ReadAhead::kSlots, PacketKind::Vision, out);
        referee_first_ = !referee_first_;
        for (const bool referee : {referee_first_, !referee_first_}) {
            auto r = referee ? take(referee_, PacketKind::Referee, out)
                             : take_ahead(vision_, vision_ahead_, ReadAhead::kSlots, PacketKind::Vision, out);
            if (!r || r.value() == SourceStatus::Packet) return r;
        }
        if (attempt == 1 || wait_ms <= 0) break;
        const std::array<const vision::UdpReceiver*, 2> sockets{&vision_, &referee_};
        if (!vision::UdpReceiver::wait_any(sockets, wait_ms)) break;
    }
    return SourceStatus::Idle;
}

Result<SourceStatus, SourceError> UdpSource::take_ahead(vision::UdpReceiver& rx, ReadAhead& ahead, std::size_t waiting,
                                                        PacketKind kind, Packet& out) {
    if (ahead.count == 0) {
        if (ahead.slots.empty()) ahead.slots.assign(ReadAhead::kSlots, std::vector<std::uint8_t>(buffer_.size()));
        std::array<std::span<std::uint8_t>, ReadAhead::kSlots> buffers;
        const std::size_t n = std::min(waiting, ReadAhead::kSlots);
        for (std::size_t i = 0; i < n; ++i) buffers[i] = ahead.slots[i];
        auto got = rx.receive_waiting(std::span(buffers).first(n), ahead.sizes);
        if (!got) return fail(SourceError::Receive, got.message());
        ahead.head = 0;
        ahead.count = got.value();
        ahead.read_ns = clock_.now_ns();
        if (ahead.count == 0) return SourceStatus::Idle;
    }
    const auto& slot = ahead.slots[ahead.head];
    out.receive_ns = ahead.read_ns;
    out.kind = kind;
    out.bytes.assign(slot.begin(), slot.begin() + static_cast<std::ptrdiff_t>(ahead.sizes[ahead.head]));
    ++ahead.head;
    --ahead.count;
    out.arrival = ahead.count > 0 ? Arrival::More : Arrival::Last;
    return SourceStatus::Packet;
}

Result<SourceStatus, SourceError> UdpSource::next_waiting(Packet& out, Waiting& waiting, int wait_ms) {
    if (waiting.vision + waiting.referee == 0) return SourceStatus::Idle;
    // As next(): the other socket first this time; the first that holds something.
    referee_first_ = !referee_first_;
    const bool referee = referee_first_ ? waiting.referee > 0 : waiting.vision == 0;
    vision::UdpReceiver& rx = referee ? referee_ : vision_;
    ReadAhead& ahead = referee ? referee_ahead_ : vision_ahead_;
    std::size_t& left = referee ? waiting.referee : waiting.vision;
    const PacketKind kind = referee ? PacketKind::Referee : PacketKind::Vision;
    auto r = take_ahead(rx, ahead, left, kind, out);
    if (r && r.value() != SourceStatus::Packet && wait_ms > 0) {
        const std::array<const vision::UdpReceiver*, 1> socket{&rx};
        if (vision::UdpReceiver::wait_any(socket, wait_ms)) r = take_ahead(rx, ahead, left, kind, out);
    }
    if (r && r.value() == SourceStatus::Packet) {
        --left;
        // All the sender said it sent is one arrival, on both sockets.
        out.arrival = waiting.vision + waiting.referee > 0 ? Arrival::More : Arrival::Last;
    }
    return r;
}

}  // namespace rd::loop
