#pragma once
// Vision and referee packets in, one world snapshot per vision frame out: decode,
// track, game state, latency compensation, team frame, our robots' telemetry. The same
// object runs live, in replay and in the simulator (host/loop drives it); it is a
// function of its inputs (packets, their receive times, the commands sent and when,
// the telemetry received), so a recorded log replays to the same snapshots.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "rd/codec/command_frame.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/perception/simulator_feedback.hpp"
#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/tracker/command_history.hpp"
#include "rd/tracker/tracker.hpp"
#include "rd/vision/decode.hpp"
#include "rd/world/build_snapshot.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::perception {

struct PipelineConfig {
    tracker::TrackerConfig tracker;
    vision::TeamColor our_color = vision::TeamColor::Yellow;
    bool our_goal_on_positive_x = false;  // until the referee tells
};

struct PipelineStats {
    vision::VisionStats vision;
    std::uint64_t referee_accepted = 0;
    std::uint64_t referee_refused = 0;
    std::uint64_t referee_unknown_values = 0;  // messages with a command, stage, ... this build does not know
    std::uint64_t commands_refused = 0;        // robot commands the latency compensation could not use
    std::uint64_t telemetry_accepted = 0;
    std::uint64_t telemetry_refused = 0;
    std::uint64_t simulator_reports_accepted = 0;  // robots another simulator reported on
    std::uint64_t simulator_reports_refused = 0;
    std::uint64_t snapshots = 0;
};

class Pipeline {
   public:
    explicit Pipeline(const PipelineConfig& config = {});

    // A snapshot for a detection frame; null for geometry-only or refused packets.
    std::shared_ptr<const world::Snapshot> on_vision(std::int64_t receive_ns, std::span<const std::uint8_t> bytes,
                                                     vision::Format format = vision::Format::Current);
    // The same in two steps, for a caller that needs few of the snapshots (a loop ticking
    // once per frame of several cameras' packets): take the packet (true: it held a
    // detection frame), then, when one is wanted, the snapshot of all taken so far, named
    // by the latest detection frame (null before the first).
    [[nodiscard]] bool take_vision(std::int64_t receive_ns, std::span<const std::uint8_t> bytes,
                                   vision::Format format = vision::Format::Current);
    [[nodiscard]] std::shared_ptr<const world::Snapshot> snapshot();
    void on_referee(std::int64_t receive_ns, std::span<const std::uint8_t> bytes);
    // The command frame just sent to our robots (one broadcast batch, as the robots decode
    // it), and when it left (host clock): their velocities drive the latency compensation.
    void on_commands(std::int64_t sent_ns, const codec::CommandFrame& sent);
    // A telemetry frame from one of our robots; the newest per robot goes into every snapshot.
    void on_telemetry(std::int64_t receive_ns, const codec::Telemetry& telemetry);
    // What the simulator our robots play on said of them (simulator_feedback.hpp); each
    // robot's newest ball contact and kick go into every snapshot, as its telemetry.
    void on_simulator_reports(std::int64_t receive_ns, std::span<const SimulatorReport> reports);

    // Our team colour from the next snapshot on (the view's setting). Call between packets.
    void set_our_color(vision::TeamColor color);
    [[nodiscard]] vision::TeamColor our_color() const { return config_.our_color; }

    [[nodiscard]] const PipelineStats& stats() const { return stats_; }
    [[nodiscard]] const tracker::Tracker& tracker() const { return tracker_; }

   private:
    void on_geometry(const vision::VisionPacket& packet);

    PipelineConfig config_;
    tracker::Tracker tracker_;
    tracker::CommandHistory commands_;
    vision::FieldGeometry field_;
    std::shared_ptr<const vision::FieldMarkings> flipped_markings_;  // field_'s, in a flipped team frame
    std::shared_ptr<const std::vector<vision::CameraInfo>> cameras_;
    std::optional<vision::BallModels> ball_models_;
    vision::VisionSource vision_source_ = vision::VisionSource::Unknown;
    referee::GameState game_;
    std::optional<referee::RefereeMessage> referee_;
    std::optional<double> vision_minus_host_s_;  // clock offset, from the latest frame
    std::array<std::optional<world::TelemetryReport>, tracker::kRobotIds> telemetry_;
    std::array<std::optional<world::SimulatorReportState>, tracker::kRobotIds> simulator_;
    std::uint64_t sequence_ = 0;
    // The latest detection frame take_vision() took, for snapshot().
    struct Taken {
        vision::VisionPacket packet;
        std::int64_t receive_ns = 0;
        std::uint64_t sequence = 0;
    };
    std::optional<Taken> taken_;
    PipelineStats stats_;
};

}  // namespace rd::perception
