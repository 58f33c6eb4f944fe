#pragma once
// Estimates + referee + geometry -> Snapshot. Pure: same inputs, same snapshot.
#include <optional>
#include <span>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/tracker/estimates.hpp"
#include "rd/vision/types.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::world {

// A telemetry frame of one of our robots, as it arrived (host clock).
struct TelemetryReport {
    std::int64_t receive_ns = 0;
    codec::Telemetry frame;
};

// What the simulator our robots play on last said of one of them (host clock): the newest
// ball contact it reported and the newest kick it saw, each kept until it says otherwise.
struct SimulatorReportState {
    std::int64_t receive_ns = 0;  // the newest report
    std::optional<bool> ball_contact;
    std::optional<codec::KickKind> last_kick;
    std::int64_t last_kick_ns = 0;
};

struct SnapshotInputs {
    std::uint64_t sequence = 0;
    std::int64_t receive_ns = 0;
    double t_capture_s = 0.0;
    const tracker::Estimates* estimates = nullptr;  // predicted to the snapshot time
    vision::FieldGeometry field;
    referee::GameState game;
    const referee::RefereeMessage* referee = nullptr;  // may be null: no game controller yet
    vision::TeamColor our_color = vision::TeamColor::Yellow;
    bool our_goal_on_positive_x = false;  // used until the referee says which half is ours
    std::shared_ptr<const std::vector<vision::CameraInfo>> cameras;
    std::optional<vision::BallModels> ball_models;
    vision::VisionSource vision_source = vision::VisionSource::Unknown;
    std::span<const std::optional<TelemetryReport>> telemetry;       // indexed by robot id; empty: none
    std::span<const std::optional<SimulatorReportState>> simulator;  // likewise; a robot's own report first
    // The field markings rotated into the team frame, for a flipped snapshot (computed once
    // per geometry by the caller); null: computed here.
    std::shared_ptr<const vision::FieldMarkings> flipped_markings;
    const vision::DetectionFrame* detection = nullptr;  // the camera frame; null: none
};

// The referee's game events in the team frame.
[[nodiscard]] std::vector<GameEvent> team_frame_events(const std::vector<referee::GameEvent>& events, bool flipped,
                                                       vision::TeamColor our_color);

// Our goal is at +x in the vision frame? The referee decides when it says so.
[[nodiscard]] bool our_goal_on_positive_x(const SnapshotInputs& in);
[[nodiscard]] Snapshot build_snapshot(const SnapshotInputs& in);

}  // namespace rd::world
