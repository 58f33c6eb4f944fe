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
constexpr double kKickConeTan = 0.577;          // tan 30 deg: a kick's direction, roughly the robot's facing
constexpr double kKickHintSigma = 2.0;          // a jump away from a robot this large may be its kick
constexpr double kKickHeadingSigma_rad = 0.05;  // a kicker drives the ball along the heading, within 3 deg
constexpr double kKickHeightSigma_m = 0.05;     // a chip's height at its first detection
constexpr double kFitChi2PerDof = 4.0;          // a flight that fits worse than this is none
constexpr double kOutlierSigmas = 4.0;
constexpr int kMaxHopsPerFrame = 8;
constexpr double kRefitSpan_s = 0.04;      // the kick refitted over its first detections,
constexpr double kRefitMinSpan_s = 0.012;  // ... without the rest before it: once they span this much
constexpr double kRestSpan_s = 0.1;        // the detections of a ball at rest kept to anchor its kick
constexpr std::size_t kMaxRestSeen = 12;
constexpr double kMinSpeedSigma = 0.1;
constexpr double kMaxKickSpeed_mps = 6.5;  // the rules' limit: a kick from rest is taken to be no faster

}  // namespace

BallTracker::BallTracker(const BallConfig& config)
    : config_(config),
      learnt_roll_decel_(config.rolling_decel_mps2),
      learnt_slide_decel_(config.sliding_decel_mps2),
      learnt_sigmas_(kPriorDecelSigma, kSlidePriorSigma) {
    set_geometry(vision::FieldGeometry{}, std::nullopt);  // the Division A walls until geometry arrives
}

void BallTracker::set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models,
                               std::span<const vision::CameraInfo> cameras) {
    if (!cameras.empty()) {
        cameras_.fill(std::nullopt);
        for (const vision::CameraInfo& c : cameras) {
            if (c.id < cameras_.size() && c.position_m && c.position_m->z() > 0.5) cameras_[c.id] = c.position_m;
        }
    }
    if (models && models->chip_fixed_loss) {
        const auto& c = *models->chip_fixed_loss;
        config_.hop_damping_xy_first = c.damping_xy_first_hop;
        config_.hop_damping_xy_other = c.damping_xy_other_hops;
        config_.hop_damping_z = c.damping_z;
    }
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
        // A kicker pushes the ball away from the robot; noise points anywhere (and turns a
        // small jump by a kick sideways by up to its own size).
        const Eigen::Vector2d u = out.normalized();
        const Eigen::Vector2d jump = z - ball;
        const double along = jump.dot(u);
        const double across = std::abs(jump.x() * u.y() - jump.y() * u.x());
        const bool away =
            along > 0.0 && across <= std::max(kKickConeTan * along, kKickHintSigma * config_.meas_sigma_m);
        return away ? KickLook::Away : KickLook::Near;
    }
    return KickLook::No;
}

std::optional<KickDirection> BallTracker::kicker_heading(const Track& track) const {
    const Eigen::Vector2d ball = track.filter.pos_m();
    for (const Obstacle& o : robots_) {
        const Eigen::Vector2d out = ball - o.pos_m;
        if (!o.heading_rad || out.norm() >= o.radius_m + ball_radius_m_ + config_.kick_reach_m) continue;
        const Eigen::Vector2d facing(std::cos(*o.heading_rad), std::sin(*o.heading_rad));
        // In front of it, where its kicker is: not beside or behind it.
        const double along = out.dot(facing);
        if (along <= 0.0 || std::abs(out.x() * facing.y() - out.y() * facing.x()) > kKickConeTan * along) continue;
        return KickDirection{facing, kKickHeadingSigma_rad};
    }
    return std::nullopt;
}

void BallTracker::begin_kick() {
    challenger_->kick = kick_ = ++kicks_;
    kick_heading_ = kicker_heading(*main_);
}

