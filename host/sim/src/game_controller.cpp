#include "rd/sim/game_controller.hpp"

#include <algorithm>
#include <cmath>

namespace rd::sim {

namespace {

using referee::Command;
using referee::GameEventType;
using referee::Stage;

constexpr double kRobotRadius_m = 0.089;
constexpr double kContact_m = 0.008;       // ball surface to robot hull, counted as a touch
constexpr double kTouchHeight_m = 0.15;    // a ball higher flies over the robots
constexpr double kPlacementInset_m = 0.2;  // free kicks after the ball went out
constexpr double kFreeKickFromDefenseArea_m = 1.0;
constexpr std::int64_t kCheckPeriodNs = 10'000'000;
constexpr double kBallRadius_m = 0.0215;
constexpr double kPlacedBallSpeed_mps = 0.05;  // a placed ball lies still
constexpr double kInterferenceGrace_s = 2.0;   // in the ball's path longer than this interferes

std::int64_t ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }
TeamColor other(TeamColor t) { return t == TeamColor::Yellow ? TeamColor::Blue : TeamColor::Yellow; }
Command for_team(TeamColor t, Command yellow, Command blue) { return t == TeamColor::Yellow ? yellow : blue; }
double sign_of(double v) { return v < 0.0 ? -1.0 : 1.0; }
std::size_t at(TeamColor t) { return static_cast<std::size_t>(t); }

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

}  // namespace

GameController::GameController(const FieldConfig& field, const GameConfig& config, double epoch_s)
    : field_(field), config_(config), epoch_s_(epoch_s) {
    msg_.stage = Stage::NormalFirstHalfPre;
    msg_.command = Command::Halt;
    msg_.source_identifier = "rd-sim";
    msg_.match_type = referee::MatchType::Friendly;
    msg_.yellow.name = config.names[0];
    msg_.blue.name = config.names[1];
    msg_.yellow.can_place_ball = config.can_place_ball[at(TeamColor::Yellow)];
    msg_.blue.can_place_ball = config.can_place_ball[at(TeamColor::Blue)];
    for (referee::TeamInfo* t : {&msg_.yellow, &msg_.blue}) {
        t->goalkeeper_id = config.keeper_id;
        t->foul_counter = 0;
        t->max_allowed_bots = static_cast<std::uint32_t>(field.robots_per_team);
        t->timeouts_left = 4;
        t->timeout_time_us = 300'000'000;
    }
    pending_ = Pending::Stop;
    pending_at_ns_ = ns(0.5);
    pending_team_ = config.first_kickoff;
    const std::size_t robots = 2 * field.robots_per_team;
    touching_.assign(robots, 0);
    fouled_.assign(robots, 0);
    interfering_since_ns_.assign(robots, -1);
}

double GameController::attack_sign(TeamColor t) const {
    const bool blue_defends_positive = blue_positive_;
    const bool defends_positive = t == TeamColor::Blue ? blue_defends_positive : !blue_defends_positive;
    return defends_positive ? -1.0 : 1.0;
}

void GameController::command(Command c, std::int64_t now_ns) {
    msg_.command = c;
    ++msg_.command_counter;
    msg_.command_timestamp_us = static_cast<std::uint64_t>(epoch_s_ * 1e6) + static_cast<std::uint64_t>(now_ns / 1000);
    if (c == Command::NormalStart || c == Command::ForceStart || c == Command::DirectFreeBlue ||
        c == Command::DirectFreeYellow)
        msg_.game_events.clear();
    if (c == Command::Stop || c == Command::Halt) {
        stoppage_ns_ = now_ns;
        placed_ns_ = now_ns;
        std::fill(fouled_.begin(), fouled_.end(), 0);
    }
    changed_ = true;
}

