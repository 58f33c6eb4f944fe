// The soccer module's own parameters, one section per struct of SoccerTuning. As in
// host_schema.cpp, the structured bindings stop compiling when a member is added.
#include "soccer_schema.hpp"

#include <array>

namespace rd::config {

namespace {

using soccer::AssignmentConfig;
using soccer::PossessionConfig;
using soccer::RulesConfig;
using soccer::SelectionConfig;
using soccer::SkillConfig;

constexpr std::array kMethods{Choice<motion::Method>{"best", motion::Method::Best},
                              Choice<motion::Method>{"paper", motion::Method::Paper}};

std::size_t members(SelectionConfig& c) {
    [[maybe_unused]] auto& [a, b, d] = c;
    return 3;
}
std::size_t members(AssignmentConfig& c) {
    [[maybe_unused]] auto& [a] = c;
    return 1;
}
std::size_t members(SkillConfig& c) {
    [[maybe_unused]] auto& [a, b, d, e, f, g, h, i, j, k, l] = c;
    return 11;
}
std::size_t members(RulesConfig& c) {
    [[maybe_unused]] auto& [a, b, d, e, f, g, h] = c;
    return 7;
}
std::size_t members(PossessionConfig& c) {
    [[maybe_unused]] auto& [a, b] = c;
    return 2;
}
[[maybe_unused]] void every_member_is_a_section(SoccerTuning& c) {
    [[maybe_unused]] auto& [selection, roles, skills, rules, possession] = c;
}

template <typename S>
std::size_t members_of() {
    S s{};
    return members(s);
}

Section<HostConfig> selection_section() {
    using B = Bind<HostConfig, &HostConfig::soccer_tuning, &SoccerTuning::selection>;
    return {
        "soccer.selection",
        "Play selection (paper 3.1): the best-scoring applicable play, with hysteresis",
        members_of<SelectionConfig>(),
        {
            B::real<&SelectionConfig::hysteresis>("hysteresis", "", kNonNegative,
                                                  "a challenger must score this much more than the running play"),
            B::integer<&SelectionConfig::switch_frames>("switch_frames", "frames", {1, 600},
                                                        "... in this many consecutive frames"),
            B::real<&SelectionConfig::abort_rest_s>("abort_rest_s", "s", kNonNegative,
                                                    "an aborted or timed-out play may not start again for this long"),
        }};
}

Section<HostConfig> roles_section() {
    using B = Bind<HostConfig, &HostConfig::soccer_tuning, &SoccerTuning::roles>;
    return {"soccer.roles",
            "Roles to robots (the Hungarian method over travel distance)",
            members_of<AssignmentConfig>(),
            {
                B::real<&AssignmentConfig::keep_bonus_m>("keep_bonus_m", "m", kNonNegative,
                                                         "a robot keeps its role unless another is this much nearer"),
            }};
}

Section<HostConfig> skills_section() {
    using B = Bind<HostConfig, &HostConfig::soccer_tuning, &SoccerTuning::skills>;
    return {"soccer.skills",
            "The skills: ShootCut / PassCut marking (paper 4.1), the moving-ball intercept (paper 5)",
            members_of<SkillConfig>(),
            {
                B::real<&SkillConfig::t1_m>("t1_m", "m", kPositive, "mark: advance once this close to T (paper's T1)"),
                B::real<&SkillConfig::d1_m>("d1_m", "m", kNonNegative, "mark: ... by this much toward the threat (D1)"),
                B::choice<&SkillConfig::mark_method, kMethods>("mark_method",
                                                               "\"paper\": eq. (2) as printed; \"best\": capped"),
                B::choice<&SkillConfig::intercept_method, kMethods>(
                    "intercept_method", "\"paper\": the printed planner; \"best\": past its preconditions"),
                B::real<&SkillConfig::offset_m>("offset_m", "m", kNonNegative, "L: meet the ball this far behind it"),
                B::flag<&SkillConfig::shrink_offset>("shrink_offset", "L shrinks as the robot gets close"),
                B::real<&SkillConfig::ball_decel_mps2>("ball_decel_mps2", "m/s^2", kPositive,
                                                       "D_B: the rolling ball's deceleration"),
                B::real<&SkillConfig::dribbler_radps>("dribbler_radps", "rad/s", {0.0, 775.0},
                                                      "dribbler roller speed when holding the ball"),
                B::real<&SkillConfig::goalkeeper_clear_speed_mps>("goalkeeper_clear_speed_mps", "m/s", {0.0, 6.5},
                                                                  "the goalkeeper's clearing kick"),
                B::real<&SkillConfig::intercept_min_ball_speed_mps>("intercept_min_ball_speed_mps", "m/s", kNonNegative,
                                                                    "slower balls are approached, not intercepted"),
                B::real<&SkillConfig::approach_speed_mps>("approach_speed_mps", "m/s", kPositive,
                                                          "the last centimetres to the ball"),
            }};
}

Section<HostConfig> rules_section() {
    using B = Bind<HostConfig, &HostConfig::soccer_tuning, &SoccerTuning::rules>;
    return {
        "soccer.rules",
        "Keeping to the rules of the game state (margins over the rule book's figures)",
        members_of<RulesConfig>(),
        {
            B::real<&RulesConfig::stop_speed_mps>("stop_speed_mps", "m/s", {0.0, 1.5, true},
                                                  "top speed in stop (the rule: 1.5 m/s)"),
            B::real<&RulesConfig::ball_distance_m>("ball_distance_m", "m", {0.6, 2.0},
                                                   "centre to ball in stop and their set plays (rule 0.5 m + robot)"),
            B::real<&RulesConfig::their_defense_margin_m>("their_defense_margin_m", "m", {0.2, 1.0},
                                                          "to their defense area in stop / free kicks (rule 0.2 m)"),
            B::real<&RulesConfig::defense_margin_m>("defense_margin_m", "m", {0.0, 1.0},
                                                    "a field robot's centre stays this far outside a defense area"),
            B::real<&RulesConfig::placement_corridor_m>("placement_corridor_m", "m", {0.5, 2.0},
                                                        "off the ball placement's line (rule 0.5 m)"),
            B::real<&RulesConfig::penalty_line_m>("penalty_line_m", "m", {1.0, 3.0},
                                                  "behind the ball at a penalty (rule 1 m)"),
            B::real<&RulesConfig::field_margin_m>("field_margin_m", "m", {-0.3, 0.5},
                                                  "centre this far inside the field lines (negative: outside)"),
        }};
}

Section<HostConfig> possession_section() {
    using B = Bind<HostConfig, &HostConfig::soccer_tuning, &SoccerTuning::possession>;
    return {"soccer.possession",
            "Who has the ball",
            members_of<PossessionConfig>(),
            {
                B::real<&PossessionConfig::control_distance_m>("control_distance_m", "m", kPositive,
                                                               "ball centre to robot centre: the robot has it"),
                B::real<&PossessionConfig::contest_distance_m>("contest_distance_m", "m", kPositive,
                                                               "both teams this close: contested"),
            }};
}

}  // namespace

std::vector<Section<HostConfig>> soccer_tuning_sections() {
    return {selection_section(), roles_section(), skills_section(), rules_section(), possession_section()};
}

}  // namespace rd::config