bool BallTracker::kick_sees(const Eigen::Vector2d& z, double t) const {
    // Only a kick shown already: one not shown yet (a small first jump) drew a chip's second
    // camera, which sees the ball rising elsewhere, into a track on the floor (5 m/s at 63
    // degrees in tracker_sim_accuracy: the flight never recognised).
    if (!main_ || !challenger_ || challenger_->kick == 0 || !challenger_->shown) return false;
    const double to_kick = challenger_->filter.innovation_m(z, t) / challenger_->filter.sigmas_m(t, config_, 1.0);
    return to_kick < main_->filter.innovation_m(z, t) / main_->filter.sigmas_m(t, config_, 1.0);
}

void BallTracker::challenge(const Eigen::Vector2d& z, double t, bool shown, bool kick) {
    // A new ball: what follows may be a chip (a kick from rest: see process_ground).
    if (!main_) {
        since_kick_.clear();
        rest_seen_.clear();
        from_rest_ = false;
        kick_ = 0;
    }
    BallKinematics k;
    k.pos_m = z;
    double speed_sigma = 1.5;
    double along_sigma = speed_sigma;  // along the jump: a kick's speed is known less than its line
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
        along_sigma = speed_sigma;
        // A robot's kick: its speed is anything from the least that takes the ball from where
        // it lay to z in time up to the fastest kick; the middle errs least either way until
        // the next detection, up to 12 ms later, tells.
        const double bound = kick_speed_bound(z, t);
        if (from_rest && k.vel_mps.norm() > 0.0 && bound < kMaxKickSpeed_mps &&
            kick_look(*main_, z) == KickLook::Away) {
            k.vel_mps *= 0.5 * (bound + kMaxKickSpeed_mps) / k.vel_mps.norm();
            along_sigma = std::max(speed_sigma, 0.5 * (kMaxKickSpeed_mps - bound));
        }
    }
    const double sp = config_.meas_sigma_m;
    challenger_ = Track{BallFilter(k, Eigen::Vector4d(sp, sp, speed_sigma, speed_sigma), learnt_roll_decel_,
                                   learnt_slide_decel_, learnt_sigmas_, t),
                        t, 0, shown};
    // Kicked from rest: the ball leaves along the line from where it lay; only its speed is unknown.
    const double jump = main_ ? (z - main_->filter.pos_m()).norm() : 0.0;
    if (main_ && main_->filter.vel_mps().norm() < kAtRest_mps && jump > 2.0 * sp && k.vel_mps.norm() > 0.0) {
        // A jump away from the robot, or with none near, begins a kick to fit; one along the
        // robot is more likely noise there, or its dribbler.
        if (kick) begin_kick();
        const Eigen::Vector2d u = k.vel_mps.normalized();
        const double across = speed_sigma * std::min(1.0, 2.0 * sp / jump) + 0.1;
        challenger_->filter.set_velocity_covariance(u * u.transpose() * (along_sigma * along_sigma) +
                                                    (Eigen::Matrix2d::Identity() - u * u.transpose()) *
                                                        (across * across));
    }
    ++stats_.challenges;
}

Eigen::Vector2d BallTracker::rest_m() const {
    // The newest detection of the ball lying may show it kicked already (a small first jump).
    const std::size_t n = rest_seen_.size() >= 3 ? rest_seen_.size() - 1 : rest_seen_.size();
    if (n == 0) return main_ ? main_->filter.pos_m() : Eigen::Vector2d::Zero().eval();
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) sum += rest_seen_[i].seen_m;
    return sum / static_cast<double>(n);
}

double BallTracker::kick_speed_bound(const Eigen::Vector2d& z, double t) const {
    // The kick came after the last detection that still showed the ball where it lay.
    const Eigen::Vector2d from = rest_m();
    const Eigen::Vector2d jump = z - from;
    if (jump.norm() <= 0.0 || !main_) return 0.0;
    const Eigen::Vector2d u = jump.normalized();
    double t_lying = main_->last_seen_s;
    for (auto s = rest_seen_.rbegin(); s != rest_seen_.rend(); ++s) {
        t_lying = s->t_s;
        if ((s->seen_m - from).dot(u) < kKickHintSigma * config_.meas_sigma_m) break;
    }
    return t > t_lying ? jump.norm() / (t - t_lying) : 0.0;
}

