#pragma once
// One simulated match: the field (SimWorld), SSL-Vision (VisionEmitter) and the game
// controller on UDP to both teams' hosts (TeamHost), each team's radio to its own robots,
// the statistics. Lockstep on simulated time, one millisecond at a time:
//   world step -> game controller -> vision frame / referee message due? -> sent over UDP
//   to each team's sockets -> each team's loop takes exactly those datagrams -> each
//   team's radio moves its bytes (commands out, telemetry in).
// The hosts therefore see every packet at its simulated arrival time, whatever the
// machine's load: the same seed gives the same match. --speed N paces it to N times
// real time (0: as fast as it goes). A MatchControl (match_control.hpp) may hold it, step
// it a vision frame at a time, change its pace and put the ball or a robot somewhere.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rd/sim/control_ports.hpp"
#include "rd/sim/match_control.hpp"
#include "rd/sim/match_stats.hpp"
#include "rd/sim/side_worker.hpp"
#include "rd/sim/team_host.hpp"
#include "rd/sim/udp_sender.hpp"
#include "rd/sim/vision_emitter.hpp"

namespace rd::sim {

inline constexpr double kEpoch_s = 1767225600.0;  // 2026-01-01T00:00:00Z: simulated time 0

struct LinkCut {
    TeamColor team = TeamColor::Yellow;
    std::uint8_t robot_id = 0;
    double at_s = 0.0;
};

struct CutResult {
    LinkCut cut;
    double speed_at_cut_mps = 0.0;
    std::optional<double> failsafe_after_s;  // the firmware's link state went Lost
    double speed_at_failsafe_mps = 0.0;
    double setpoint_at_failsafe_mps = 0.0;        // the firmware's, which its brake ramps down
    std::optional<double> setpoint_zero_after_s;  // the firmware's velocity setpoint reached zero
    std::optional<double> stopped_after_s;        // the body below 0.05 m/s (after the failsafe)
};

struct MatchConfig {
    WorldConfig world{};
    VisionConfig vision{};
    GameConfig game{};
    double duration_s = 300.0;                 // simulated: both halves, half time and the kickoffs' preparation
    double speed = 0.0;                        // x real time; 0: as fast as possible
    std::vector<std::string> publish_vision;   // HOST:PORT each, e.g. 224.5.23.2:10020
    std::vector<std::string> publish_referee;  // e.g. 224.5.23.1:11003
    std::vector<LinkCut> cuts;
    double progress_every_s = 10.0;
    // By TeamColor: the team's robots take other teams' software's commands (control
    // ports) and no host of ours plays it. The latency team must not be external.
    std::array<bool, 2> external{};
    std::optional<ControlPortsConfig> control_ports;  // listen for other teams' software
    // The two teams' host loops on two threads (the same match either way, byte for byte).
    bool parallel_teams = true;
};

struct LatencySample {
    double capture_to_host_ms = 0.0;  // vision latency (capture -> the host has the frame)
    double host_to_robot_ms = 0.0;    // command out -> the robot's firmware has decoded it
    double to_wheels_ms = 0.0;        // capture -> the wheels act (the tick after the decode)
};

struct LatencySummary {
    std::size_t samples = 0;
    LatencySample mean{};
    double to_wheels_p95_ms = 0.0;
    double host_wall_us_per_frame = 0.0;  // real compute in the host loops per vision frame (both teams)
};

struct MatchResult {
    std::array<TeamStats, 2> teams{};  // by TeamColor
    double simulated_s = 0.0;
    double wall_s = 0.0;
    std::vector<CutResult> cuts;
    LatencySummary latency;  // of the team `latency_team`
    std::array<std::uint64_t, 2> command_digest{};
    std::array<std::uint64_t, 2> snapshots{};
    ControlStats control;  // the control ports' datagrams (when they listened)
    RemoteStats remote;
};

struct Progress {
    double t_s = 0.0;
    double wall_s = 0.0;
    std::uint32_t yellow = 0;
    std::uint32_t blue = 0;
    referee::Stage stage = referee::Stage::NormalFirstHalfPre;
    referee::Command command = referee::Command::Halt;
};

// Halves of a match of `duration_s` (what is left after half time and the kickoffs).
[[nodiscard]] GameConfig game_for_duration(double duration_s, GameConfig base = {});

enum class MatchError : std::uint8_t { Setup, Run };

class Match {
   public:
    // setups by TeamColor (yellow, blue); an external team's setup is not used.
    [[nodiscard]] static Result<std::unique_ptr<Match>, MatchError> create(const MatchConfig& config,
                                                                           std::array<TeamSetup, 2> setups,
                                                                           TeamColor latency_team);
    // To its end, or until `control` stops it (null: nobody steers; its speed is the config's).
    [[nodiscard]] Result<MatchResult, MatchError> run(const std::function<void(const Progress&)>& progress = {},
                                                      MatchControl* control = nullptr);

