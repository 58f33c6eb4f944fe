#include "rd/sim/match.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <tuple>

namespace rd::sim {

namespace {

constexpr std::int64_t kMsNs = 1'000'000;
constexpr double kStoppedSpeed_mps = 0.05;
constexpr std::size_t kMaxLatencySamples = 200'000;
constexpr auto kMaxLag = std::chrono::milliseconds(100);  // behind the pace by more: not made up

std::size_t at(TeamColor t) { return static_cast<std::size_t>(t); }
std::int64_t epoch_ns() { return static_cast<std::int64_t>(kEpoch_s) * 1'000'000'000; }

}  // namespace

GameConfig game_for_duration(double duration_s, GameConfig g) {
    // Before each half: 1.5 s (first) / 1 s (second) of STOP, then the kickoff's preparation.
    g.half_time_s = duration_s >= 60.0 ? g.half_time_s : 1.0;
    const double overhead = g.half_time_s + 2.5 + 2.0 * g.prepare_s;
    g.half_s = std::max(1.0, 0.5 * (duration_s - overhead));
    return g;
}

Match::Match(const MatchConfig& config) : config_(config), clock_(epoch_ns()) {}

Result<std::unique_ptr<Match>, MatchError> Match::create(const MatchConfig& config, std::array<TeamSetup, 2> setups,
                                                         TeamColor latency_team) {
    std::unique_ptr<Match> m(new Match(config));
    m->latency_team_ = latency_team;
    m->world_ = std::make_unique<SimWorld>(config.world);
    m->vision_ = std::make_unique<VisionEmitter>(config.world.field, config.world.ball, config.vision,
                                                 config.world.seed, kEpoch_s);
    m->gc_ = std::make_unique<GameController>(config.world.field, config.game, kEpoch_s);
    m->stats_ = std::make_unique<MatchStats>(config.world.field);
    Match* self = m.get();
    if (config.external[at(latency_team)])
        return fail(MatchError::Setup, "the latency team must be one of ours, not external");
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        if (config.external[at(team)]) continue;
        TeamSetup& s = setups[at(team)];
        s.color = team;
        if (team == latency_team) {
            auto user = s.hooks.on_tick;
            s.hooks.on_tick = [self, user](const world::Snapshot& snap, const soccer::Decision& d,
                                           const loop::CommandBatch& b) {
                if (self->sent_.size() < 64) {
                    const auto capture = static_cast<std::int64_t>(std::llround((snap.t_capture_s - kEpoch_s) * 1e9));
                    self->sent_.push_back({b.frame.sequence, capture, b.sent_ns - epoch_ns()});
                }
                if (user) user(snap, d, b);
            };
        }
        auto host = TeamHost::open(*m->world_, std::move(s), m->clock_);
        if (!host)
            return fail(MatchError::Setup,
                        std::string(team == TeamColor::Yellow ? "yellow" : "blue") + ": " + host.message());
        m->teams_[at(team)] = std::move(host.value());
        auto v = UdpSender::open("127.0.0.1", m->teams_[at(team)]->vision_port());
        auto r = UdpSender::open("127.0.0.1", m->teams_[at(team)]->referee_port());
        if (!v || !r) return fail(MatchError::Setup, std::string("udp: ") + (v ? r.message() : v.message()));
        m->vision_out_[at(team)].push_back(std::move(v.value()));
        m->referee_out_[at(team)].push_back(std::move(r.value()));
    }
    for (const auto& a : config.publish_vision) {
        auto s = UdpSender::open(a);
        if (!s) return fail(MatchError::Setup, "--publish-vision: " + s.message());
        m->publish_vision_.push_back(std::move(s.value()));
    }
    for (const auto& a : config.publish_referee) {
        auto s = UdpSender::open(a);
        if (!s) return fail(MatchError::Setup, "--publish-referee: " + s.message());
        m->publish_referee_.push_back(std::move(s.value()));
    }
    for (const LinkCut& c : config.cuts) {
        if (c.robot_id >= config.world.field.robots_per_team)
            return fail(MatchError::Setup, "a link cut names no robot on the field");
        CutResult r;
        r.cut = c;
        m->cuts_.push_back(r);
    }
    m->remote_ = std::make_unique<RemoteDriver>(*m->world_, config.external);
    if (config.control_ports) {
        auto p = ControlPorts::open(*config.control_ports, *m->remote_);
        if (!p) return fail(MatchError::Setup, "control ports: " + p.message());
        m->ports_ = std::move(p.value());
    }
    if (config.parallel_teams && m->teams_[0] && m->teams_[1]) m->side_ = std::make_unique<SideWorker>();
    m->link_state_.assign(2 * config.world.field.robots_per_team, 0);
    m->place_start();
    m->world_->physics().place_ball({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    m->world_->power_on();
    return m;
}

void Match::place_start() {
    const FieldConfig& f = config_.world.field;
    const std::size_t n = f.robots_per_team;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        const double own = -gc_->attack_sign(team);  // the side of our goal
        for (std::size_t id = 0; id < n; ++id) {
            Eigen::Vector2d p;
            if (id == 0) {
                p = {own * (0.5 * f.length_m - 0.15), 0.0};
            } else {
                const double row = static_cast<double>((id - 1) % 2);
                const double k = static_cast<double>(id - 1) / std::max<double>(1.0, static_cast<double>(n - 2));
                p = {own * (0.5 + (0.25 + 0.25 * row) * 0.5 * f.length_m * 0.8), (k - 0.5) * (f.width_m - 1.0)};
            }
            world_->place_robot(team, id, p, own > 0 ? 3.14159265358979 : 0.0);
        }
    }
}

void Match::steer(MatchControl& control, Pace& pace) {
    bool held = false;
    for (;;) {
        const std::vector<Placement> placements = control.take_placements();
        for (const Placement& p : placements) place(p);
        // Held: the frames captured before it (on their way) and one captured after it.
        if (!placements.empty() && control.paused())
            for (std::size_t i = 0; i <= captures_in_flight(); ++i) control.step();
        if (!control.holding()) break;
        held = true;
        control.wait_while_held();
    }
    if (held) pace = {std::chrono::steady_clock::now(), world_->now_ns(), control.speed()};
}

std::size_t Match::captures_in_flight() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < vision_pending_.size(); ++i)
        if (i == 0 || vision_pending_[i].deliver_ns != vision_pending_[i - 1].deliver_ns) ++n;
    return n;
}

