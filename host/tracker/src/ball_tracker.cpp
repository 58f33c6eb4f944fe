#include "rd/tracker/ball_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rd::tracker {

namespace {

constexpr double kAtRest_mps = 0.2;        // slower than this before a jump: kicked from rest
constexpr double kPriorDecelSigma = 0.3;   // how little we know the carpet without a model
constexpr double kModelDecelSigma = 0.05;  // ... with the vision's ball model
constexpr double kSlidePriorSigma = 1.0;
constexpr double kKickCone = 0.866;  // cos 30 deg

}  // namespace

BallTracker::BallTracker(const BallConfig& config)
    : config_(config),
      learnt_roll_decel_(config.rolling_decel_mps2),
      learnt_slide_decel_(config.sliding_decel_mps2),
      learnt_sigmas_(kPriorDecelSigma, kSlidePriorSigma) {
    set_geometry(vision::FieldGeometry{}, std::nullopt);  // the Division A walls until geometry arrives
}

void BallTracker::set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models) {
    walls_.x_m = field.length_m / 2.0 + field.boundary_width_goal_line_m;
    walls_.y_m = field.width_m / 2.0 + field.boundary_width_m;
    walls_.goal_line_x_m = field.length_m / 2.0;
    walls_.goal_half_width_m = field.goal_width_m / 2.0;
    walls_.goal_back_x_m = field.length_m / 2.0 + field.goal_depth_m;
    ball_radius_m_ = field.ball_radius_m;
    if (!models || !models->straight_two_phase) return;
    const auto& m = *models->straight_two_phase;
    const bool changed = m.roll_decel_mps2 != config_.rolling_decel_mps2 || m.k_switch != config_.k_switch ||
                         m.slide_decel_mps2 != config_.sliding_decel_mps2;
    config_.rolling_decel_mps2 = m.roll_decel_mps2;
    config_.sliding_decel_mps2 = m.slide_decel_mps2;
    config_.k_switch = m.k_switch;
    // Geometry repeats every few seconds: only a new model resets what was learnt.
    if (changed) {
        learnt_roll_decel_ = m.roll_decel_mps2;
        learnt_slide_decel_ = m.slide_decel_mps2;
        learnt_sigmas_ = {kModelDecelSigma, kModelDecelSigma * 4.0};
    }
}

BallWorldModel BallTracker::world() const {
    BallWorldModel w;
    w.walls = walls_;
    w.robots = robots_;
    w.k_switch = config_.k_switch;
    w.wall_restitution = config_.wall_restitution;
    w.robot_restitution = config_.robot_restitution;
    w.radius_m = ball_radius_m_;
    return w;
}

void BallTracker::fuse(Track& track, const Eigen::Vector2d& z, double t) {
    track.filter.update(z, t, config_);
    track.last_seen_s = std::max(track.last_seen_s, t);
    ++track.updates;
    ++stats_.updates;
}

BallTracker::KickLook BallTracker::kick_look(const Track& track, const Eigen::Vector2d& z) const {
    if (track.filter.vel_mps().norm() >= kAtRest_mps) return KickLook::No;
    const Eigen::Vector2d ball = track.filter.pos_m();
    for (const Obstacle& o : robots_) {
        const Eigen::Vector2d out = ball - o.pos_m;
        if (out.norm() >= o.radius_m + ball_radius_m_ + config_.kick_reach_m) continue;
        // A kicker pushes the ball away from the robot; noise points anywhere.
        const Eigen::Vector2d jump = z - ball;
        const bool away = jump.dot(out) > kKickCone * jump.norm() * out.norm();
        return away ? KickLook::Away : KickLook::Near;
    }
    return KickLook::No;
}

void BallTracker::challenge(const Eigen::Vector2d& z, double t, bool shown) {
    BallKinematics k;
    k.pos_m = z;
    double speed_sigma = 1.5;
    if (main_ && t - main_->last_seen_s <= config_.fresh_gap_s && t > main_->last_seen_s) {
        const BallFilter& old = main_->filter;  // predicted to t
        // The prediction, corrected by the miss spread over the time since the last
        // detection: a kick from rest, a bounce the model placed wrongly.
        const bool from_rest = old.vel_mps().norm() < kAtRest_mps;
        const Eigen::Vector2d miss = (z - old.pos_m()) / (t - main_->last_seen_s);
        // From rest the miss is a lower bound of the speed (the kick came somewhere in
        // between): a wide prior along it lets the next detection decide.
        k.vel_mps = old.vel_mps() + miss;
        if (k.vel_mps.norm() > config_.max_speed_mps) k.vel_mps *= config_.max_speed_mps / k.vel_mps.norm();
        // Kicked from rest: no spin yet, it slides. Otherwise the spin is what it was.
        k.spin_vel_mps = from_rest ? Eigen::Vector2d::Zero().eval() : old.kinematics().spin_vel_mps;
        speed_sigma = std::max(1.0, 0.5 * k.vel_mps.norm());
    }
    const double sp = config_.meas_sigma_m;
    challenger_ = Track{BallFilter(k, Eigen::Vector4d(sp, sp, speed_sigma, speed_sigma), learnt_roll_decel_,
                                   learnt_slide_decel_, learnt_sigmas_, t),
                        t, 0, shown};
    // Kicked from rest: the ball leaves along the line from where it lay; only its speed is unknown.
    const double jump = main_ ? (z - main_->filter.pos_m()).norm() : 0.0;
    if (main_ && main_->filter.vel_mps().norm() < kAtRest_mps && jump > 2.0 * sp && k.vel_mps.norm() > 0.0) {
        const Eigen::Vector2d u = k.vel_mps.normalized();
        const double across = speed_sigma * std::min(1.0, 2.0 * sp / jump) + 0.1;
        challenger_->filter.set_velocity_covariance(u * u.transpose() * (speed_sigma * speed_sigma) +
                                                    (Eigen::Matrix2d::Identity() - u * u.transpose()) *
                                                        (across * across));
    }
    ++stats_.challenges;
}