    [[nodiscard]] SimWorld& world() { return *world_; }
    // Null unless config.control_ports.
    [[nodiscard]] ControlPorts* control_ports() { return ports_.get(); }
    [[nodiscard]] perception::Pipeline& pipeline(TeamColor team) {
        return teams_[static_cast<std::size_t>(team)]->pipeline();
    }

   private:
    explicit Match(const MatchConfig& config);
    // Simulated time against the wall clock from an anchor, anchored again when the speed
    // changes or the match was held (its time stood still while the wall's went on).
    struct Pace {
        std::chrono::steady_clock::time_point wall;
        std::int64_t sim_ns = 0;
        double speed = 0.0;
    };

    void place_start();
    // Before each millisecond: the placements asked for, then held while the control says.
    void steer(MatchControl& control, Pace& pace);
    void place(const Placement& p);
    // Vision frames captured and not yet delivered (each camera's packets arrive together).
    [[nodiscard]] std::size_t captures_in_flight() const;
    void keep_pace(Pace& pace, double speed, std::int64_t now_ns) const;
    [[nodiscard]] Result<Ok, MatchError> deliver(std::int64_t now_ns);
    // When the frame after the one delivered now (the first `due` pending) reaches the teams, in wall time.
    [[nodiscard]] SideWorker::Clock::time_point next_frame_expected(std::size_t due, SideWorker::Clock::time_point now);
    void watch_latency(std::int64_t now_ns);
    [[nodiscard]] const std::vector<TruthRobot>& truth();
    void serve_remote(std::span<const KickRecord> kicks);

    struct Sent {
        std::uint16_t sequence = 0;
        std::int64_t capture_ns = 0;
        std::int64_t delivered_ns = 0;
    };

    MatchConfig config_;
    std::unique_ptr<SimWorld> world_;
    std::unique_ptr<VisionEmitter> vision_;
    std::unique_ptr<GameController> gc_;
    std::unique_ptr<MatchStats> stats_;
    loop::ManualClock clock_;
    std::array<std::unique_ptr<TeamHost>, 2> teams_;
    std::array<std::vector<UdpSender>, 2> vision_out_;  // per team: its socket
    std::array<std::vector<UdpSender>, 2> referee_out_;
    std::vector<UdpSender> publish_vision_;
    std::vector<UdpSender> publish_referee_;
    std::vector<OutgoingPacket> vision_pending_;
    // deliver()'s: the datagrams due now (the frames', the referee message if one is due).
    std::vector<std::span<const std::uint8_t>> vision_due_;
    std::vector<std::span<const std::uint8_t>> referee_due_;
    std::vector<std::uint8_t> referee_message_;
    std::vector<OutgoingPacket> out_;
    std::vector<TruthRobot> truth_;
    std::vector<KickRecord> kicks_;         // this millisecond's
    std::vector<std::uint8_t> link_state_;  // per robot, team-major
    std::vector<CutResult> cuts_;
    TeamColor latency_team_ = TeamColor::Yellow;
    std::vector<Sent> sent_;  // batches waiting for the robot to decode them
    std::vector<LatencySample> latency_;
    double host_wall_s_ = 0.0;
    std::uint64_t frames_ = 0;
    MatchControl* control_ = nullptr;  // run()'s, told of each vision frame delivered
    std::unique_ptr<RemoteDriver> remote_;
    std::unique_ptr<ControlPorts> ports_;
    std::vector<std::uint8_t> drain_;   // an external team's host modem's telemetry, read to nobody
    std::unique_ptr<SideWorker> side_;  // the blue team's loop beside the yellow one's (parallel_teams)
    std::int64_t last_frame_ns_ = 0;    // the last frame handed to side_, simulated and wall time
    SideWorker::Clock::time_point last_frame_wall_{};
};

}  // namespace rd::sim
