#include "rd/motion/route.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "route_graph.hpp"
#include "route_motion.hpp"
#include "route_world.hpp"

namespace rd::motion {
namespace {

constexpr double kSideSwitchPenalty_s = 1.0;  // a way on the other side must be this much faster
constexpr double kBrakeHorizon_s = 0.3;       // a robot hit sooner than this on every way: brake
// A way that hits nothing for this long, and not before its via point, is taken when no way is
// clear to the end (crowded goals): it is replanned every frame, long before the hit.
constexpr double kTolerableHit_s = 1.0;
constexpr double kLateHitPenalty_s = 0.5;
constexpr double kSoftDepthPenalty_s_per_m = 20;  // a way 1 cm deeper into a rule zone must be 0.2 s faster
constexpr double kLeaveSlack_s = 0.15;            // a way may leave what it starts in this much later than the soonest
constexpr double kExitGap_m = 0.02;               // the way out ends this far outside
constexpr int kGraphTries = 3;                    // shortest-way searches, each round more discs
constexpr double kPassed_m = 0.1;                 // a via point this near is passed
constexpr double kScreenSlack_m = 0.03;           // see one_via_ways()
constexpr std::size_t kMaxOneVia = 6;
// A way on another side than last frame's is first looked for with this much room more: one
// that is only just clear does not make the robot choose a side (and switch back the next
// frame); it is taken only when no roomier one is found.
constexpr double kSwitchClearance_m = 0.03;

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string check(const RouteRequest& r) {
    if (!finite(r.robot.pos) || !finite(r.robot.vel) || !finite(r.to) || !finite(r.to_vel)) return "non-finite input";
    if (!(r.limits.v_max_mps > 0 && r.limits.accel_mps2 > 0 && r.limits.decel_mps2 > 0) ||
        !std::isfinite(r.limits.v_max_mps + r.limits.accel_mps2 + r.limits.decel_mps2)) {
        return "limits must be positive and finite";
    }
    if (!(r.period_s >= 1e-4) || !std::isfinite(r.period_s)) return "period must be at least 0.1 ms";
    const auto bad = [](const Obstacle& o) {
        return !finite(o.pos) || !finite(o.vel) || !(o.radius_m >= 0) || !std::isfinite(o.radius_m);
    };
    if (std::any_of(r.obstacles.begin(), r.obstacles.end(), bad) || (r.avoid_ball && bad(r.ball))) {
        return "bad obstacle";
    }
    return {};
}

// A quick estimate of a trajectory's time: the 1-D profile along the straight line (the
// velocities projected on it), to rank the ways before planning them.
double straight_time(const State2D& from, const Eigen::Vector2d& to, const Eigen::Vector2d& to_vel, const Limits& l) {
    const Eigen::Vector2d d = to - from.pos;
    const double n = d.norm();
    if (n == 0) return 0;
    const Eigen::Vector2d e = d / n;
    return Profile1D::min_time(0, from.vel.dot(e), n, to_vel.dot(e), l.v_max_mps, l.accel_mps2, l.decel_mps2);
}

int side_of(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& p) {
    const Eigen::Vector2d a = to - from, b = p - from;
    return a.x() * b.y() - a.y() * b.x() >= 0 ? 1 : -1;
}

// A way to the goal: its motion (from the origin of the search), the via points it passes,
// how it fares and what it costs.
struct Way {
    RouteMotion motion;
    std::array<Eigen::Vector2d, RouteMotion::kMaxLegs> vias{};
    int via_count = 0;
    int side = 0;
    double cost = kNever;  // time plus penalties
    RouteWorld::Check check;
    bool valid = false;
};

// Where a search starts: a state at an absolute time, and how it may treat the zones there.
struct Origin {
    State2D state;
    double t0 = 0;
    const RouteWorld::Start* start = nullptr;
    int max_vias = RouteMotion::kMaxLegs - 1;
};

// The planner's memory, read by a search and written from its choice.
struct Memory {
    std::span<const Eigen::Vector2d> previous_vias;  // last frame's, those still ahead
    int previous_side = 0;
};

// The ways from one origin to the goal: direct, through one via point beside what the
// direct way hits first, then the shortest way round the discs in the way; the first clear
// one (cheapest first) wins, else the best of the faulty ones.
class Search {
   public:
    Search(const RouteRequest& r, const RouteWorld& world, const Eigen::Vector2d& goal, const Eigen::Vector2d& goal_vel,
           const Origin& origin, const Memory& memory)
        : r_(r), world_(world), goal_(goal), goal_vel_(goal_vel), o_(origin), memory_(memory) {}

