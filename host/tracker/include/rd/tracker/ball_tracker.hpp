#pragma once
// The ball track around a BallFilter: gating, kicks, bounces nobody predicted, balls
// that vanish and turn up elsewhere, births.
//
// A detection inside the track's gate is fused. One outside it that the ball could
// have reached (max_speed since it was last seen) starts a challenger at once: a new
// filter at the detection, its velocity from the jump (zero after a long gap), sliding
// if it was kicked from rest. The challenger is the output from its first detection
// (a kick is followed within a frame instead of confirmed for several), replaces the
// track after confirm_updates more, and is dropped if the next detection fits the old
// track instead (a single near outlier costs a frame) or none comes in time. A lone
// detection beyond any reach changes nothing. Without a track, a challenger that gets
// one more consistent detection is born.
//
// A ball at rest at a robot may be kicked: there a smaller jump (kick_gate_sigma) is
// fused as usual but also starts a challenger, shown at once if the jump points away
// from the robot (as a kick would), else hidden until the next detection agrees with it.
// A still smaller jump away from the robot (2 sigma) starts a hidden one too: if the next
// detection shows a kick, the kick's fit has this first instant of it. A kick's challenger
// starts at the middle of the speeds it can have (from the least that takes the ball from
// the last detection that showed it lying to this one, up to the fastest kick): until the
// next detection, which may be 12 ms away, it errs least that way. Another camera's view of
// the same instant goes to a shown kick's challenger when it explains it better than the
// ball lying (taken for the ball lying it ended the kick), and what followed the ball lying
// without becoming a kick joins the detections of it lying.
//
// A kick from the robot the ball lay at is fitted along that robot's heading (kick_fit.hpp).
//
// The decelerations the filters learn outlive the tracks: the carpet stays the same.
//
// A kick from rest (kick_fit.hpp): for its first 40 ms the kick's track is the fit of a
// kick to the detections of the ball lying (the last 0.1 s) and those since, from any
// camera by capture time, once they show it at two instants; its spin is what the friction
// gave it since the fitted kick.
//
// Chips (ball_flight.hpp): the detections since a kick from rest are kept; once a flight
// explains them much better than a ball on the floor, the flight is the output, refitted
// with every detection that fits it, hop after hop (each hop's start predicted from the
// last), until the hops are too low to matter and a ground track takes over where the
// last one lands. Without camera positions in the geometry no chip is recognised.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "rd/tracker/ball_filter.hpp"
#include "rd/tracker/ball_flight.hpp"
#include "rd/tracker/estimates.hpp"
#include "rd/tracker/kick_fit.hpp"
#include "rd/vision/types.hpp"

namespace rd::tracker {

struct BallTrackerStats {
    std::uint64_t updates = 0;
    std::uint64_t rejected = 0;    // detections outside every gate and reach
    std::uint64_t challenges = 0;  // challengers started (kicks, unmodelled bounces, reappearances)
    std::uint64_t reinits = 0;     // challengers that became the track (and births)
    std::uint64_t chips = 0;       // flights recognised
};

class BallTracker {
   public:
    explicit BallTracker(const BallConfig& config);

    // robots: where the robots are at the frame time (the ball bounces off them).
    void process(const vision::DetectionFrame& frame, std::span<const Obstacle> robots = {});
    // Walls from the field; decelerations, switch and hops from the vision's ball models;
    // the cameras' positions (for chips).
    void set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models,
                      std::span<const vision::CameraInfo> cameras = {});
    // The estimate at t_s (>= the last frame time), or nullopt without a live track.
    [[nodiscard]] std::optional<BallEstimate> estimate(double t_s) const;
    [[nodiscard]] const BallTrackerStats& stats() const { return stats_; }
    [[nodiscard]] const BallConfig& config() const { return config_; }

   private:
    struct Track {
        BallFilter filter;
        double last_seen_s = 0.0;
        int updates = 0;
        bool shown = true;
        std::uint64_t kick = 0;  // started by this kick from rest (0: none)
    };
    [[nodiscard]] BallWorldModel world() const;
    void fuse(Track& track, const Eigen::Vector2d& z, double t);
    // kick: it may be a kick from rest (fitted as one from its next detection on).
    void challenge(const Eigen::Vector2d& z, double t, bool shown = true, bool kick = true);
    // A ball at rest at a robot: a jump away from the robot looks like its kick.
    enum class KickLook : std::uint8_t { No, Near, Away };
    [[nodiscard]] KickLook kick_look(const Track& track, const Eigen::Vector2d& z) const;
    // The heading of the robot the ball lies in front of, if one does.
    [[nodiscard]] std::optional<KickDirection> kicker_heading(const Track& track) const;
    // The challenger begins a kick from the ball lying in the main track (kick_, kick_heading_).
    void begin_kick();
    // A detection a shown kick's challenger explains better than the ball lying (another
    // camera's view of the kick's first instant): the kick's, not the lying ball's.
    [[nodiscard]] bool kick_sees(const Eigen::Vector2d& z, double t) const;
    // Where the ball lay, and the least speed a kick from there to z at t can have had.
    [[nodiscard]] Eigen::Vector2d rest_m() const;
    [[nodiscard]] double kick_speed_bound(const Eigen::Vector2d& z, double t) const;
    [[nodiscard]] const Track* output() const;
    struct Flight {
        Hop hop;
        Hop predicted;               // this hop as the last one's bounce predicted it (the first: as fitted)
        std::vector<SeenBall> seen;  // this hop's detections
        bool first = true;           // the kick's own flight, not a bounce
        double last_seen_s = 0.0;
    };
    // The ground tracks, with the detection used (if any) and whether a kick from rest began.
    [[nodiscard]] std::optional<Eigen::Vector2d> process_ground(const vision::DetectionFrame& frame);
    // The flight's part of a frame: true when it took the frame.
    [[nodiscard]] bool process_flight(const vision::DetectionFrame& frame);
    // Each detection since a kick from rest: the kick's line refitted, a chip looked for.
    void note_kick_detection(const Eigen::Vector2d& z, std::uint32_t camera_id, double t);
    void refit_kick();
    // A detection of the ball lying still: the kick that follows started there.
    void note_rest(const Eigen::Vector2d& z, double t);
    void try_chip(double t);
    void land(const Hop& next, double t);
    [[nodiscard]] HopDamping damping() const;
    [[nodiscard]] const std::optional<Eigen::Vector3d>& camera(std::uint32_t id) const;

    BallConfig config_;
    Walls walls_;
    double ball_radius_m_ = 0.0215;
    std::vector<Obstacle> robots_;
    std::optional<Track> main_;
    std::optional<Track> challenger_;
    std::optional<Flight> flight_;
    std::vector<SeenBall> since_kick_;
    std::vector<SeenBall> rest_seen_;            // the last kRestSpan_s of the ball at rest
    bool resting_ = false;                       // this frame's detection was of a ball lying still
    bool from_rest_ = false;                     // since_kick_ follows a ball that lay still (not a new ball)
    std::uint64_t kick_ = 0;                     // ... and a jump away from where it lay began this kick (0: none)
    std::optional<KickDirection> kick_heading_;  // ... from this robot's kicker
    std::uint64_t kicks_ = 0;
    std::array<std::optional<Eigen::Vector3d>, vision::kMaxCameraId + 1> cameras_;
    double learnt_roll_decel_;
    double learnt_slide_decel_;
    Eigen::Vector2d learnt_sigmas_;
    BallTrackerStats stats_;
};

}  // namespace rd::tracker