void Match::place(const Placement& p) {
    if (!p.robot_team) {
        world_->teleport_ball({p.pos_m.x(), p.pos_m.y(), 0.0}, {0.0, 0.0, 0.0});
        return;
    }
    const double theta = p.theta_rad.value_or(world_->robot_state(*p.robot_team, p.robot_id).theta_rad);
    world_->place_robot(*p.robot_team, p.robot_id, p.pos_m, theta);
}

void Match::keep_pace(Pace& pace, double speed, std::int64_t now_ns) const {
    using Clock = std::chrono::steady_clock;
    if (speed != pace.speed) pace = {Clock::now(), now_ns, speed};
    if (speed <= 0.0 || now_ns % (10 * kMsNs) != 0) return;
    const double ahead_s = static_cast<double>(now_ns - pace.sim_ns) * 1e-9 / speed;
    const auto due = pace.wall + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ahead_s));
    // Fallen behind (a slow machine, a busy moment): the pace goes on from here rather than
    // racing to make the time up, which a person watching would see as a sudden fast-forward.
    if (const auto now = Clock::now(); now > due + kMaxLag) {
        pace = {now, now_ns, speed};
        return;
    }
    std::this_thread::sleep_until(due);
}

const std::vector<TruthRobot>& Match::truth() {
    truth_.clear();
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
        for (std::size_t id = 0; id < world_->robots_per_team(); ++id)
            truth_.push_back({team, static_cast<std::uint8_t>(id), world_->robot_state(team, id)});
    return truth_;
}