    const Way& run();

   private:
    bool try_way(std::span<const Eigen::Vector2d> vias, double estimate, int side);
    [[nodiscard]] double estimate_of(std::span<const Eigen::Vector2d> vias) const;
    void one_via_ways(const Way& direct);
    void shortest_ways();
    [[nodiscard]] const Way& choice() const;
    const Way& finish();

    const RouteRequest& r_;
    const RouteWorld& world_;
    Eigen::Vector2d goal_, goal_vel_;
    Origin o_;
    const Memory& memory_;
    Way clear_, switch_, tight_, soft_least_, tolerable_, least_bad_, chosen_;
    double soft_least_cost_ = kNever;
    std::vector<int> hit_discs_;  // what the ways tried hit, for the shortest-way search
    Way trial_;
};

// Plans and checks one way; true when it is clear (and then the choice).
bool Search::try_way(std::span<const Eigen::Vector2d> vias, double estimate, int side) {
    // Once a way that switches sides is clear, only a way on the old side can still win
    // (the ways come cheapest first).
    if (switch_.valid && side != memory_.previous_side) return false;
    Way& w = trial_;
    w = Way{};
    if (o_.max_vias < static_cast<int>(vias.size())) return false;
    std::copy(vias.begin(), vias.end(), w.vias.begin());
    w.via_count = static_cast<int>(vias.size());
    w.side = side;
    w.cost = estimate;
    w.valid = true;
    // Leg by leg: a way whose leg to a via point already hits a robot is planned no further.
    RouteWorld::Checker checker(world_, o_.t0, *o_.start, true, {o_.state.pos, goal_});
    State2D at = o_.state;
    bool going = true;
    for (std::size_t i = 0; i < vias.size() && going; ++i) {
        if (!add_leg(at, vias[i], i + 1 < vias.size() ? vias[i + 1] : goal_, r_.limits, w.motion)) {
            w.valid = false;
            return false;
        }
        going = checker.extend(w.motion);
    }
    if (going) {
        w.motion.add(Trajectory2D::plan(at, goal_, goal_vel_, r_.limits));
        checker.extend(w.motion);
    }
    w.check = checker.result();
    if (w.check.clear()) {
        // Last frame's side wins at once (none is a side too), and so does a way with room to
        // spare that needs no side (direct) or chooses one; one that only just clears, or
        // switches sides, is kept while the ways on the old side are tried.
        const bool roomy = w.check.margin >= kSwitchClearance_m;
        if (side == memory_.previous_side || (roomy && (side == 0 || memory_.previous_side == 0))) {
            clear_ = w;
            return true;
        }
        Way& keep = roomy ? switch_ : tight_;
        if (!keep.valid || w.cost < keep.cost) keep = w;
        return false;
    }
    const int zone = w.check.first_zone;
    if (world_.is_disc(zone) && std::find(hit_discs_.begin(), hit_discs_.end(), zone) == hit_discs_.end()) {
        hit_discs_.push_back(zone);
    }
    if (!std::isfinite(w.check.hard_hit)) {  // only rule zones: the least deep, time counted too
        const double c = w.cost + kSoftDepthPenalty_s_per_m * w.check.soft_depth;
        if (c < soft_least_cost_) soft_least_cost_ = c, soft_least_ = w;
        return false;
    }
    const double hit = w.check.hard_hit - o_.t0;
    const double first_leg = vias.empty() ? 0.0 : w.motion.leg(0).duration();
    if (hit >= std::max(kTolerableHit_s, first_leg) && w.cost + kLateHitPenalty_s < tolerable_.cost) {
        tolerable_ = w;
        tolerable_.cost += kLateHitPenalty_s;
    }
    // Latest hit, the side taken last frame first unless the other hits much later.
    const auto bonus = [&](const Way& x) {
        return (memory_.previous_side != 0 && x.side == memory_.previous_side) ? kSideSwitchPenalty_s : 0.0;
    };
    if (!least_bad_.valid || w.check.hard_hit + bonus(w) > least_bad_.check.hard_hit + bonus(least_bad_)) {
        least_bad_ = w;
    }
    return false;
}

void Search::one_via_ways(const Way& direct) {
    // Last frame's way (its via points still ahead), tried in its place among the others.
    const std::span<const Eigen::Vector2d> previous = memory_.previous_vias;
    const bool previous_fits = !previous.empty() && static_cast<int>(previous.size()) <= o_.max_vias &&
                               std::all_of(previous.begin(), previous.end(),
                                           [&](const Eigen::Vector2d& v) { return world_.allowed(v, o_.t0); });
    const Eigen::Vector2d from = o_.state.pos;
    if (direct.check.clear()) {  // only just clear: nothing hit to pass beside, last frame's way may still win
        if (previous_fits) try_way(previous, estimate_of(previous), side_of(from, goal_, previous.front()));
        return;
    }
    const double t_hit = direct.check.first_time;
    const Eigen::Vector2d hit_point = direct.motion.at(t_hit - o_.t0).pos;
    const RouteWorld::Hit what = world_.what_is_hit(direct.check.first_zone, hit_point, t_hit);
    Eigen::Vector2d across = goal_ - from;
    across = across.norm() > 1e-9 ? Eigen::Vector2d(-across.y(), across.x()) / across.norm() : Eigen::Vector2d(0, 1);
    std::array<Eigen::Vector2d, 16> vias;
    std::size_t count = 0;
    for (double k : {1.0, 1.6, 2.5}) {
        for (int s : {1, -1}) vias[count++] = what.centre + s * across * (k * what.radius + 0.05);
    }
    // Wide ways round a crowd: beside the middle of the way.
    const Eigen::Vector2d middle = 0.5 * (from + goal_);
    for (double k : {1.0, 2.0}) {
        for (int s : {1, -1}) vias[count++] = middle + s * across * k;
    }
    const double area_margin = r_.robot_radius_m + r_.clearance_m + 0.08;
    const double hx = 0.5 * r_.field.length_m, inner = hx - r_.field.defense_depth_m - area_margin;
    const double hy = 0.5 * r_.field.defense_width_m + area_margin;
    for (double sx : {-1.0, 1.0}) {  // around a defense area: its corners
        if (!what.area || (sx < 0 && !r_.avoid_our_defense) || (sx > 0 && !r_.avoid_their_defense)) continue;
        for (double sy : {-1.0, 1.0}) vias[count++] = {sx * inner, sy * hy};
    }
    struct Option {
        Eigen::Vector2d via;
        int side;
        double estimate;
    };
    std::array<Option, 16> options;
    std::size_t n = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector2d& via = vias[i];
        if (!world_.allowed(via, o_.t0)) continue;
        // A via point whose straight way in or on runs through a standing disc is not tried
        // (its trajectory could only miss the disc by luck).
        if (world_.crosses_standing_disc(from, via, kScreenSlack_m) ||
            world_.crosses_standing_disc(via, goal_, kScreenSlack_m)) {
            continue;
        }
        const Eigen::Vector2d pass = via_velocity(o_.state, via, goal_, r_.limits);
        const int side = side_of(from, goal_, via);
        double estimate =
            straight_time(o_.state, via, pass, r_.limits) + straight_time({via, pass}, goal_, goal_vel_, r_.limits);
        if (memory_.previous_side != 0 && side != memory_.previous_side) estimate += kSideSwitchPenalty_s;
        options[n++] = {via, side, estimate};
    }
    std::sort(options.begin(), options.begin() + static_cast<std::ptrdiff_t>(n),
              [](const Option& a, const Option& b) { return a.estimate < b.estimate; });
    const double previous_estimate = previous_fits ? estimate_of(previous) : kNever;
    bool previous_tried = !previous_fits;
    // The cheapest few: past them a crowd is in the way, which the shortest-way search is for.
    n = std::min(n, kMaxOneVia);
    for (std::size_t i = 0; i < n; ++i) {
        if (!previous_tried && previous_estimate <= options[i].estimate) {
            previous_tried = true;
            if (try_way(previous, previous_estimate, side_of(from, goal_, previous.front()))) return;
        }
        if (try_way(std::span(&options[i].via, 1), options[i].estimate, options[i].side)) return;
    }
    if (!previous_tried) try_way(previous, previous_estimate, side_of(from, goal_, previous.front()));
}

// The straight-line estimate of a way through `vias`, plus the penalty for another side.
double Search::estimate_of(std::span<const Eigen::Vector2d> vias) const {
    double estimate = 0;
    State2D at = o_.state;
    for (std::size_t i = 0; i < vias.size(); ++i) {
        const Eigen::Vector2d pass = via_velocity(at, vias[i], i + 1 < vias.size() ? vias[i + 1] : goal_, r_.limits);
        estimate += straight_time(at, vias[i], pass, r_.limits);
        at = {vias[i], pass};
    }
    estimate += straight_time(at, goal_, goal_vel_, r_.limits);
    const int side = vias.empty() ? 0 : side_of(o_.state.pos, goal_, vias.front());
    if (memory_.previous_side != 0 && side != 0 && side != memory_.previous_side) estimate += kSideSwitchPenalty_s;
    return estimate;
}

// The discs where they will be about when the robot gets near them, the areas it must keep
// out of and the field: the shortest way round, more discs each try (those it turned out to
// cut through, and those that the way found then hit).
void Search::shortest_ways() {
    GraphScene scene;
    const Eigen::Vector2d from = o_.state.pos;
    const double pace = std::max(r_.limits.v_max_mps, 0.5);
    std::vector<int> discs;  // zone of each scene disc
    for (int z = 0; z < world_.zone_count(); ++z) {
        if (!world_.is_disc(z)) continue;
        const double reach = (world_.centre(z, o_.t0) - from).norm() / pace;
        scene.discs.push_back({world_.centre(z, o_.t0 + std::min(reach, r_.prediction_horizon_s)), world_.radius(z)});
        discs.push_back(z);
    }
    const double margin = r_.robot_radius_m + r_.clearance_m;
    const double hx = 0.5 * r_.field.length_m, hy = 0.5 * r_.field.width_m;
    const double dx = r_.field.defense_depth_m, dy = 0.5 * r_.field.defense_width_m;
    const double corner = margin + 0.08;
    if (r_.avoid_our_defense) {
        scene.areas.push_back({{-hx - margin, -dy - margin}, {-hx + dx + margin, dy + margin}});
        for (double sy : {-1.0, 1.0}) scene.corners.emplace_back(-hx + dx + corner, sy * (dy + corner));
    }
    if (r_.avoid_their_defense) {
        scene.areas.push_back({{hx - dx - margin, -dy - margin}, {hx + margin, dy + margin}});
        for (double sy : {-1.0, 1.0}) scene.corners.emplace_back(hx - dx - corner, sy * (dy + corner));
    }
    const double fm = r_.stay_in_field ? r_.field_margin_m : r_.field.boundary_m - r_.robot_radius_m;
    scene.field = {{-hx - fm, -hy - fm}, {hx + fm, hy + fm}};

    const auto scene_index = [&](int zone) {
        return static_cast<int>(std::find(discs.begin(), discs.end(), zone) - discs.begin());
    };
    std::vector<int> round;
    for (const int z : hit_discs_) round.push_back(scene_index(z));
    std::vector<Eigen::Vector2d> vias;
    std::vector<int> blockers;
    const int room = o_.max_vias;
    std::vector<Eigen::Vector2d> tried;
    for (int attempt = 0; attempt < kGraphTries; ++attempt) {
        blockers.clear();
        const bool found = shortest_way(scene, from, goal_, round, vias, blockers);
        if (found && !vias.empty()) {
            if (static_cast<int>(vias.size()) > room) vias.resize(static_cast<std::size_t>(room));
            if (vias == tried) return;  // the same way again: more discs did not change it
            tried = vias;
            const double estimate = estimate_of(vias);
            const int side = side_of(from, goal_, vias.front());
            if (try_way(vias, estimate, side) || switch_.valid || tight_.valid) return;
            const int zone = trial_.check.first_zone;
            if (world_.is_disc(zone)) blockers.push_back(scene_index(zone));
        }
        std::size_t before = round.size();
        for (const int b : blockers) {
            if (std::find(round.begin(), round.end(), b) == round.end()) round.push_back(b);
        }
        if (round.size() == before) return;  // nothing new to go round
    }
}

const Way& Search::choice() const {
    if (clear_.valid) return clear_;
    // Switching sides costs as much as a late hit on the old side: the cheaper of the two.
    if (switch_.valid) return tolerable_.valid && tolerable_.cost < switch_.cost ? tolerable_ : switch_;
    if (tight_.valid) return tight_;
    if (soft_least_.valid) return soft_least_;
    if (tolerable_.valid) return tolerable_;
    return least_bad_;
}

const Way& Search::run() {
    const std::array<Eigen::Vector2d, 0> none{};
    if (!try_way(none, straight_time(o_.state, goal_, goal_vel_, r_.limits), 0)) {
        const Way direct = trial_;
        one_via_ways(direct);
        // The shortest-way search only when no way at all is clear.
        if (!clear_.valid && !switch_.valid && !tight_.valid) shortest_ways();
    }
    return finish();
}

const Way& Search::finish() {
    chosen_ = choice();
    // A faulty way was planned only up to its hit: the rest of it now.
    if (chosen_.motion.legs() < chosen_.via_count + 1) {
        chosen_.motion = RouteMotion{};
        chain(o_.state, std::span(chosen_.vias.data(), static_cast<std::size_t>(chosen_.via_count)), goal_, goal_vel_,
              r_.limits, chosen_.motion);
    }
    return chosen_;
}

}  // namespace

