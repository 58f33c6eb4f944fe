#include "rd/soccer/engine.hpp"

#include "rd/soccer/geometry.hpp"

#include <algorithm>

namespace rd::soccer {

namespace {

using referee::Phase;

constexpr double kTouch_m = kRobotRadius_m + kBallRadius_m + 0.02;  // a robot this close touched the ball
constexpr std::size_t kOpenSpots = 8;
constexpr double kLeaveDistance_m = 0.02;
constexpr double kRoundBallMargin_m = 0.15;
constexpr double kRobotSpacing_m =
    2.0 * kRobotRadius_m + 0.05;  // centre to centre, with the planner's clearance  // farther inside a forbidden zone
                                  // than this: leave it first

bool is_kick_taker(SkillId s) {
    return s == SkillId::KickoffKicker || s == SkillId::FreeKickTaker || s == SkillId::PenaltyKicker ||
           s == SkillId::Placer;
}

bool our_kick_phase(const Situation& s) {
    const Phase p = s.world().referee.game.phase;
    return s.world().referee.ours && (p == Phase::Kickoff || p == Phase::FreeKick || p == Phase::Penalty);
}

// The spare robots a play has no role for: the fallback play's roles, in order.
const Role& spare_role(std::size_t i) {
    const auto& roles = fallback_play().roles;
    return roles[i % roles.size()];
}

// A target on top of another robot cannot be reached (the route planner would stop short
// of it, wherever the rules are): moved clear of the robots first, then legalised.
Eigen::Vector2d clear_of_robots(const Eigen::Vector2d& target, std::uint8_t me, const Situation& s) {
    Eigen::Vector2d p = target;
    const auto push = [&](const world::Robot& r) {
        const Eigen::Vector2d d = p - r.pos_m;
        if (d.norm() >= kRobotSpacing_m) return;
        const Eigen::Vector2d dir = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(-1.0, 0.0);
        p = r.pos_m + dir * kRobotSpacing_m;
    };
    for (const world::Robot& r : s.world().theirs) push(r);
    for (const world::Robot& r : s.world().ours) {
        if (r.id != me) push(r);
    }
    return p;
}

// The way out of a forbidden zone that runs past the ball's keep-out (a penalty line on
// the far side of the ball) goes round it: first beside the ball on the robot's side.
Eigen::Vector2d around_ball_keepout(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const RobotRules& rules,
                                    const Situation& s) {
    if (!rules.ball_keepout_m || !s.ball_seen || (to - from).norm() < 1e-9) return to;
    const double r = *rules.ball_keepout_m + kRoundBallMargin_m;
    // Inside the keep-out, the straight way is the way out of it; outside, a way that does
    // not cut it needs no detour.
    if ((from - s.ball_m).norm() < *rules.ball_keepout_m) return to;
    if (distance_to_segment(s.ball_m, from, to) >= *rules.ball_keepout_m) return to;
    const Eigen::Vector2d d = (to - from).normalized();
    Eigen::Vector2d n(-d.y(), d.x());
    if (n.dot(from - s.ball_m) < 0.0) n = -n;
    const Eigen::Vector2d beside = s.ball_m + n * r;
    return (beside - from).norm() < kRoundBallMargin_m ? to : beside;
}

}  // namespace

Engine::Engine(const Playbook& book, const SoccerConfig& config)
    : config_(config), selector_(book, config.selection), assigner_(config.assignment) {}

void Engine::track_double_touch(const Situation& s) {
    const Phase phase = s.world().referee.game.phase;
    const bool kick_phase = our_kick_phase(s);
    if (our_kick_phase_ && !kick_phase && phase == Phase::Running && kick_taker_) double_touch_ = kick_taker_;
    our_kick_phase_ = kick_phase;
    if (!kick_phase) kick_taker_.reset();
    if (phase != Phase::Running) double_touch_.reset();
    if (!double_touch_ || !s.ball_seen) return;
    const auto touched_by_other = [&](const std::vector<world::Robot>& robots, bool ours) {
        return std::any_of(robots.begin(), robots.end(), [&](const world::Robot& r) {
            return (!ours || r.id != *double_touch_) && (r.pos_m - s.ball_m).norm() <= kTouch_m;
        });
    };
    if (touched_by_other(s.world().ours, true) || touched_by_other(s.world().theirs, false)) double_touch_.reset();
}

Decision Engine::tick(const world::Snapshot& snapshot) {
    const Situation s = analyse(snapshot, config_.possession);
    track_double_touch(s);
    Decision d;
    const Selection selection = selector_.select(s, snapshot.t_s);
    const Play& play = *selection.play;
    d.debug.play = play.name;
    d.debug.play_reason = selection.reason;

    // The robots we command: the goalkeeper first, then by id, up to max_robots.
    std::vector<world::Robot> field;
    const world::Robot* keeper = s.keeper_id ? s.ours(*s.keeper_id) : nullptr;
    const std::size_t limit = config_.max_robots - (keeper != nullptr && config_.max_robots > 0 ? 1 : 0);
    for (const world::Robot& r : snapshot.ours) {
        if (keeper != nullptr && r.id == keeper->id) continue;
        if (field.size() < limit) field.push_back(r);
    }
    const bool keeper_commanded = keeper != nullptr && config_.max_robots > 0;

    const std::vector<std::uint8_t> threats = rank_threats(s);
    // The open spots cost a field-wide search: only when a receiver or supporter needs them.
    const auto needs_spots = [](const std::vector<Role>& roles) {
        return std::any_of(roles.begin(), roles.end(),
                           [](const Role& r) { return r.skill == SkillId::Receiver || r.skill == SkillId::Support; });
    };
    const bool has_spares = field.size() > play.roles.size();
    const std::vector<Eigen::Vector2d> spots =
        needs_spots(play.roles) || (has_spares && needs_spots(fallback_play().roles)) ? rank_open_spots(s, kOpenSpots)
                                                                                      : std::vector<Eigen::Vector2d>{};
    SkillContext context{s, config_.skills, config_.robot, {}, threats, spots};
    std::vector<Eigen::Vector2d> wanted;
    wanted.reserve(play.roles.size());
    for (const Role& role : play.roles) wanted.push_back(wanted_position(role.skill, role.params, context));
    const std::vector<RoleAssignment> assigned = assigner_.assign(play, selection.changed, wanted, field);

    // Who does what: the goalkeeper, the play's roles, spares from the fallback play.
    struct Job {
        const world::Robot* robot;
        std::string role;
        SkillId skill;
        SkillParams params;
    };
    std::vector<Job> jobs;
    if (keeper_commanded) jobs.push_back({keeper, "goalkeeper", SkillId::Goalkeeper, {}});
    std::size_t spares = 0;
    for (const world::Robot& r : field) {
        const auto a =
            std::find_if(assigned.begin(), assigned.end(), [&](const auto& x) { return x.robot_id == r.id; });
        const Role& role = a != assigned.end() ? play.roles[a->role] : spare_role(spares++);
        jobs.push_back({&r, a != assigned.end() ? role.name : "spare:" + role.name, role.skill, role.params});
    }
    std::vector<TeamMate> team;
    for (const Job& j : jobs) team.push_back({j.robot->id, j.skill, j.robot->pos_m});
    context.team = team;

    std::vector<std::uint8_t> commanded;
    for (const Job& j : jobs) {
        const world::Robot& me = *j.robot;
        Intent intent = run_skill(j.skill, j.params, context, me);
        const RoleKind kind = j.skill == SkillId::Goalkeeper ? RoleKind::Goalkeeper
                              : is_kick_taker(j.skill)       ? RoleKind::KickTaker
                                                             : RoleKind::Other;
        if (kind == RoleKind::KickTaker && our_kick_phase(s)) kick_taker_ = me.id;
        const RobotRules rules = rules_for(s, kind, double_touch_ && *double_touch_ == me.id, config_.rules);
        const Eigen::Vector2d legal =
            legalize(clear_of_robots(intent.target_m, me.id, s), rules, s, config_.rules, me.pos_m);
        if ((legal - intent.target_m).norm() > 1e-6) {
            intent.target_m = legal;
            intent.target_vel_mps = Eigen::Vector2d::Zero();
            intent.velocity_mps.reset();
        }
        // Caught where the rules now forbid (the game stopped beside it, a zone moved over
        // it): first the nearest way out, then the skill's target.
        const Eigen::Vector2d out = legalize(me.pos_m, rules, s, config_.rules, me.pos_m);
        if ((out - me.pos_m).norm() > kLeaveDistance_m) {
            intent.target_m = around_ball_keepout(me.pos_m, out, rules, s);
            intent.target_vel_mps = Eigen::Vector2d::Zero();
            intent.velocity_mps.reset();
            intent.leaving = true;
        }
        RobotDebug debug;
        debug.id = me.id;
        debug.role = j.role;
        debug.skill = std::string(skill_spec(j.skill).name);
        d.commands.push_back(
            motion_.command(s, me, intent, rules, config_.robot, config_.rules, config_.charge, debug));
        d.debug.robots.push_back(std::move(debug));
        if (intent.mark) d.debug.marks.push_back(*intent.mark);
        if (intent.intercept) d.debug.intercepts.push_back(*intent.intercept);
        commanded.push_back(me.id);
    }
    motion_.forget_others(commanded);
    std::sort(d.commands.begin(), d.commands.end(),
              [](const auto& a, const auto& b) { return a.robot_id < b.robot_id; });
    std::sort(d.debug.robots.begin(), d.debug.robots.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    return d;
}

}  // namespace rd::soccer
