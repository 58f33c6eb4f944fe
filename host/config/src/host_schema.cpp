// The sections of the host configuration file. One table per struct of HostConfig;
// to add a section (e.g. the soccer module's), write its table like these and add it to
// make_sections(). Every member of a bound struct must have a key: the structured
// bindings below stop compiling when a member is added, and a test checks that each
// section has one key per member.
#include <arpa/inet.h>

#include "rd/config/host_port.hpp"
#include "rd/config/load.hpp"
#include "soccer_schema.hpp"

namespace rd::config {

namespace {

using tracker::BallConfig;
using tracker::LatencyConfig;
using tracker::TrackerConfig;

std::optional<std::string> multicast_group_or_empty(std::string_view s) {
    in_addr a{};
    if (s.empty()) return std::nullopt;
    if (inet_pton(AF_INET, std::string(s).c_str(), &a) == 1 && IN_MULTICAST(ntohl(a.s_addr))) return std::nullopt;
    return "an IPv4 multicast group (224.0.0.0 to 239.255.255.255), or \"\" for unicast";
}

std::optional<std::string> ipv4_or_empty(std::string_view s) {
    in_addr a{};
    if (s.empty() || inet_pton(AF_INET, std::string(s).c_str(), &a) == 1) return std::nullopt;
    return "an IPv4 address, or \"\" for any interface";
}

constexpr std::array kColors{Choice<vision::TeamColor>{"yellow", vision::TeamColor::Yellow},
                             Choice<vision::TeamColor>{"blue", vision::TeamColor::Blue}};

constexpr Range kPort{0, 65535};

// The member counts, checked by structured bindings: a new member breaks the build here.
std::size_t members(TeamConfig& c) {
    [[maybe_unused]] auto& [color, side] = c;
    return 2;
}
std::size_t members(NetworkConfig& c) {
    [[maybe_unused]] auto& [vision_group, vision_port, referee_group, referee_port, interface_ip] = c;
    return 5;
}
std::size_t members(RadioConfig& c) {
    [[maybe_unused]] auto& [team_id] = c;
    return 1;
}
std::size_t members(LoopSettings& c) {
    [[maybe_unused]] auto& [tick_period_s] = c;
    return 1;
}
std::size_t members(BallConfig& c) {
    [[maybe_unused]] auto& [a, b, d, e, f, g, h, i, j, k, l, m, n, o, p, q, r, t, u, v, w, x, y, z, chip_window,
                            chip_min, chip_gain, chip_vz, flight_gate, flight_lost, flight_end, hop_first, hop_other,
                            hop_z] = c;
    return 34;
}
std::size_t members(tracker::RobotConfig& c) {
    [[maybe_unused]] auto& [a, b, d, e, f, g, h, i, j, k, l, m, n] = c;
    return 13;
}
std::size_t members(LatencyConfig& c) {
    [[maybe_unused]] auto& [a, b, d, e] = c;
    return 4;
}
std::size_t members(RobotLimits& c) {
    [[maybe_unused]] auto& [a, b, d, e, f, g, h, i] = c;
    return 8;
}
std::size_t members(SoccerSettings& c) {
    [[maybe_unused]] auto& [playbook, max_robots, play] = c;
    return 3;
}
std::size_t members(ViewSettings& c) {
    [[maybe_unused]] auto& [address, max_rate_hz, max_pages] = c;
    return 3;
}
// Every member of HostConfig is one of the sections below (TrackerConfig: three;
// SoccerTuning: soccer_schema.cpp's).
[[maybe_unused]] void every_member_is_a_section(HostConfig& c) {
    [[maybe_unused]] auto& [team, network, radio, loop, tracker, robot, soccer, soccer_tuning, view] = c;
    [[maybe_unused]] auto& [ball, robots, latency] = c.tracker;
}

template <typename S>
std::size_t members_of() {
    S s{};
    return members(s);
}

Section<HostConfig> team_section() {
    using B = Bind<HostConfig, &HostConfig::team>;
    return {"team",
            "Our team",
            members_of<TeamConfig>(),
            {
                B::choice<&TeamConfig::color, kColors>("color", "our team colour"),
                B::flag<&TeamConfig::our_goal_on_positive_x>("our_goal_on_positive_x",
                                                             "our goal is at +x, until the referee says"),
            }};
}

Section<HostConfig> network_section() {
    using B = Bind<HostConfig, &HostConfig::network>;
    return {
        "network",
        "SSL-Vision and the game controller (UDP)",
        members_of<NetworkConfig>(),
        {
            B::text<&NetworkConfig::vision_group>("vision_group", multicast_group_or_empty,
                                                  "SSL-Vision multicast group"),
            B::integer<&NetworkConfig::vision_port>("vision_port", "", kPort, "SSL-Vision port (simulators: 10020)"),
            B::text<&NetworkConfig::referee_group>("referee_group", multicast_group_or_empty,
                                                   "game controller multicast group"),
            B::integer<&NetworkConfig::referee_port>("referee_port", "", kPort, "game controller port"),
            B::text<&NetworkConfig::interface_ip>("interface", ipv4_or_empty,
                                                  "IPv4 address of the interface to join on"),
        }};
}

Section<HostConfig> radio_section() {
    using B = Bind<HostConfig, &HostConfig::radio>;
    return {"radio",
            "The radio link to our robots",
            members_of<RadioConfig>(),
            {
                B::integer<&RadioConfig::team_id>("team_id", "", {0, 255},
                                                  "team id in every frame; robots ignore other ids"),
            }};
}

Section<HostConfig> loop_section() {
    using B = Bind<HostConfig, &HostConfig::loop>;
    return {"loop",
            "The host loop",
            members_of<LoopSettings>(),
            {
                B::real<&LoopSettings::tick_period_s>("tick_period_s", "s", {0.0, 0.1},
                                                      "controller period on the host clock; 0: every snapshot"),
            }};
}

Section<HostConfig> ball_section() {
    using B = Bind<HostConfig, &HostConfig::tracker, &TrackerConfig::ball>;
    return {"tracker.ball",
            "The ball's Kalman filter (two-phase model: slide, then roll)",
            members_of<BallConfig>(),
            {
                B::real<&BallConfig::rolling_decel_mps2>("rolling_decel_mps2", "m/s^2", {0.0, 5.0},
                                                         "rolling deceleration until the vision sends a ball model"),
                B::real<&BallConfig::sliding_decel_mps2>("sliding_decel_mps2", "m/s^2", {0.0, 20.0},
                                                         "sliding deceleration, likewise"),
                B::real<&BallConfig::k_switch>("k_switch", "", {0.0, 1.0}, "rolling speed / kick speed at the switch"),
                B::real<&BallConfig::wall_restitution>("wall_restitution", "", {0.0, 1.0}, "bounce off a wall"),
                B::real<&BallConfig::robot_restitution>("robot_restitution", "", {0.0, 1.0}, "bounce off a robot"),
                B::real<&BallConfig::accel_noise_mps2>("accel_noise_mps2", "m/s^2", kPositive,
                                                       "white acceleration noise while rolling"),
                B::real<&BallConfig::slide_accel_noise_mps2>("slide_accel_noise_mps2", "m/s^2", kPositive,
                                                             "... while sliding"),
                B::real<&BallConfig::roll_decel_walk_mps2>("roll_decel_walk_mps2", "m/s^2/sqrt(s)", {0.0, 10.0},
                                                           "how fast the rolling deceleration may wander"),
                B::real<&BallConfig::slide_decel_walk_mps2>("slide_decel_walk_mps2", "m/s^2/sqrt(s)", {0.0, 10.0},
                                                            "... the sliding deceleration"),
                B::real<&BallConfig::restitution_sigma>("restitution_sigma", "", {0.0, 1.0},
                                                        "how well the restitutions are known"),
                B::real<&BallConfig::bounce_speed_sigma>("bounce_speed_sigma", "", {0.0, 2.0},
                                                         "fraction of the speed uncertain across the contact normal "
                                                         "after a bounce"),
                B::real<&BallConfig::meas_sigma_m>("meas_sigma_m", "m", kPositive, "SSL-Vision position noise"),
                B::real<&BallConfig::timing_sigma_s>("timing_sigma_s", "s", {0.0, 0.1},
                                                     "camera clock offsets and jitter, as noise along the motion"),
                B::real<&BallConfig::gate_sigma>("gate_sigma", "sigma", kPositive, "innovation gate"),
                B::real<&BallConfig::gate_min_m>("gate_min_m", "m", {0.0, 1.0}, "the gate is never tighter"),
                B::real<&BallConfig::kick_gate_sigma>("kick_gate_sigma", "sigma", kPositive,
                                                      "a ball at rest at a robot: a smaller jump may be a kick"),
                B::real<&BallConfig::kick_reach_m>("kick_reach_m", "m", {0.0, 1.0},
                                                   "\"at a robot\": this close to its body"),
                B::real<&BallConfig::max_speed_mps>("max_speed_mps", "m/s", kPositive,
                                                    "faster motion between detections is not a ball"),
                B::real<&BallConfig::reach_margin_m>("reach_margin_m", "m", {0.0, 10.0},
                                                     "a jump this far beyond max_speed's reach is not the ball"),
                B::real<&BallConfig::fresh_gap_s>("fresh_gap_s", "s", {0.0, 10.0},
                                                  "a reappearance after a longer gap starts at rest"),
                B::integer<&BallConfig::confirm_updates>("confirm_updates", "updates", {1, 100},
                                                         "a new track (kick, reappearance) is trusted after this many"),
                B::real<&BallConfig::challenger_timeout_s>("challenger_timeout_s", "s", kPositive,
                                                           "... or dropped after this long without one"),
                B::real<&BallConfig::birth_window_s>("birth_window_s", "s", kPositive,
                                                     "birth: detections older than this are forgotten"),
                B::real<&BallConfig::timeout_s>("timeout_s", "s", kPositive, "no update for this long: the track dies"),
                B::real<&BallConfig::chip_window_s>("chip_window_s", "s", {0.0, 2.0},
                                                    "a chip is recognised only this long after a kick from rest"),
                B::integer<&BallConfig::chip_min_detections>("chip_min_detections", "detections", {4, 100},
                                                             "... from this many detections on"),
                B::real<&BallConfig::chip_chi2_gain>("chip_chi2_gain", "", kPositive,
                                                     "... when a flight explains them this much better (chi-square)"),
                B::real<&BallConfig::chip_min_vz_mps>("chip_min_vz_mps", "m/s", kPositive,
                                                      "... and rises at least this fast"),
                B::real<&BallConfig::flight_gate_m>("flight_gate_m", "m", kPositive,
                                                    "a detection farther from where the flight is seen: not it"),
                B::real<&BallConfig::flight_lost_s>("flight_lost_s", "s", kPositive,
                                                    "no detection fits the flight this long: it was no chip"),
                B::real<&BallConfig::flight_end_vz_mps>("flight_end_vz_mps", "m/s", {0.0, 10.0},
                                                        "hops rising slower than this are rolling again"),
                B::real<&BallConfig::hop_damping_xy_first>("hop_damping_xy_first", "", {0.0, 1.0},
                                                           "speed along the floor kept at a chip's first hop, until "
                                                           "the vision sends its chip model"),
                B::real<&BallConfig::hop_damping_xy_other>("hop_damping_xy_other", "", {0.0, 1.0}, "... at later hops"),
                B::real<&BallConfig::hop_damping_z>("hop_damping_z", "", {0.0, 1.0}, "vertical speed kept at a hop"),
            }};
}

Section<HostConfig> robot_tracker_section() {
    using R = tracker::RobotConfig;
    using B = Bind<HostConfig, &HostConfig::tracker, &TrackerConfig::robot>;
    return {
        "tracker.robot",
        "The robots' Kalman filters (constant velocity and coordinated turn, mixed)",
        members_of<R>(),
        {
            B::real<&R::accel_noise_mps2>("accel_noise_mps2", "m/s^2", kPositive, "white acceleration noise"),
            B::real<&R::angular_accel_noise_radps2>("angular_accel_noise_radps2", "rad/s^2", kPositive,
                                                    "white angular acceleration noise"),
            B::real<&R::turn_noise_radps2>("turn_noise_radps2", "rad/s^2", kPositive,
                                           "how fast the velocity's turn rate may change"),
            B::real<&R::model_dwell_s>("model_dwell_s", "s", kPositive,
                                       "how long a robot keeps driving straight or turning"),
            B::real<&R::meas_sigma_m>("meas_sigma_m", "m", kPositive, "SSL-Vision position noise"),
            B::real<&R::meas_sigma_rad>("meas_sigma_rad", "rad", kPositive, "SSL-Vision orientation noise"),
            B::real<&R::gate_m>("gate_m", "m", kPositive, "a detection farther away is not this robot"),
            B::real<&R::max_speed_mps>("max_speed_mps", "m/s", kPositive, "widens the gate while a robot is unseen"),
            B::integer<&R::birth_min_samples>("birth_min_samples", "detections", {1, 100},
                                              "consistent detections before a track is born"),
            B::real<&R::birth_min_span_s>("birth_min_span_s", "s", {0.0, 1.0},
                                          "the birth's detections span at least this"),
            B::real<&R::birth_window_s>("birth_window_s", "s", kPositive, "older birth candidates are forgotten"),
            B::real<&R::timeout_s>("timeout_s", "s", kPositive, "unseen for this long: the track dies"),
            B::real<&R::center_to_dribbler_m>("center_to_dribbler_m", "m", {0.0, 0.2},
                                              "the ball bounces off the robot's flat front this far from its centre"),
        }};
}

Section<HostConfig> latency_section() {
    using B = Bind<HostConfig, &HostConfig::tracker, &TrackerConfig::latency>;
    return {"tracker.latency",
            "Latency compensation: the world predicted to when the next command acts",
            members_of<LatencyConfig>(),
            {
                B::real<&LatencyConfig::network_latency_s>("network_latency_s", "s", {0.0, 0.5}, "SSL-Vision to host"),
                B::real<&LatencyConfig::command_latency_s>("command_latency_s", "s", {0.0, 0.5},
                                                           "command sent to robot acting on it"),
                B::real<&LatencyConfig::command_step_s>("command_step_s", "s", {1e-4, 0.1},
                                                        "integration step over sent commands"),
                B::real<&LatencyConfig::max_horizon_s>("max_horizon_s", "s", {0.0, 1.0},
                                                       "never extrapolate further than this"),
            }};
}

Section<HostConfig> robot_section() {
    using B = Bind<HostConfig, &HostConfig::robot>;
    return {
        "robot",
        "What our robots can do",
        members_of<RobotLimits>(),
        {
            B::real<&RobotLimits::v_max_mps>("v_max_mps", "m/s", {0.0, 4.0, true}, "top speed"),
            B::real<&RobotLimits::accel_mps2>("accel_mps2", "m/s^2", {0.0, 20.0, true}, "acceleration"),
            B::real<&RobotLimits::decel_mps2>("decel_mps2", "m/s^2", {0.0, 20.0, true}, "braking"),
            B::real<&RobotLimits::omega_max_radps>("omega_max_radps", "rad/s", {0.0, 20.0, true}, "top turning rate"),
            B::real<&RobotLimits::alpha_radps2>("alpha_radps2", "rad/s^2", {0.0, 200.0, true}, "angular acceleration"),
            B::real<&RobotLimits::kick_max_mps>("kick_max_mps", "m/s", {0.0, 12.7},
                                                "fastest straight kick asked for (the rules: 6.5 m/s)"),
            B::real<&RobotLimits::chip_max_mps>("chip_max_mps", "m/s", {0.0, 12.7}, "fastest chip kick"),
            B::real<&RobotLimits::dribbler_max_radps>("dribbler_max_radps", "rad/s", {0.0, 775.0},
                                                      "fastest dribbler roller"),
        }};
}

std::optional<std::string> folder_name(std::string_view s) {
    if (!s.empty()) return std::nullopt;
    return "a folder";
}

Section<HostConfig> soccer_section() {
    using B = Bind<HostConfig, &HostConfig::soccer>;
    return {"soccer",
            "The soccer module",
            members_of<SoccerSettings>(),
            {
                B::text<&SoccerSettings::playbook>("playbook", folder_name,
                                                   "the play files' folder, from the working directory"),
                B::integer<&SoccerSettings::max_robots>("max_robots", "robots", {1, 8},
                                                        "robots we play with, goalkeeper included (a frame holds 8)"),
                B::text<&SoccerSettings::play>("play", nullptr,
                                               "a play locked by name (the play book's or \"fallback\"); \"\": "
                                               "chosen by requirement"),
            }};
}

std::optional<std::string> host_port(std::string_view s) {
    auto parsed = parse_host_port(s);
    if (parsed) return std::nullopt;
    return parsed.message();
}

Section<HostConfig> view_section() {
    using B = Bind<HostConfig, &HostConfig::view>;
    return {"view",
            "The web view (--view)",
            members_of<ViewSettings>(),
            {
                B::text<&ViewSettings::address>("address", host_port,
                                                "HOST:PORT it listens on (--view-address); 0.0.0.0: every interface"),
                B::real<&ViewSettings::max_rate_hz>("max_rate_hz", "Hz", {1.0, 240.0},
                                                    "messages per second to a page at most"),
                B::integer<&ViewSettings::max_pages>("max_pages", "pages", {1, 16}, "pages watching at once"),
            }};
}

std::vector<Section<HostConfig>> make_sections() {
    std::vector<Section<HostConfig>> sections{team_section(),    network_section(), radio_section(),
                                              loop_section(),    ball_section(),    robot_tracker_section(),
                                              latency_section(), robot_section(),   soccer_section()};
    for (auto& s : soccer_tuning_sections()) sections.push_back(std::move(s));
    sections.push_back(view_section());
    return sections;
}

}  // namespace

std::span<const Section<HostConfig>> host_sections() {
    static const std::vector<Section<HostConfig>> sections = make_sections();
    return sections;
}

}  // namespace rd::config