State2D Route::sample(double t) const {
    if (legs.empty()) return {};
    double start = 0;
    for (std::size_t i = 0; i + 1 < legs.size(); ++i) {
        if (t <= start + legs[i].duration()) return legs[i].at(t - start);
        start += legs[i].duration();
    }
    return legs.back().at(t - start);
}

void RoutePlanner::reset() {
    previous_vias_.clear();
    previous_side_ = 0;
}

Route RoutePlanner::plan(const RouteRequest& r) {
    Route route;
    if (std::string problem = check(r); !problem.empty()) {
        route.reason = std::move(problem);
        return route;
    }
    const RouteWorld world(r);
    // Where the obstacles will be about when the robot gets there.
    const Eigen::Vector2d goal = world.nearest_allowed(r.to, straight_time(r.robot, r.to, r.to_vel, r.limits));
    route.goal_moved = goal != r.to;
    const Eigen::Vector2d goal_vel = route.goal_moved ? Eigen::Vector2d(0, 0) : r.to_vel;
    // Last frame's via points, less those the robot has passed (or is at).
    std::size_t passed = 0;
    while (passed < previous_vias_.size()) {
        const Eigen::Vector2d& v = previous_vias_[passed];
        const Eigen::Vector2d next = passed + 1 < previous_vias_.size() ? previous_vias_[passed + 1] : r.to;
        if ((v - r.robot.pos).norm() > kPassed_m && (v - r.robot.pos).dot(next - v) > 0) break;
        ++passed;
    }
    const Memory memory{std::span(previous_vias_).subspan(passed), previous_side_};

    RouteWorld::Start start = world.start_at(r.robot.pos, 0, true, kNever);
    world.allow_braking(start, r.robot, r.limits);
    RouteMotion motion;
    RouteWorld::Check result;
    std::vector<Eigen::Vector2d> vias;
    int side = 0;
    bool chose_via = false;
    std::vector<Eigen::Vector2d> way_vias;  // the way's own via points (after the way out)
    if (start.leaves_any()) {
        // Inside something: the way out that leaves soonest (to the nearest point outside),
        // unless the direct way leaves nearly as soon.
        route.leaving = true;
        const Eigen::Vector2d exit = world.nearest_allowed(r.robot.pos, 0, kExitGap_m);
        const Eigen::Vector2d exit_vel = via_velocity(r.robot, exit, goal, r.limits);
        const Trajectory2D out = Trajectory2D::plan(r.robot, exit, exit_vel, r.limits);
        start.deadline = out.duration() + kLeaveSlack_s;
        RouteMotion direct;
        const std::array<Eigen::Vector2d, 0> none{};
        chain(r.robot, none, goal, goal_vel, r.limits, direct);
        const RouteWorld::Check direct_check = world.check(direct, 0, start, true);
        if (direct_check.clear()) {
            motion = direct;
            result = direct_check;
        } else {
            motion.add(out);
            const RouteWorld::Check out_check = world.check(motion, 0, start, true);
            const RouteWorld::Start beyond = world.start_at(exit, out.duration(), false, kNever);
            Search search(r, world, goal, goal_vel,
                          {{exit, exit_vel}, out.duration(), &beyond, RouteMotion::kMaxLegs - 2}, memory);
            const Way& way = search.run();
            for (int i = 0; i < way.motion.legs(); ++i) motion.add(way.motion.leg(i));
            vias.push_back(exit);
            for (int i = 0; i < way.via_count; ++i) vias.push_back(way.vias[static_cast<std::size_t>(i)]);
            result = way.check;
            if (!out_check.clear()) {  // the way out itself hits something on its way
                result.hard_hit = std::min(result.hard_hit, out_check.hard_hit);
                result.soft_hit = std::min(result.soft_hit, out_check.soft_hit);
                result.soft_depth = std::max(result.soft_depth, out_check.soft_depth);
                if (out_check.first_time < result.first_time) {
                    result.first_time = out_check.first_time, result.first_zone = out_check.first_zone;
                }
            }
            side = way.side;
            chose_via = way.via_count > 0;
            way_vias.assign(way.vias.begin(), way.vias.begin() + way.via_count);
        }
    } else {
        Search search(r, world, goal, goal_vel, {r.robot, 0, &start}, memory);
        const Way& way = search.run();
        motion = way.motion;
        result = way.check;
        for (int i = 0; i < way.via_count; ++i) vias.push_back(way.vias[static_cast<std::size_t>(i)]);
        side = way.side;
        chose_via = way.via_count > 0;
        way_vias.assign(way.vias.begin(), way.vias.begin() + way.via_count);
    }

    route.legs.reserve(static_cast<std::size_t>(motion.legs()));
    for (int i = 0; i < motion.legs(); ++i) route.legs.push_back(motion.leg(i));
    route.has_via = !vias.empty();
    route.side = chose_via ? side : 0;
    route.duration_s = motion.duration();
    route.path.reserve(vias.size() + 2);
    route.path.push_back(r.robot.pos);
    route.path.insert(route.path.end(), vias.begin(), vias.end());
    route.path.push_back(goal);
    route.collision_free = result.clear();
    route.hits_hard = std::isfinite(result.hard_hit);
    route.soft_depth_m = result.soft_depth;
    route.command_vel = route.sample(r.period_s).vel;
    if (route.hits_hard && result.hard_hit < kBrakeHorizon_s) {
        const double v = r.robot.vel.norm(), dv = r.limits.decel_mps2 * r.period_s;
        route.command_vel = v > dv ? Eigen::Vector2d(r.robot.vel * ((v - dv) / v)) : Eigen::Vector2d(0, 0);
    }
    // A clear way straight to the goal ends the memory; a faulty one keeps it (the way round
    // is still what the robot will take once the crowd moves).
    if (chose_via || route.collision_free) {
        previous_vias_ = std::move(way_vias);
        previous_side_ = chose_via ? side : 0;
    }
    route.ok = true;
    return route;
}

}  // namespace rd::motion