HopDamping BallTracker::damping() const {
    return {config_.hop_damping_xy_first, config_.hop_damping_xy_other, config_.hop_damping_z};
}

const std::optional<Eigen::Vector3d>& BallTracker::camera(std::uint32_t id) const {
    static const std::optional<Eigen::Vector3d> kNone;
    return id < cameras_.size() ? cameras_[id] : kNone;
}

void BallTracker::process(const vision::DetectionFrame& frame, std::span<const Obstacle> robots) {
    const double t = frame.t_capture_s;
    robots_.assign(robots.begin(), robots.end());
    if (main_ && t - main_->last_seen_s > config_.timeout_s) main_.reset();
    if (challenger_ && t - challenger_->last_seen_s > config_.challenger_timeout_s) challenger_.reset();
    if (flight_ && t - flight_->last_seen_s > config_.timeout_s) flight_.reset();
    if (frame.balls.empty()) return;
    if (flight_ && process_flight(frame)) return;
    resting_ = false;
    const auto used = process_ground(frame);
    if (used && !resting_) note_kick_detection(*used, frame.camera_id, t);
}

void BallTracker::note_kick_detection(const Eigen::Vector2d& z, std::uint32_t camera_id, double t) {
    if (flight_) return;
    if (!since_kick_.empty() && t - since_kick_.front().t_s > config_.chip_window_s) return;
    const auto& cam = camera(camera_id);
    since_kick_.push_back({t, z, cam.value_or(Eigen::Vector3d::Zero())});
    refit_kick();
    if (std::all_of(since_kick_.begin(), since_kick_.end(), [](const SeenBall& s) { return s.camera_m.z() > 0.0; }))
        try_chip(t);
}

void BallTracker::note_rest(const Eigen::Vector2d& z, double t) {
    std::erase_if(rest_seen_, [t](const SeenBall& s) { return t - s.t_s > kRestSpan_s; });
    if (rest_seen_.size() >= kMaxRestSeen) rest_seen_.erase(rest_seen_.begin());
    rest_seen_.push_back({t, z, Eigen::Vector3d::Zero()});
}