void BallTracker::process(const vision::DetectionFrame& frame, std::span<const Obstacle> robots) {
    const double t = frame.t_capture_s;
    robots_.assign(robots.begin(), robots.end());
    if (main_ && t - main_->last_seen_s > config_.timeout_s) main_.reset();
    if (challenger_ && t - challenger_->last_seen_s > config_.challenger_timeout_s) challenger_.reset();
    if (frame.balls.empty()) return;
    const BallWorldModel w = world();
    if (main_) main_->filter.predict(t, config_, w);
    if (challenger_) challenger_->filter.predict(t, config_, w);

    // Nearest detection to each track's prediction; the others are other balls or noise.
    const auto nearest = [&](const Track& track) {
        const vision::BallObservation* best = nullptr;
        double best_d = std::numeric_limits<double>::infinity();
        for (const auto& b : frame.balls) {
            const double d = track.filter.innovation_m(b.pos_m, t);
            if (d < best_d) {
                best_d = d;
                best = &b;
            }
        }
        return std::pair{best, best_d};
    };
    if (main_) {
        const auto [z, d] = nearest(*main_);
        if (d <= main_->filter.gate_m(t, config_)) {
            const KickLook look = kick_look(*main_, z->pos_m);
            if (look != KickLook::No && d > main_->filter.sigmas_m(t, config_, config_.kick_gate_sigma)) {
                challenge(z->pos_m, t, look == KickLook::Away);
            } else {
                challenger_.reset();  // the old track holds: the challenger was an outlier
            }
            fuse(*main_, z->pos_m, t);
            learnt_roll_decel_ = main_->filter.roll_decel_mps2();
            learnt_slide_decel_ = main_->filter.slide_decel_mps2();
            learnt_sigmas_ = main_->filter.covariance().diagonal().tail<2>().cwiseSqrt();
            return;
        }
    }
    if (challenger_) {
        const auto [z, d] = nearest(*challenger_);
        if (d <= challenger_->filter.gate_m(t, config_)) {
            fuse(*challenger_, z->pos_m, t);
            challenger_->shown = true;
            // Born from two detections; a track's replacement needs confirm_updates more.
            if (challenger_->updates >= (main_ ? config_.confirm_updates : 1)) {
                main_ = std::move(challenger_);
                challenger_.reset();
                ++stats_.reinits;
            }
            return;
        }
    }
    const vision::BallObservation& z = main_ ? *nearest(*main_).first : frame.balls.front();
    if (main_) {
        const double gap = t - main_->last_seen_s;
        const double reach = config_.max_speed_mps * std::max(0.0, gap) + config_.reach_margin_m;
        if ((z.pos_m - main_->filter.pos_m()).norm() > reach) {
            ++stats_.rejected;
            return;
        }
    }
    challenge(z.pos_m, t);
}

const BallTracker::Track* BallTracker::output() const {
    if (main_ && challenger_ && challenger_->shown)
        return &*challenger_;  // a kick or a reappearance: follow it at once
    return main_ ? &*main_ : nullptr;
}

std::optional<BallEstimate> BallTracker::estimate(double t_s) const {
    const Track* track = output();
    if (track == nullptr || t_s - track->last_seen_s > config_.timeout_s) return std::nullopt;
    const BallKinematics k = track->filter.extrapolate(t_s, world());
    BallEstimate e;
    e.pos_m = k.pos_m;
    e.vel_mps = k.vel_mps;
    e.last_seen_s = track->last_seen_s;
    e.spin_vel_mps = k.spin_vel_mps;
    e.roll_decel_mps2 = track->filter.roll_decel_mps2();
    e.slide_decel_mps2 = track->filter.slide_decel_mps2();
    return e;
}

}  // namespace rd::tracker
