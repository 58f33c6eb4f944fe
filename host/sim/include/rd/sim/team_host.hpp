#pragma once
// One team's host in the simulator: the same host loop `rd perceive --soccer` runs
// (SSL-Vision and the referee read from UDP sockets, perception, the controller, one
// command frame per tick) with its radio the real one (host/radio's Futaba protocol over
// the serial port of this team's simulated host modem). Time is the simulator's: the
// loop's clock is simulated time, and the simulator hands the loop each datagram it sent
// before it moves on (lockstep), so a match is a function of its seed.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "rd/config/host_config.hpp"
#include "rd/loop/clock.hpp"
#include "rd/loop/host_loop.hpp"
#include "rd/loop/udp_source.hpp"
#include "rd/perception/pipeline.hpp"
#include "rd/radio/modem_radio.hpp"
#include "rd/sim/sim_world.hpp"
#include "rd/vision/udp_receiver.hpp"
#include "rd/world/world_store.hpp"

namespace rd::sim {

// A simulated modem's serial port as the radio sees it (the DTE side, in simulated time).
class FleetPort final : public radio::SerialPort {
   public:
    FleetPort(simboard::DtePort& port, const SimWorld& world) : port_(port), world_(world) {}
    Result<std::size_t, radio::PortError> read(std::span<std::uint8_t> out, int wait_ms) override;
    Result<Ok, radio::PortError> write(std::span<const std::uint8_t> bytes) override;
    [[nodiscard]] std::string describe() const override { return "simulated host modem"; }
    // Hands what the modem's port did not take yet (every millisecond).
    void pump();

   private:
    simboard::DtePort& port_;
    const SimWorld& world_;
    std::vector<std::uint8_t> to_modem_;
};

// Each batch's frame to the radio (the newest waiting one wins, as on the modem).
class RadioSink final : public loop::CommandSink {
   public:
    explicit RadioSink(radio::Radio& radio) : radio_(radio) {}
    [[nodiscard]] Result<Ok, loop::SinkError> send(const loop::CommandBatch& batch) override;

   private:
    radio::Radio& radio_;
};

struct TeamSetup {
    TeamColor color = TeamColor::Yellow;
    config::HostConfig host;  // team colour, radio team id, loop, tracker, soccer settings
    std::unique_ptr<soccer::Controller> controller;
    loop::Recorder* recorder = nullptr;     // --record: this team's loop writes the SSL log
    loop::LoopHooks hooks;                  // per snapshot and per tick (the view's seam)
    world::WorldStore* store = nullptr;     // where the loop publishes its snapshots (the view reads them); null: none
    std::function<void()> between_packets;  // after each batch of datagrams (the view's settings are applied then)
};

enum class TeamError : std::uint8_t { Socket, Lost, Record };

class TeamHost {
   public:
    // Opens its two UDP sockets (unicast, 127.0.0.1, free ports).
    [[nodiscard]] static Result<std::unique_ptr<TeamHost>, TeamError> open(SimWorld& world, TeamSetup setup,
                                                                           const loop::Clock& clock);

    [[nodiscard]] std::uint16_t vision_port() const { return vision_rx_.local_port(); }
    [[nodiscard]] std::uint16_t referee_port() const { return referee_rx_.local_port(); }
    // Takes the datagrams just sent to its sockets (so many of each) and steps the loop with each.
    [[nodiscard]] Result<Ok, TeamError> receive(loop::UdpSource::Waiting sent);
    // Once a millisecond: the radio's bytes both ways; telemetry into the loop.
    [[nodiscard]] Result<Ok, TeamError> poll_radio(std::int64_t now_ns);

    [[nodiscard]] const loop::LoopStats& loop_stats() const { return loop_->stats(); }
    [[nodiscard]] const radio::RadioStats& radio_stats() const { return radio_->stats(); }
    [[nodiscard]] perception::Pipeline& pipeline() { return *pipeline_; }
    [[nodiscard]] TeamColor color() const { return color_; }
    [[nodiscard]] Result<Ok, TeamError> finish();

   private:
    TeamHost(vision::UdpReceiver vision_rx, vision::UdpReceiver referee_rx)
        : vision_rx_(std::move(vision_rx)), referee_rx_(std::move(referee_rx)) {}

    TeamColor color_ = TeamColor::Yellow;
    vision::UdpReceiver vision_rx_;
    vision::UdpReceiver referee_rx_;
    std::unique_ptr<soccer::Controller> controller_;
    std::unique_ptr<perception::Pipeline> pipeline_;
    FleetPort* port_ = nullptr;  // owned by the radio
    std::unique_ptr<radio::ModemRadio> radio_;
    std::unique_ptr<RadioSink> sink_;
    std::unique_ptr<loop::UdpSource> source_;
    std::unique_ptr<loop::HostLoop> loop_;
    const loop::Clock* clock_ = nullptr;
    radio::RadioEvents events_;
    loop::Packet packet_;
    std::function<void()> between_packets_;
};

}  // namespace rd::sim