void BallTracker::refit_kick() {
    // Just after a kick the filter knows the speed from a prior and two or three detections;
    // a fit of the kick to all of them and to the ball lying before knows it better. Once
    // the filter has seen enough it is left alone.
    const double span = since_kick_.back().t_s - since_kick_.front().t_s;
    if (!from_rest_ || span > kRefitSpan_s) return;
    Track* track = challenger_ ? &*challenger_ : (main_ ? &*main_ : nullptr);
    if (track == nullptr) return;
    // The kick's own track (its challenger, or the track it became) is fitted to the kick.
    const bool kicked = kick_ != 0 && track->kick == kick_;
    BallKinematics k;
    k.spin_vel_mps = track->filter.kinematics().spin_vel_mps;
    const double sp = config_.meas_sigma_m;
    Eigen::Matrix2d vel_cov;
    double t_fit = 0.0;
    const auto kick = kicked ? fit_kick(rest_seen_, since_kick_, learnt_slide_decel_, config_.meas_sigma_m,
                                        kMaxKickSpeed_mps, kick_heading_)
                             : std::nullopt;
    // Until a second instant tells the speed the challenger keeps its own prior (the jump over
    // the time since the ball was last seen lying). A slow first fit does not end the kick:
    // its first two instants can lie so close to the kick that the fit sees no speed yet
    // (3 m/s in SimTracking with clang's noise draws: ending it there lost the kick, 2.9 m/s off).
    if (kick && kick->chi2 <= kFitChi2PerDof * std::max(1, kick->dof)) {
        k.pos_m = kick->pos_m;
        k.vel_mps = kick->vel_mps;
        t_fit = kick->t_s;
        const Eigen::Vector2d u =
            kick->vel_mps.norm() > 0.0 ? kick->vel_mps.normalized().eval() : Eigen::Vector2d::UnitX().eval();
        // Kicked without spin at the fitted instant: the friction has spun it up since, as the
        // filter's model would have (the challenger's spin began at its first detection,
        // later: its switch to rolling came too late).
        const double slowed =
            std::min(learnt_slide_decel_ * std::max(0.0, kick->t_s - kick->t_kick_s), kick->vel_mps.norm());
        k.spin_vel_mps = u * (slowed * config_.k_switch / (1.0 - config_.k_switch));
        const double along = std::max(kMinSpeedSigma, kick->speed_sigma_mps);
        const double across = std::max(kMinSpeedSigma, kick->cross_sigma_mps);
        vel_cov =
            u * u.transpose() * (along * along) + (Eigen::Matrix2d::Identity() - u * u.transpose()) * (across * across);
    } else {
        // No rest to anchor it (or it does not fit one): the line through the detections alone.
        if (span < kRefitMinSpan_s) return;
        const auto line = fit_ground(since_kick_, learnt_slide_decel_, config_.meas_sigma_m);
        if (!line || line->chi2 > kFitChi2PerDof * std::max(1, line->dof)) return;
        k.pos_m = line->pos_m;
        k.vel_mps = line->vel_mps;
        t_fit = line->t_s;
        const double sv = 2.0 * sp / span + 0.1;
        vel_cov = Eigen::Matrix2d::Identity() * (sv * sv);
    }
    track->filter = BallFilter(k, Eigen::Vector4d(sp, sp, 1.0, 1.0), track->filter.roll_decel_mps2(),
                               track->filter.slide_decel_mps2(),
                               track->filter.covariance().diagonal().tail<2>().cwiseSqrt(), t_fit);
    track->filter.set_velocity_covariance(vel_cov);
}

void BallTracker::try_chip(double t) {
    if (static_cast<int>(since_kick_.size()) < config_.chip_min_detections) return;
    const double r = ball_radius_m_;
    // It left the floor at the kick, just before the first detection: one camera alone
    // cannot tell a height from a distance along its ray without that.
    Hop floor;
    floor.t0_s = since_kick_.front().t_s;
    Eigen::Matrix<double, 6, 1> loose;
    loose << 1e3, 1e3, kKickHeightSigma_m, 1e3, 1e3, 1e3;
    auto fit = fit_hop(since_kick_, floor.t0_s, r, config_.meas_sigma_m, &floor, &loose);
    if (fit && fit->chi2 > kFitChi2PerDof * std::max(1, fit->dof)) {
        // One wild detection (the kick's first instant is the hardest) must not hide a chip.
        const auto miss = [&](const SeenBall& s) {
            return (seen_from(fit->hop, s.t_s, s.camera_m, r) - s.seen_m).norm();
        };
        const auto worst = std::max_element(since_kick_.begin(), since_kick_.end(),
                                            [&](const SeenBall& a, const SeenBall& b) { return miss(a) < miss(b); });
        if (miss(*worst) > kOutlierSigmas * config_.meas_sigma_m) {
            since_kick_.erase(worst);
            fit = fit_hop(since_kick_, floor.t0_s, r, config_.meas_sigma_m, &floor, &loose);
        }
    }
    const auto ground = fit_ground(since_kick_, learnt_slide_decel_, config_.meas_sigma_m);
    if (!fit || !ground) return;
    const Hop& h = fit->hop;
    // Rising fast, from near the floor, no faster than any kicked ball, and much better than
    // any ball on the floor. (A ball pushed along by a turning robot fits a steep, absurdly
    // fast hop seen in perspective better than a kick along the floor.)
    const bool plausible = h.vel_mps.z() >= config_.chip_min_vz_mps && h.vel_mps.norm() <= config_.max_speed_mps &&
                           h.pos_m.z() > -0.05 && h.pos_m.z() < 0.25 &&
                           fit->chi2 <= kFitChi2PerDof * std::max(1, fit->dof);
    if (!plausible || ground->chi2 - fit->chi2 < config_.chip_chi2_gain) return;
    flight_ = Flight{h, h, since_kick_, true, t};
    since_kick_.clear();
    challenger_.reset();
    ++stats_.chips;
}