Result<Ok, MatchError> Match::deliver(std::int64_t now_ns) {
    std::size_t due = 0;
    while (due < vision_pending_.size() && vision_pending_[due].deliver_ns <= now_ns) ++due;
    // Before the teams read it: a step asked for while they do is for the next frame.
    if (due > 0 && control_ != nullptr) control_->on_frame();
    vision_due_.clear();
    for (std::size_t i = 0; i < due; ++i) vision_due_.emplace_back(vision_pending_[i].bytes);
    referee_due_.clear();
    if (gc_->message_due(now_ns)) {
        referee_message_ = gc_->message(now_ns);
        referee_due_.emplace_back(referee_message_);
    }
    // Each team's datagrams (a frame's camera packets in one system call), then its loop
    // takes exactly those: with two threads, each team's sending too is on its own.
    std::array<loop::UdpSource::Waiting, 2> sent{};
    std::array<Result<Ok, MatchError>, 2> received{Ok{}, Ok{}};
    const auto send_and_receive = [&](std::size_t t) {
        for (auto [to, batch, count] : {std::tuple{&vision_out_[t], &vision_due_, &sent[t].vision},
                                        std::tuple{&referee_out_[t], &referee_due_, &sent[t].referee}}) {
            if (batch->empty()) continue;
            for (UdpSender& u : *to) {
                if (auto s = u.send(*batch); !s) {
                    received[t] = fail(MatchError::Run, s.message());
                    return;
                }
                *count += batch->size();
            }
        }
        if (!teams_[t] || sent[t].vision + sent[t].referee == 0) return;
        if (auto r = teams_[t]->receive(sent[t]); !r) received[t] = fail(MatchError::Run, r.message());
    };
    const auto start = std::chrono::steady_clock::now();
    // A vision frame's loops side by side; a referee message alone is less work than
    // handing it over.
    if (side_ && teams_[0] && teams_[1] && due > 0) {
        side_->run_beside([&] { send_and_receive(1); }, [&] { send_and_receive(0); }, next_frame_expected(due, start));
    } else {
        send_and_receive(0);
        send_and_receive(1);
    }
    // Other programs listening (nobody listening is no error).
    for (UdpSender& u : publish_vision_) (void)u.send(vision_due_);
    for (UdpSender& u : publish_referee_) (void)u.send(referee_due_);
    vision_pending_.erase(vision_pending_.begin(), vision_pending_.begin() + static_cast<std::ptrdiff_t>(due));
    for (const auto& r : received)
        if (!r) return r;
    if (sent[0].vision + sent[0].referee + sent[1].vision + sent[1].referee == 0) return Ok{};
    host_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (due > 0) ++frames_;
    return Ok{};
}

SideWorker::Clock::time_point Match::next_frame_expected(std::size_t due, SideWorker::Clock::time_point now) {
    const std::int64_t now_ns = world_->now_ns();
    const std::int64_t next_ns =
        due < vision_pending_.size()
            ? vision_pending_[due].deliver_ns
            : vision_->next_frame_ns() + static_cast<std::int64_t>(std::llround(config_.vision.latency_s * 1e9));
    // At the pace since the last frame: the wall time a simulated nanosecond took.
    SideWorker::Clock::time_point expected{};
    if (last_frame_ns_ > 0 && now_ns > last_frame_ns_ && next_ns > now_ns) {
        const double wall_per_ns =
            static_cast<double>((now - last_frame_wall_).count()) / static_cast<double>(now_ns - last_frame_ns_);
        expected = now + SideWorker::Clock::duration(
                             static_cast<SideWorker::Clock::rep>(wall_per_ns * static_cast<double>(next_ns - now_ns)));
    }
    last_frame_ns_ = now_ns;
    last_frame_wall_ = now;
    return expected;
}