// The event by value: it may be the foul just recorded (a reference into the list).
void GameController::stop_play(std::int64_t now_ns, referee::GameEvent event, bool record) {
    placed_m_.reset();  // a ball put by hand in play is no spot for this stoppage
    running_ = false;
    kick_pending_ = false;
    if (record && msg_.game_events.size() < referee::kMaxGameEvents) msg_.game_events.push_back(event);
    msg_.status_message = std::string(referee::name(event.type));
    command(Command::Stop, now_ns);
}

void GameController::free_kick_after_stop(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m) {
    award_free_kick(now_ns, team, place_m, false);
}

// The team places the ball itself when it can; otherwise the controller places it during STOP.
void GameController::award_free_kick(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m,
                                     bool second_try) {
    if (!config_.can_place_ball[at(team)]) {
        controller_places(now_ns, team, place_m);
        return;
    }
    msg_.designated_position_m = place_m;
    msg_.next_command = for_team(team, Command::DirectFreeYellow, Command::DirectFreeBlue);
    pending_team_ = team;
    pending_ = Pending::Placement;
    pending_at_ns_ = now_ns + ns(config_.placement_settle_s);
    next_placement_second_try_ = second_try;
}

void GameController::ball_placed_by_operator(const Eigen::Vector2d& pos_m) {
    placed_m_ = pos_m;
    // The operator's placement is the placement: the controller's own, still to come, is off.
    place_later_.reset();
    placement_.reset();
}

void GameController::controller_places(std::int64_t now_ns, TeamColor team, const Eigen::Vector2d& place_m) {
    msg_.designated_position_m = place_m;
    msg_.next_command = for_team(team, Command::DirectFreeYellow, Command::DirectFreeBlue);
    pending_team_ = team;
    place_later_ = {now_ns + ns(0.5 * config_.stop_s), place_m};
    pending_ = Pending::FreeKick;
    pending_at_ns_ = now_ns + ns(config_.stop_s);
}

void GameController::check_placement(std::int64_t now_ns, const BallState& ball,
                                     const std::vector<TruthRobot>& robots) {
    const Placing placing = *placing_;
    const Eigen::Vector2d target = msg_.designated_position_m.value_or(Eigen::Vector2d(0.0, 0.0));
    const Eigen::Vector2d b = ball.pos_m.head<2>();
    const double off = (b - target).norm();
    bool clear = true;
    for (std::size_t i = 0; i < robots.size() && i < interfering_since_ns_.size(); ++i) {
        const TruthRobot& r = robots[i];
        if (r.team == placing.team) {
            if ((r.state.pos_m - b).norm() - kRobotRadius_m - kBallRadius_m < config_.placement_clearance_m)
                clear = false;
            continue;
        }
        const bool in_path =
            distance_to_segment(r.state.pos_m, b, target) - kRobotRadius_m < config_.placement_corridor_m;
        std::int64_t& since = interfering_since_ns_[i];
        if (!in_path) {
            since = -1;
            continue;
        }
        if (since < 0) since = now_ns;
        if (fouled_[i] == 0 && now_ns - since > ns(kInterferenceGrace_s)) {
            fouled_[i] = 1;
            foul(r.team, GameEventType::BotInterferedPlacement, r.id, r.state.pos_m);
        }
    }
    PlacementCounters& counters = counters_[at(placing.team)].placements;
    const double elapsed_s = static_cast<double>(now_ns - placing.since_ns) * 1e-9;
    referee::GameEvent e;
    e.team = placing.team;
    e.location_m = target;
    if (off < config_.placement_tolerance_m && ball.vel_mps.head<2>().norm() < kPlacedBallSpeed_mps && clear) {
        e.type = GameEventType::PlacementSucceeded;
        e.duration_s = elapsed_s;
        e.distance_m = off;  // the precision
        ++counters.succeeded;
        counters.time_s += elapsed_s;
        placing_.reset();
        stop_play(now_ns, e);
        placed_ns_ = now_ns;
        placed_m_ = b;
        pending_ = Pending::FreeKick;
        pending_at_ns_ = now_ns + ns(config_.placement_settle_s);
        return;
    }
    if (elapsed_s < config_.placement_timeout_s) return;
    e.type = GameEventType::PlacementFailed;
    e.distance_m = off;  // left to place
    ++counters.failed;
    placing_.reset();
    stop_play(now_ns, e);
    if (placing.second_try)  // both teams failed
        controller_places(now_ns, other(placing.team), target);
    else
        award_free_kick(now_ns, other(placing.team), target, true);
}

