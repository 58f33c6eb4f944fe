#include "rd/sim/team_host.hpp"

#include "rd/loop/settings.hpp"

namespace rd::sim {

namespace {

constexpr int kDatagramWaitMs = 2000;  // loopback delivers at once; this only catches a lost one

}  // namespace

Result<std::size_t, radio::PortError> FleetPort::read(std::span<std::uint8_t> out, int /*wait_ms*/) {
    // The simulator owns time: what the modem has now, no waiting.
    return port_.dte_read(out, static_cast<simboard::Nanos>(world_.now_ns()));
}

Result<Ok, radio::PortError> FleetPort::write(std::span<const std::uint8_t> bytes) {
    to_modem_.insert(to_modem_.end(), bytes.begin(), bytes.end());
    pump();
    return Ok{};
}

void FleetPort::pump() {
    if (to_modem_.empty()) return;
    const std::size_t taken = port_.dte_write(to_modem_, static_cast<simboard::Nanos>(world_.now_ns()));
    to_modem_.erase(to_modem_.begin(), to_modem_.begin() + static_cast<std::ptrdiff_t>(taken));
}

Result<Ok, loop::SinkError> RadioSink::send(const loop::CommandBatch& batch) {
    (void)radio_.send_command(batch.encoded());
    return Ok{};
}

Result<std::unique_ptr<TeamHost>, TeamError> TeamHost::open(SimWorld& world, TeamSetup setup,
                                                            const loop::Clock& clock) {
    auto vision_rx = vision::UdpReceiver::open({"", 0, "127.0.0.1"});
    if (!vision_rx) return fail(TeamError::Socket, "vision socket: " + vision_rx.message());
    auto referee_rx = vision::UdpReceiver::open({"", 0, "127.0.0.1"});
    if (!referee_rx) return fail(TeamError::Socket, "referee socket: " + referee_rx.message());
    std::unique_ptr<TeamHost> t(new TeamHost(std::move(vision_rx.value()), std::move(referee_rx.value())));
    t->color_ = setup.color;
    t->clock_ = &clock;
    t->between_packets_ = std::move(setup.between_packets);
    t->controller_ = std::move(setup.controller);
    t->pipeline_ = std::make_unique<perception::Pipeline>(loop::pipeline_config(setup.host));
    auto port = std::make_unique<FleetPort>(world.host_port(setup.color), world);
    t->port_ = port.get();
    radio::ModemRadioConfig rc;
    rc.modem.baud_rate = world.config().baud;
    t->radio_ = std::make_unique<radio::ModemRadio>(std::move(port), rc);
    t->sink_ = std::make_unique<RadioSink>(*t->radio_);
    t->source_ = std::make_unique<loop::UdpSource>(t->vision_rx_, t->referee_rx_, clock);
    loop::LoopConfig lc = loop::loop_config(setup.host);
    lc.digest_snapshots = false;  // a match's result does not report it
    t->loop_ = std::make_unique<loop::HostLoop>(
        loop::LoopParts{*t->pipeline_, clock, t->controller_.get(), t->sink_.get(), setup.recorder, setup.store}, lc,
        std::move(setup.hooks));
    return t;
}

Result<Ok, TeamError> TeamHost::receive(loop::UdpSource::Waiting sent) {
    while (sent.vision + sent.referee > 0) {
        auto r = source_->next_waiting(packet_, sent, kDatagramWaitMs);
        if (!r) return fail(TeamError::Lost, "receive: " + r.message());
        if (r.value() != loop::SourceStatus::Packet)
            return fail(TeamError::Lost, "a datagram the simulator sent did not arrive within 2 s");
        if (auto s = loop_->step(packet_); !s) return fail(TeamError::Record, "recording: " + s.message());
    }
    if (between_packets_) between_packets_();
    return Ok{};
}

Result<Ok, TeamError> TeamHost::finish() {
    if (auto s = loop_->finish(); !s) return fail(TeamError::Record, "recording: " + s.message());
    return Ok{};
}

Result<Ok, TeamError> TeamHost::poll_radio(std::int64_t now_ns) {
    port_->pump();
    events_.clear();
    (void)radio_->poll(now_ns, 0, events_);
    for (const radio::ReceivedFrame& f : events_.frames) {
        packet_.receive_ns = clock_->now_ns();
        packet_.kind = loop::PacketKind::Telemetry;
        packet_.bytes = f.bytes;
        packet_.arrival = loop::Arrival::Last;
        if (auto s = loop_->step(packet_); !s) return fail(TeamError::Record, "recording: " + s.message());
    }
    return Ok{};
}

}  // namespace rd::sim