void Match::watch_latency(std::int64_t now_ns) {
    if (sent_.empty()) return;
    const simboard::SimRobot& r = world_->robot(latency_team_, 1 % world_->robots_per_team());
    if (!r.powered()) return;
    const std::uint16_t seq = r.firmware().link().status().last_sequence;
    for (auto it = sent_.begin(); it != sent_.end();) {
        // Decoded: this one, or a newer one that replaced it in the modem.
        if (static_cast<std::int16_t>(seq - it->sequence) >= 0) {
            if (seq == it->sequence && latency_.size() < kMaxLatencySamples) {
                LatencySample s;
                s.capture_to_host_ms = static_cast<double>(it->delivered_ns - it->capture_ns) * 1e-6;
                s.host_to_robot_ms = static_cast<double>(now_ns - it->delivered_ns) * 1e-6;
                s.to_wheels_ms = static_cast<double>(now_ns + kMsNs - it->capture_ns) * 1e-6;
                latency_.push_back(s);
            }
            it = sent_.erase(it);
        } else {
            ++it;
        }
    }
}

void Match::serve_remote(std::span<const KickRecord> kicks) {
    if (ports_) {
        ports_->poll();
        ports_->send_status(kicks);
    }
    // The telemetry an external team's robots send reaches its host modem; nobody reads it there.
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        if (!config_.external[at(team)]) continue;
        drain_.resize(256);
        while (world_->host_port(team).dte_read(drain_, static_cast<simboard::Nanos>(world_->now_ns())) > 0) {}
    }
}