void GameController::foul(TeamColor by, GameEventType type, std::uint8_t robot, const Eigen::Vector2d& where) {
    TeamCounters& c = counters_[static_cast<std::size_t>(by)];
    ++c.fouls;
    ++c.foul_types[std::string(referee::name(type))];
    referee::TeamInfo& info = by == TeamColor::Yellow ? msg_.yellow : msg_.blue;
    info.foul_counter = info.foul_counter.value_or(0) + 1;
    referee::GameEvent e;
    e.type = type;
    e.team = by;
    e.robot = robot;
    e.location_m = where;
    if (msg_.game_events.size() < referee::kMaxGameEvents) msg_.game_events.push_back(e);
    changed_ = true;
}

bool GameController::in_defense_area(const Eigen::Vector2d& p, double sign, double margin) const {
    const double depth_from_line = 0.5 * field_.length_m - sign * p.x();
    return std::abs(p.y()) < 0.5 * field_.penalty_width_m + margin &&
           depth_from_line < field_.penalty_depth_m + margin && depth_from_line > -field_.boundary_width_m;
}

// The rules place a free kick awarded near a defense area 1 m from it: closer, the taker
// could not stand behind the ball without entering the area's margin.
Eigen::Vector2d GameController::outside_defense_area(const Eigen::Vector2d& p, double sign) const {
    return {sign * (0.5 * field_.length_m - field_.penalty_depth_m - kFreeKickFromDefenseArea_m),
            std::clamp(p.y(), -0.5 * field_.penalty_width_m, 0.5 * field_.penalty_width_m)};
}

void GameController::detect_touches(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                                    const std::vector<KickRecord>& kicks) {
    const double reach = kRobotRadius_m + 0.0215 + kContact_m;
    for (std::size_t i = 0; i < robots.size() && i < touching_.size(); ++i) {
        const TruthRobot& r = robots[i];
        const bool kicked = std::any_of(kicks.begin(), kicks.end(),
                                        [&](const KickRecord& k) { return k.team == r.team && k.robot_id == r.id; });
        const bool contact = ball.pos_m.z() < kTouchHeight_m && (ball.pos_m.head<2>() - r.state.pos_m).norm() < reach;
        const bool fresh = (contact && touching_[i] == 0) || kicked;
        touching_[i] = contact ? 1 : 0;
        if (!fresh) continue;
        const Touch t{now_ns, r.team, r.id, ball.pos_m.head<2>(), running_ || kick_pending_};
        touches_.push_back(t);
        last_touch_ = t;
        if (!t.in_play) continue;
        const double own = -attack_sign(r.team);
        if (r.id != config_.keeper_id && in_defense_area(r.state.pos_m, own, kRobotRadius_m)) {
            foul(r.team, GameEventType::DefenderInDefenseArea, r.id, r.state.pos_m);
            stop_play(now_ns, msg_.game_events.back(), false);
            free_kick_after_stop(now_ns, other(r.team), outside_defense_area(ball.pos_m.head<2>(), own));
            return;
        }
        if (in_defense_area(r.state.pos_m, attack_sign(r.team), kRobotRadius_m)) {
            foul(r.team, GameEventType::AttackerTouchedBallInDefenseArea, r.id, r.state.pos_m);
            stop_play(now_ns, msg_.game_events.back(), false);
            free_kick_after_stop(now_ns, other(r.team),
                                 outside_defense_area(ball.pos_m.head<2>(), attack_sign(r.team)));
            return;
        }
    }
}