void BallTracker::land(const Hop& next, double t) {
    BallKinematics k;
    k.pos_m = next.pos_m.head<2>();
    k.vel_mps = next.vel_mps.head<2>();
    k.spin_vel_mps.setZero();  // it slides off the last hop
    const double sp = 0.01;
    main_ = Track{BallFilter(k, Eigen::Vector4d(sp, sp, 0.3, 0.3), learnt_roll_decel_, learnt_slide_decel_,
                             learnt_sigmas_, next.t0_s),
                  next.t0_s, config_.confirm_updates, true};
    main_->filter.predict(t, config_, world());
    challenger_.reset();
    flight_.reset();
    since_kick_.clear();
}

bool BallTracker::process_flight(const vision::DetectionFrame& frame) {
    const double t = frame.t_capture_s;
    Flight& f = *flight_;
    // Hops that ended before this frame: the next starts where the last landed. Bounded:
    // hops shrink geometrically, so a few more than a frame can hold end on the floor.
    for (int hops = 0; t > f.hop.landing_s(); ++hops) {
        const Hop next = f.hop.bounced(damping(), f.first);
        if (next.vel_mps.z() < config_.flight_end_vz_mps || hops >= kMaxHopsPerFrame) {
            land(next, t);
            return false;
        }
        f.hop = next;
        f.predicted = next;
        f.seen.clear();
        f.first = false;
    }
    const auto& cam = camera(frame.camera_id);
    if (!cam) return true;
    const Eigen::Vector2d expected = seen_from(f.hop, t, *cam, ball_radius_m_);
    const vision::BallObservation* best = nullptr;
    for (const auto& b : frame.balls) {
        if (best == nullptr || (b.pos_m - expected).norm() < (best->pos_m - expected).norm()) best = &b;
    }
    if ((best->pos_m - expected).norm() > config_.flight_gate_m) {
        if (t - f.last_seen_s <= config_.flight_lost_s) return true;
        flight_.reset();  // nothing fits it any more: no chip (or it was caught)
        return false;
    }
    f.seen.push_back({t, best->pos_m, *cam});
    f.last_seen_s = t;
    ++stats_.updates;
    std::optional<HopFit> fit;
    if (f.first) {
        fit = fit_hop(f.seen, f.hop.t0_s, ball_radius_m_, config_.meas_sigma_m);
    } else {
        // A hop starts on the floor where the last one landed; its speeds are the bounce's, roughly.
        Eigen::Matrix<double, 6, 1> sigmas;
        sigmas << 0.03, 0.03, 0.005, 0.4, 0.4, 0.4;
        fit = fit_hop(f.seen, f.hop.t0_s, ball_radius_m_, config_.meas_sigma_m, &f.predicted, &sigmas);
    }
    if (fit) f.hop = fit->hop;
    return true;
}

