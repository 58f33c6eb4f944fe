#pragma once
// What a page asks of the host: a JSON object whose keys are settings, any number at once
//   {"team_color": "blue" | "yellow"}        our team colour (the paper's View setting)
//   {"max_robots": 1..8}                     robots we play with (the other one; a frame holds 8)
//   {"play_lock": "attack" | null}           lock a play by name, or unlock
//   {"playback": "pause" | "resume" | "step"} a replay (or simulation) held, let go, one frame on
//   {"seek_s": 12.5}                         a replay's place, seconds from its first record
//   {"speed": 0.25}                          a simulation's pace, x real time: 0.1 to 100, or 0
//                                            (as fast as possible)
//   {"place_ball": [x, y]}                   a simulation's ball put there at rest (metres, the
//                                            team frame the page draws: our goal at -x)
//   {"place_robot": {"team": "yellow" | "blue", "id": 3, "pos_m": [x, y], "theta_rad": 1.2}}
//                                            a simulation's robot put there at rest (theta_rad,
//                                            team frame, may be left out: its heading kept)
// Refused as a whole, with the reason, when any key is unknown or any value wrong.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rd/result.hpp"
#include "rd/vision/types.hpp"

namespace rd::view {

enum class RequestKind : std::uint8_t {
    TeamColor,
    MaxRobots,
    PlayLock,
    Pause,
    Resume,
    Step,
    Seek,
    Speed,
    PlaceBall,
    PlaceRobot
};

struct ViewRequest {
    RequestKind kind = RequestKind::Pause;
    vision::TeamColor color = vision::TeamColor::Yellow;  // TeamColor; PlaceRobot: the robot's team
    int max_robots = 0;                                   // MaxRobots
    std::optional<std::string> play;                      // PlayLock; nullopt: unlock
    double seek_s = 0.0;                                  // Seek
    double speed = 0.0;                                   // Speed; 0: as fast as possible
    Eigen::Vector2d pos_m{0.0, 0.0};                      // PlaceBall, PlaceRobot (team frame)
    std::uint8_t robot_id = 0;                            // PlaceRobot
    std::optional<double> theta_rad;                      // PlaceRobot (team frame); nullopt: kept
};

enum class RequestError : std::uint8_t { Malformed };

inline constexpr int kMaxRobotsSetting = 8;  // what a command frame holds
inline constexpr double kMinSpeed = 0.1;     // slower: a frame a second and more, a pause by another name
inline constexpr double kMaxSpeed = 100.0;
inline constexpr int kMaxRobotId = 15;  // what vision and the radio number

[[nodiscard]] Result<std::vector<ViewRequest>, RequestError> parse_requests(std::string_view json);

}  // namespace rd::view