void GameController::check_running(std::int64_t now_ns, const BallState& ball) {
    const Eigen::Vector2d p = ball.pos_m.head<2>();
    const double r = 0.0215;
    const double hl = 0.5 * field_.length_m;
    const double hw = 0.5 * field_.width_m;
    if (kick_pending_) {
        if ((p - kick_spot_m).norm() > referee::kBallMovedDistance_m) {
            kick_pending_ = false;
            running_ = true;
        } else if (now_ns - kick_allowed_ns_ > ns(config_.kick_timeout_s)) {
            kick_pending_ = false;
            running_ = true;
            command(Command::ForceStart, now_ns);
        }
    }
    const TeamColor last = last_touch_ ? last_touch_->team : kicker_;
    if (std::abs(p.x()) > hl + r && std::abs(p.y()) < 0.5 * field_.goal_width_m &&
        ball.pos_m.z() < field_.goal_height_m) {
        const double side = sign_of(p.x());
        const TeamColor scorer = attack_sign(TeamColor::Blue) == side ? TeamColor::Blue : TeamColor::Yellow;
        referee::GameEvent e;
        e.type = GameEventType::Goal;
        e.team = scorer;
        e.kicking_team = last;
        if (last_touch_) {
            e.robot = last_touch_->id;
            e.kick_location_m = last_touch_->where_m;
        }
        e.location_m = p;
        ++(scorer == TeamColor::Yellow ? msg_.yellow : msg_.blue).score;
        stop_play(now_ns, e);
        // The net holds the ball: one bouncing back out would roll at the robots keeping
        // their STOP distance.
        placement_ = p;
        msg_.designated_position_m = Eigen::Vector2d(0.0, 0.0);
        msg_.next_command = for_team(other(scorer), Command::PrepareKickoffYellow, Command::PrepareKickoffBlue);
        pending_ = Pending::Prepare;
        pending_team_ = other(scorer);
        pending_at_ns_ = now_ns + ns(config_.stop_s);
        return;
    }
    const bool over_touch = std::abs(p.y()) > hw + r;
    const bool over_goal = std::abs(p.x()) > hl + r;
    if (!over_touch && !over_goal) return;
    referee::GameEvent e;
    e.type = over_touch ? GameEventType::BallLeftFieldTouchLine : GameEventType::BallLeftFieldGoalLine;
    e.team = last;
    if (last_touch_) e.robot = last_touch_->id;
    e.location_m = p;
    stop_play(now_ns, e);
    const double x = over_touch ? std::clamp(p.x(), -hl + kPlacementInset_m, hl - kPlacementInset_m)
                                : sign_of(p.x()) * (hl - kPlacementInset_m);
    free_kick_after_stop(now_ns, other(last), {x, sign_of(p.y()) * (hw - kPlacementInset_m)});
}

void GameController::check_stopped(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots) {
    if (now_ns - stoppage_ns_ < ns(config_.grace_s)) return;
    const bool stop = msg_.command == Command::Stop;
    const bool kick_wait = kick_pending_;
    if (!stop && !kick_wait && msg_.command != Command::PrepareKickoffBlue &&
        msg_.command != Command::PrepareKickoffYellow)
        return;
    const Eigen::Vector2d b = ball.pos_m.head<2>();
    for (std::size_t i = 0; i < robots.size() && i < fouled_.size(); ++i) {
        const TruthRobot& r = robots[i];
        TeamCounters& c = counters_[static_cast<std::size_t>(r.team)];
        const double distance = (r.state.pos_m - b).norm() - kRobotRadius_m;
        const bool placed_long_ago = now_ns - placed_ns_ >= ns(config_.grace_s);
        if (stop) {
            if (placed_long_ago && distance < config_.stop_distance_m) ++c.legality.stop_distance;
            if (r.state.vel_mps.norm() > config_.stop_speed_mps) {
                ++c.legality.stop_speed;
                if (fouled_[i] == 0) {
                    fouled_[i] = 1;
                    foul(r.team, GameEventType::BotTooFastInStop, r.id, r.state.pos_m);
                }
            }
        }
        if (in_defense_area(r.state.pos_m, attack_sign(r.team), config_.defense_distance_m + kRobotRadius_m)) {
            ++c.legality.defense_area;
            if (fouled_[i] == 0) {
                fouled_[i] = 1;
                foul(r.team, GameEventType::AttackerTooCloseToDefenseArea, r.id, r.state.pos_m);
            }
        }
        if (kick_wait && placed_long_ago && r.team != kicker_ && distance < config_.stop_distance_m &&
            fouled_[i] == 0 && now_ns - kick_allowed_ns_ > ns(config_.grace_s)) {
            fouled_[i] = 1;
            foul(r.team, GameEventType::DefenderTooCloseToKickPoint, r.id, r.state.pos_m);
        }
    }
}

