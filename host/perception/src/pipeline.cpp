#include "rd/perception/pipeline.hpp"

#include "rd/tracker/prediction.hpp"
#include "rd/world/build_snapshot.hpp"
#include "rd/world/team_frame.hpp"

namespace rd::perception {

namespace {

constexpr double kNsToS = 1e-9;

std::optional<Eigen::Vector2d> ball_position(const std::optional<tracker::BallEstimate>& ball) {
    if (!ball) return std::nullopt;
    return ball->pos_m;
}

}  // namespace

Pipeline::Pipeline(const PipelineConfig& config) : config_(config), tracker_(config.tracker) {}

std::shared_ptr<const world::Snapshot> Pipeline::on_vision(std::int64_t receive_ns, std::span<const std::uint8_t> bytes,
                                                           vision::Format format) {
    if (!take_vision(receive_ns, bytes, format)) return nullptr;
    return snapshot();
}

bool Pipeline::take_vision(std::int64_t receive_ns, std::span<const std::uint8_t> bytes, vision::Format format) {
    auto packet = vision::decode_vision(bytes, &stats_.vision.dropped, format);
    if (!packet) {
        stats_.vision.count(packet.error());
        return false;
    }
    stats_.vision.count_accepted(packet.value());
    if (packet.value().source != vision::VisionSource::Unknown) vision_source_ = packet.value().source;
    if (packet.value().geometry) on_geometry(packet.value());
    if (!packet.value().detection) return false;
    const vision::DetectionFrame& frame = *packet.value().detection;
    tracker_.process(frame);
    vision_minus_host_s_ = frame.t_sent_s - static_cast<double>(receive_ns) * kNsToS;
    game_ = referee::on_ball(game_, ball_position(tracker_.ball_estimate()));
    ++stats_.snapshots;
    taken_ = Taken{std::move(packet.value()), receive_ns, sequence_++};
    return true;
}

std::shared_ptr<const world::Snapshot> Pipeline::snapshot() {
    if (!taken_) return nullptr;
    const vision::DetectionFrame& frame = *taken_->packet.detection;
    const tracker::Estimates now = tracker_.estimates();
    // The next command leaves about now and acts command_latency_s later.
    const auto& latency = config_.tracker.latency;
    const double t_target = frame.t_sent_s + latency.network_latency_s + latency.command_latency_s;
    const tracker::Estimates ahead =
        tracker::predict_ahead(now, t_target, config_.our_color, commands_, config_.tracker);

    world::SnapshotInputs in;
    in.sequence = taken_->sequence;
    in.receive_ns = taken_->receive_ns;
    in.t_capture_s = tracker_.latest_s();
    in.estimates = &ahead;
    in.field = field_;
    in.game = game_;
    in.referee = referee_ ? &*referee_ : nullptr;
    in.our_color = config_.our_color;
    in.our_goal_on_positive_x = config_.our_goal_on_positive_x;
    in.cameras = cameras_;
    in.ball_models = ball_models_;
    in.vision_source = vision_source_;
    in.telemetry = telemetry_;
    in.simulator = simulator_;
    in.flipped_markings = flipped_markings_;
    in.detection = &frame;
    return std::make_shared<const world::Snapshot>(world::build_snapshot(in));
}

void Pipeline::on_referee(std::int64_t /*receive_ns: the message carries its own time*/,
                          std::span<const std::uint8_t> bytes) {
    auto message = referee::decode_referee(bytes);
    if (!message) {
        ++stats_.referee_refused;
        return;
    }
    ++stats_.referee_accepted;
    if (message.value().unknown.any()) ++stats_.referee_unknown_values;
    game_ = referee::on_referee(game_, message.value(), ball_position(tracker_.ball_estimate()));
    referee_ = std::move(message.value());
}

void Pipeline::on_geometry(const vision::VisionPacket& packet) {
    field_ = *packet.geometry;
    cameras_ = std::make_shared<const std::vector<vision::CameraInfo>>(packet.cameras);
    ball_models_ = packet.ball_models;
    tracker_.set_geometry(field_, packet.ball_models, packet.cameras);
    flipped_markings_ = field_.markings
                            ? std::make_shared<const vision::FieldMarkings>(world::rotated_markings(*field_.markings))
                            : nullptr;
}

void Pipeline::on_commands(std::int64_t sent_ns, const codec::CommandFrame& sent) {
    // Without a vision frame there is no clock to put the commands on, and nothing to predict.
    if (!vision_minus_host_s_) {
        stats_.commands_refused += sent.robot_count;
        return;
    }
    const double t_sent_s = static_cast<double>(sent_ns) * kNsToS + *vision_minus_host_s_;
    for (const codec::RobotCommand& c : sent.active()) {
        const tracker::SentCommand s{t_sent_s, c.vx_mps, c.vy_mps, c.omega_radps};
        if (!commands_.record(c.robot_id, s)) ++stats_.commands_refused;
    }
}

void Pipeline::set_our_color(vision::TeamColor color) {
    if (color == config_.our_color) return;
    config_.our_color = color;
    // The commands sent were for the other colour's robots: they must not move these.
    commands_ = tracker::CommandHistory{};
}

void Pipeline::on_telemetry(std::int64_t receive_ns, const codec::Telemetry& telemetry) {
    if (telemetry.robot_id >= telemetry_.size()) {
        ++stats_.telemetry_refused;
        return;
    }
    ++stats_.telemetry_accepted;
    telemetry_[telemetry.robot_id] = world::TelemetryReport{receive_ns, telemetry};
}

void Pipeline::on_simulator_reports(std::int64_t receive_ns, std::span<const SimulatorReport> reports) {
    for (const SimulatorReport& r : reports) {
        if (r.robot_id >= simulator_.size()) {  // the decoder refuses them; a caller might not use it
            ++stats_.simulator_reports_refused;
            continue;
        }
        ++stats_.simulator_reports_accepted;
        auto& state = simulator_[r.robot_id];
        if (!state) state.emplace();
        state->receive_ns = receive_ns;
        if (r.ball_contact) state->ball_contact = r.ball_contact;
        if (r.kick) {
            state->last_kick = r.kick;
            state->last_kick_ns = receive_ns;
        }
    }
}

}  // namespace rd::perception
