#pragma once
// Everything the host is configured with, one struct per section of the host
// configuration file (host/config/rd.toml; schema in host_schema.cpp). The defaults
// here are the built-in ones, and the documented file in the repo holds the same values.
#include <cstdint>
#include <string>

#include "rd/soccer/roles.hpp"
#include "rd/soccer/rules.hpp"
#include "rd/soccer/selection.hpp"
#include "rd/soccer/situation.hpp"
#include "rd/soccer/skill.hpp"
#include "rd/tracker/config.hpp"
#include "rd/vision/types.hpp"

namespace rd::config {

struct TeamConfig {
    vision::TeamColor color = vision::TeamColor::Yellow;
    bool our_goal_on_positive_x = false;  // until the referee says which half is ours
};

struct NetworkConfig {
    std::string vision_group = "224.5.23.2";  // "": unicast
    std::uint16_t vision_port = 10006;        // simulators: 10020
    std::string referee_group = "224.5.23.1";
    std::uint16_t referee_port = 10003;
    std::string interface_ip;  // IPv4 of the interface to join on; "": any
};

struct RadioConfig {
    std::uint8_t team_id = 1;  // in every frame; robots ignore frames of other ids
};

struct LoopSettings {
    double tick_period_s = 1.0 / 60.0;  // controller period (host time); 0: every snapshot
};

// What our robots can do; the planners and skills keep within these.
struct RobotLimits {
    double v_max_mps = 2.0;
    double accel_mps2 = 3.0;
    double decel_mps2 = 3.0;
    double omega_max_radps = 6.0;
    double alpha_radps2 = 20.0;
    double kick_max_mps = 6.0;  // under the rules' 6.5 m/s by the kicker's spread (it reaches 11.2 m/s)
    double chip_max_mps = 5.0;  // about 2 m far and 1 m high, the chip kicker's best
    double dribbler_max_radps = 400.0;
};

// The soccer module (host/soccer): where its play book is and how many robots play.
struct SoccerSettings {
    std::string playbook = "host/playbook";  // the play files' folder, from the working directory
    int max_robots = 8;                      // we play with (the paper's View setting); a command frame holds 8
    std::string play;                        // a play locked by name; "": chosen by requirement
};

// The soccer module's own parameters, a section each ([soccer.selection], ...).
struct SoccerTuning {
    soccer::SelectionConfig selection;
    soccer::AssignmentConfig roles;
    soccer::SkillConfig skills;
    soccer::RulesConfig rules;
    soccer::PossessionConfig possession;
};

struct HostConfig {
    TeamConfig team;
    NetworkConfig network;
    RadioConfig radio;
    LoopSettings loop;
    tracker::TrackerConfig tracker;
    RobotLimits robot;
    SoccerSettings soccer;
    SoccerTuning soccer_tuning;
};

}  // namespace rd::config