void GameController::advance_schedule(std::int64_t now_ns, const BallState& ball) {
    if (place_later_ && now_ns >= place_later_->first) {
        placement_ = place_later_->second;
        place_later_.reset();
        placed_ns_ = now_ns;  // the robots' time to keep their distance starts again
    }
    const bool in_half = msg_.stage == Stage::NormalFirstHalf || msg_.stage == Stage::NormalSecondHalf;
    if (in_half && now_ns >= stage_end_ns_) {
        running_ = false;
        kick_pending_ = false;
        place_later_.reset();
        placing_.reset();
        placed_m_.reset();
        if (msg_.stage == Stage::NormalFirstHalf) {
            msg_.stage = Stage::NormalHalfTime;
            pending_ = Pending::SecondHalf;
            pending_at_ns_ = now_ns + ns(config_.half_time_s);
        } else {
            msg_.stage = Stage::PostGame;
            pending_ = Pending::None;
        }
        msg_.stage_time_left_us.reset();
        command(Command::Halt, now_ns);
        return;
    }
    if (pending_ == Pending::None || now_ns < pending_at_ns_) return;
    const Pending what = pending_;
    pending_ = Pending::None;
    switch (what) {
        case Pending::None: break;
        case Pending::Stop:
            command(Command::Stop, now_ns);
            pending_ = Pending::Prepare;
            pending_at_ns_ = now_ns + ns(1.0);
            break;
        case Pending::Prepare:
            placement_ = Eigen::Vector2d(0.0, 0.0);
            msg_.designated_position_m = Eigen::Vector2d(0.0, 0.0);
            msg_.next_command = Command::NormalStart;
            command(for_team(pending_team_, Command::PrepareKickoffYellow, Command::PrepareKickoffBlue), now_ns);
            pending_ = Pending::Start;
            pending_at_ns_ = now_ns + ns(config_.prepare_s);
            break;
        case Pending::Start: {
            const Eigen::Vector2d spot = placed_m_.value_or(Eigen::Vector2d(0.0, 0.0));
            if (put_back_first(now_ns, ball, spot, Pending::Start)) break;
            if (msg_.stage == Stage::NormalFirstHalfPre || msg_.stage == Stage::NormalSecondHalfPre) {
                msg_.stage = msg_.stage == Stage::NormalFirstHalfPre ? Stage::NormalFirstHalf : Stage::NormalSecondHalf;
                stage_end_ns_ = now_ns + ns(config_.half_s);
            }
            msg_.next_command.reset();
            command(Command::NormalStart, now_ns);
            kick_pending_ = true;
            kicker_ = pending_team_;
            kick_spot_m = spot;
            placed_m_.reset();
            kick_allowed_ns_ = now_ns;
            break;
        }
        case Pending::Placement:
            command(for_team(pending_team_, Command::BallPlacementYellow, Command::BallPlacementBlue), now_ns);
            placing_ = Placing{pending_team_, now_ns, next_placement_second_try_};
            ++counters_[at(pending_team_)].placements.tried;
            std::fill(interfering_since_ns_.begin(), interfering_since_ns_.end(), -1);
            break;
        case Pending::FreeKick: {
            const Eigen::Vector2d spot =
                placed_m_.value_or(msg_.designated_position_m.value_or(Eigen::Vector2d(0.0, 0.0)));
            if (put_back_first(now_ns, ball, spot, Pending::FreeKick)) break;
            msg_.next_command.reset();
            command(for_team(pending_team_, Command::DirectFreeYellow, Command::DirectFreeBlue), now_ns);
            kick_pending_ = true;
            kicker_ = pending_team_;
            kick_spot_m = spot;
            placed_m_.reset();
            kick_allowed_ns_ = now_ns;
            break;
        }
        case Pending::SecondHalf:
            msg_.stage = Stage::NormalSecondHalfPre;
            blue_positive_ = !blue_positive_;
            command(Command::Stop, now_ns);
            pending_ = Pending::Prepare;
            pending_team_ = other(config_.first_kickoff);
            pending_at_ns_ = now_ns + ns(1.0);
            break;
    }
}

