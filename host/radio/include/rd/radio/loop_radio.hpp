#pragma once
// The radio in the live host loop: the loop's command batches go to the robots through a
// RadioThread (a CommandSink: one broadcast command frame per batch, the newest waiting
// one wins), and the telemetry frames the robots send come back as the loop's Telemetry
// packets (a PacketSource), stamped with the loop's clock, so the pipeline publishes them
// in the world snapshots; so do another simulator's reports on our robots (GrsimStatus,
// RobotFeedback packets). A batch is refused while the transport is down (a USB modem
// unplugged), so the loop does not feed latency compensation a command nobody got.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rd/loop/clock.hpp"
#include "rd/loop/command_sink.hpp"
#include "rd/loop/queue_source.hpp"
#include "rd/radio/radio_thread.hpp"

namespace rd::radio {

struct LoopRadioStats {
    std::uint64_t batches_sent = 0;       // handed to the radio thread
    std::uint64_t batches_refused = 0;    // the transport was down
    std::uint64_t telemetry = 0;          // telemetry frames passed to the loop
    std::uint64_t telemetry_dropped = 0;  // the loop's queue was full (telemetry or simulator reports)
    std::uint64_t simulator_reports = 0;  // grSim robot status / robot feedback messages passed to the loop
    std::uint64_t other_frames = 0;       // frames that are not telemetry (late bench or flash answers), or damaged
    RadioStats radio;
};

class LoopRadio final : public loop::CommandSink {
   public:
    LoopRadio(std::unique_ptr<Radio> radio, const loop::Clock& clock, std::size_t telemetry_capacity = 1024);

    [[nodiscard]] Result<Ok, loop::SinkError> send(const loop::CommandBatch& batch) override;
    // The robots' telemetry, for the loop (with the other sources in a MultiSource).
    [[nodiscard]] loop::PacketSource& telemetry() { return telemetry_; }
    [[nodiscard]] LoopRadioStats stats() const;
    // The transport went away, came back, failed: lines for the operator.
    [[nodiscard]] std::vector<std::string> take_notices() { return thread_.take_notices(); }
    [[nodiscard]] std::string describe() const { return thread_.describe(); }

   private:
    void on_frame(const ReceivedFrame& frame);

    loop::QueueSource telemetry_;
    std::atomic<std::uint64_t> batches_sent_{0};
    std::atomic<std::uint64_t> batches_refused_{0};
    std::atomic<std::uint64_t> telemetry_count_{0};
    std::atomic<std::uint64_t> simulator_reports_{0};
    std::atomic<std::uint64_t> other_frames_{0};
    RadioThread thread_;  // last: its thread stops before the rest goes
};

}  // namespace rd::radio