Result<MatchResult, MatchError> Match::run(const std::function<void(const Progress&)>& progress,
                                           MatchControl* control) {
    const auto wall_start = std::chrono::steady_clock::now();
    const auto end_ns = static_cast<std::int64_t>(std::llround(config_.duration_s * 1e9)) + 2'000'000'000;
    double next_progress_s = config_.progress_every_s;
    std::vector<std::uint8_t> cut_done(cuts_.size(), 0);
    control_ = control;
    Pace pace{wall_start, 0, control ? control->speed() : config_.speed};
    while (!gc_->finished() && world_->now_ns() < end_ns) {
        if (control) steer(*control, pace);
        if (control && control->stopped()) break;
        world_->step_ms();
        const std::int64_t now = world_->now_ns();
        const double t_s = static_cast<double>(now) * 1e-9;
        clock_.set(epoch_ns() + now);
        const std::vector<TruthRobot>& robots = truth();
        const BallState ball = world_->physics().ball();
        world_->take_kicks(kicks_);
        const std::vector<KickRecord>& kicks = kicks_;
        for (const KickRecord& k : kicks) {
            const Eigen::Vector2d from = world_->robot_state(k.team, k.robot_id).pos_m;
            stats_->on_kick(k, from, gc_->attack_sign(k.team));
        }
        if (world_->take_ball_teleported()) gc_->ball_placed_by_operator(ball.pos_m.head<2>());
        const bool sides = gc_->blue_on_positive_half();
        gc_->update(now, ball, robots, kicks);
        // Half time: the teams change ends, carried over as people do at half time.
        if (gc_->blue_on_positive_half() != sides) place_start();
        for (const Touch& t : gc_->take_touches()) stats_->on_touch(t);
        stats_->on_ms(*gc_, ball, robots);
        if (const auto p = gc_->take_ball_placement()) world_->physics().place_ball({p->x(), p->y(), 0.0}, {0, 0, 0});
        if (vision_->due(now)) vision_->capture(now, ball, robots, vision_pending_);
        if (auto d = deliver(now); !d) return fail(MatchError::Run, d.message());
        for (auto& team : teams_)
            if (team)
                if (auto r = team->poll_radio(clock_.now_ns()); !r) return fail(MatchError::Run, r.message());
        serve_remote(kicks);
        // Link cuts and the failsafe.
        for (std::size_t i = 0; i < cuts_.size(); ++i) {
            CutResult& c = cuts_[i];
            if (cut_done[i] == 0 && t_s >= c.cut.at_s) {
                cut_done[i] = 1;
                world_->set_link_cut(c.cut.team, c.cut.robot_id, true);
                c.speed_at_cut_mps = world_->robot_state(c.cut.team, c.cut.robot_id).vel_mps.norm();
            }
            if (cut_done[i] == 0) continue;
            const auto& fw = world_->robot(c.cut.team, c.cut.robot_id).firmware();
            if (!c.failsafe_after_s && fw.link().status().state == fw::LinkState::Lost) {
                c.failsafe_after_s = t_s - c.cut.at_s;
                c.speed_at_failsafe_mps = world_->robot_state(c.cut.team, c.cut.robot_id).vel_mps.norm();
                const auto& set = fw.motion().status().setpoint;
                c.setpoint_at_failsafe_mps = std::hypot(set.vx_mps, set.vy_mps);
            }
            const auto& sp = fw.motion().status().setpoint;
            if (c.failsafe_after_s && !c.setpoint_zero_after_s && sp.vx_mps == 0.0f && sp.vy_mps == 0.0f)
                c.setpoint_zero_after_s = t_s - c.cut.at_s;
            if (c.failsafe_after_s && !c.stopped_after_s &&
                world_->robot_state(c.cut.team, c.cut.robot_id).vel_mps.norm() < kStoppedSpeed_mps)
                c.stopped_after_s = t_s - c.cut.at_s;
        }
        if (now % (10 * kMsNs) == 0) {
            for (std::size_t k = 0; k < robots.size(); ++k) {
                const simboard::SimRobot& r = world_->robot(robots[k].team, robots[k].id);
                if (!r.powered()) continue;
                const auto state = static_cast<std::uint8_t>(r.firmware().link().status().state);
                if (state == static_cast<std::uint8_t>(fw::LinkState::Lost) && link_state_[k] != state)
                    stats_->on_failsafe(robots[k].team);
                link_state_[k] = state;
            }
        }
        watch_latency(now);
        if (progress && t_s >= next_progress_s) {
            next_progress_s += config_.progress_every_s;
            const auto& m = gc_->state();
            progress({t_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(),
                      m.yellow.score, m.blue.score, m.stage, m.command});
        }
        // A speed from the simulation protocol's control port is the control's too (the page shows it).
        if (const auto speed = ports_ ? ports_->take_speed() : std::nullopt) {
            config_.speed = *speed;
            if (control) control->set_speed(*speed);
        }
        keep_pace(pace, control ? control->speed() : config_.speed, now);
    }
    control_ = nullptr;
    for (auto& team : teams_)
        if (team)
            if (auto r = team->finish(); !r) return fail(MatchError::Run, r.message());
    MatchResult out;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        out.teams[at(team)] = stats_->result(team, *gc_);
        if (!teams_[at(team)]) continue;
        out.command_digest[at(team)] = teams_[at(team)]->loop_stats().command_digest;
        out.snapshots[at(team)] = teams_[at(team)]->loop_stats().snapshots;
    }
    if (ports_) out.control = ports_->stats();
    out.remote = remote_->stats();
    out.simulated_s = static_cast<double>(world_->now_ns()) * 1e-9;
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    out.cuts = cuts_;
    LatencySummary& l = out.latency;
    l.samples = latency_.size();
    if (!latency_.empty()) {
        std::vector<double> wheels;
        for (const LatencySample& s : latency_) {
            l.mean.capture_to_host_ms += s.capture_to_host_ms;
            l.mean.host_to_robot_ms += s.host_to_robot_ms;
            l.mean.to_wheels_ms += s.to_wheels_ms;
            wheels.push_back(s.to_wheels_ms);
        }
        const auto n = static_cast<double>(latency_.size());
        l.mean.capture_to_host_ms /= n;
        l.mean.host_to_robot_ms /= n;
        l.mean.to_wheels_ms /= n;
        std::sort(wheels.begin(), wheels.end());
        l.to_wheels_p95_ms = wheels[static_cast<std::size_t>(0.95 * (n - 1))];
    }
    l.host_wall_us_per_frame = frames_ == 0 ? 0.0 : host_wall_s_ / static_cast<double>(frames_) * 1e6;
    return out;
}

}  // namespace rd::sim