void GameController::update(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                            const std::vector<KickRecord>& kicks) {
    if (finished()) return;
    detect_touches(now_ns, ball, robots, kicks);
    if (running_ || kick_pending_) check_running(now_ns, ball);
    if (now_ns - last_check_ns_ >= kCheckPeriodNs) {
        last_check_ns_ = now_ns;
        check_stopped(now_ns, ball, robots);
        if (placing_) check_placement(now_ns, ball, robots);
    }
    advance_schedule(now_ns, ball);
}

// A ball pushed off its spot while the robots took their places (a kickoff's kicker
// standing at it, a bump) is put back before the kick is allowed, as the referee would:
// otherwise it counts as in play at once and, left in their half at our kickoff, our kicker
// may not reach it.
// A ball moved off its spot during STOP (pushed, or shot by a robot that ignored the
// stop) is put back, and the command waits until the teams have seen it lie there: a
// team that saw it move as the kick was allowed would take it for kicked, and play on.
// A few tries only, so a ball pushed off again and again cannot hold up the match.
bool GameController::put_back_first(std::int64_t now_ns, const BallState& ball, const Eigen::Vector2d& spot,
                                    Pending then) {
    if ((ball.pos_m.head<2>() - spot).norm() <= referee::kBallMovedDistance_m || put_backs_ >= kMaxPutBacks) {
        put_backs_ = 0;
        return false;
    }
    ++put_backs_;
    placement_ = spot;
    placed_ns_ = now_ns;
    pending_ = then;
    pending_at_ns_ = now_ns + ns(config_.put_back_settle_s);
    return true;
}

std::optional<Eigen::Vector2d> GameController::take_ball_placement() {
    auto p = placement_;
    placement_.reset();
    return p;
}

std::vector<Touch> GameController::take_touches() {
    std::vector<Touch> out;
    out.swap(touches_);
    return out;
}

bool GameController::message_due(std::int64_t now_ns) const {
    return changed_ || now_ns - last_message_ns_ >= ns(config_.message_period_s);
}

std::vector<std::uint8_t> GameController::message(std::int64_t now_ns) {
    last_message_ns_ = now_ns;
    changed_ = false;
    msg_.packet_timestamp_us = static_cast<std::uint64_t>(epoch_s_ * 1e6) + static_cast<std::uint64_t>(now_ns / 1000);
    msg_.blue_team_on_positive_half = blue_positive_;
    const bool in_half = msg_.stage == Stage::NormalFirstHalf || msg_.stage == Stage::NormalSecondHalf;
    if (in_half) msg_.stage_time_left_us = (stage_end_ns_ - now_ns) / 1000;
    if (kick_pending_)
        msg_.current_action_time_remaining_us = (kick_allowed_ns_ + ns(config_.kick_timeout_s) - now_ns) / 1000;
    else
        msg_.current_action_time_remaining_us.reset();
    return referee::encode_referee(msg_);
}

}  // namespace rd::sim