std::optional<Eigen::Vector2d> BallTracker::process_ground(const vision::DetectionFrame& frame) {
    const double t = frame.t_capture_s;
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
        if (d <= main_->filter.gate_m(t, config_) && !kick_sees(z->pos_m, t)) {
            const KickLook look = kick_look(*main_, z->pos_m);
            const bool beyond = d > main_->filter.sigmas_m(t, config_, config_.kick_gate_sigma);
            // A smaller jump away from the robot can be a kick's first instant: followed
            // unseen, so that the kick's fit has it when the next detection shows the kick.
            const bool hint =
                !challenger_ && look == KickLook::Away && d > main_->filter.sigmas_m(t, config_, kKickHintSigma);
            if (look != KickLook::No && (beyond || hint)) {
                challenge(z->pos_m, t, look == KickLook::Away && beyond, look == KickLook::Away);
            } else {
                // At rest and nothing else going on: a chip would start from here. (A chip seen
                // by two cameras is two challengers a frame, neither confirmed: it goes on. A
                // hidden challenger was noise at the robot: what it saw is no kick's.)
                if ((!challenger_ || (!challenger_->shown && challenger_->kick != 0)) &&
                    main_->filter.vel_mps().norm() < kAtRest_mps) {
                    // What followed the ball lying and now ends at rest again saw it lying (noise,
                    // or another camera's first view of a kick its next one did not confirm):
                    // the kick's fit anchors on it.
                    if (from_rest_)
                        for (const SeenBall& s : since_kick_) note_rest(s.seen_m, s.t_s);
                    since_kick_.clear();
                    resting_ = true;
                    from_rest_ = true;
                    note_rest(z->pos_m, t);
                }
                // The old track holds: the challenger was an outlier, and no kick began.
                if (main_->filter.vel_mps().norm() < kAtRest_mps) kick_ = 0;
                challenger_.reset();
            }
            fuse(*main_, z->pos_m, t);
            learnt_roll_decel_ = main_->filter.roll_decel_mps2();
            learnt_slide_decel_ = main_->filter.slide_decel_mps2();
            learnt_sigmas_ = main_->filter.covariance().diagonal().tail<2>().cwiseSqrt();
            return z->pos_m;
        }
    }
    if (challenger_) {
        const auto [z, d] = nearest(*challenger_);
        if (d <= challenger_->filter.gate_m(t, config_)) {
            // A challenger at a robot whose first jump did not point away from it (noise can turn
            // a small one sideways) is its kick once a detection shows the ball leaving it.
            if (challenger_->kick == 0 && !challenger_->shown && main_ && kick_look(*main_, z->pos_m) == KickLook::Away)
                begin_kick();
            fuse(*challenger_, z->pos_m, t);
            challenger_->shown = true;
            // Born from two detections; a track's replacement needs confirm_updates more.
            if (challenger_->updates >= (main_ ? config_.confirm_updates : 1)) {
                main_ = std::move(challenger_);
                challenger_.reset();
                ++stats_.reinits;
            }
            return z->pos_m;
        }
    }
    const vision::BallObservation& z = main_ ? *nearest(*main_).first : frame.balls.front();
    if (main_) {
        const double gap = t - main_->last_seen_s;
        const double reach = config_.max_speed_mps * std::max(0.0, gap) + config_.reach_margin_m;
        if ((z.pos_m - main_->filter.pos_m()).norm() > reach) {
            ++stats_.rejected;
            return std::nullopt;
        }
    }
    challenge(z.pos_m, t);
    return z.pos_m;
}

const BallTracker::Track* BallTracker::output() const {
    if (main_ && challenger_ && challenger_->shown)
        return &*challenger_;  // a kick or a reappearance: follow it at once
    return main_ ? &*main_ : nullptr;
}

std::optional<BallEstimate> BallTracker::estimate(double t_s) const {
    if (flight_ && t_s - flight_->last_seen_s <= config_.timeout_s) {
        Hop h = flight_->hop;
        bool first = flight_->first;
        // Bounded: each hop is lower by the vertical damping (< 1), and low hops end the loop.
        for (int i = 0; i < 8 && t_s > h.landing_s() && h.vel_mps.z() >= config_.flight_end_vz_mps; ++i) {
            h = h.bounced(damping(), first);
            first = false;
        }
        const Eigen::Vector3d p = h.pos_at(t_s);
        const Eigen::Vector3d v = h.vel_at(t_s);
        BallEstimate e;
        e.pos_m = p.head<2>();
        e.vel_mps = v.head<2>();
        e.spin_vel_mps = e.vel_mps;
        e.last_seen_s = flight_->last_seen_s;
        e.roll_decel_mps2 = learnt_roll_decel_;
        e.slide_decel_mps2 = learnt_slide_decel_;
        e.in_flight = true;
        e.height_m = std::max(0.0, p.z());
        e.vz_mps = v.z();
        e.landing_m = h.landing_m();
        e.landing_s = h.landing_s();
        return e;
    }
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
