#pragma once
// What a page asks of the host: a JSON object whose keys are settings, any number at once
//   {"team_color": "blue" | "yellow"}        our team colour (the paper's View setting)
//   {"max_robots": 1..8}                     robots we play with (the other one; a frame holds 8)
//   {"play_lock": "attack" | null}           lock a play by name, or unlock
//   {"playback": "pause" | "resume" | "step"} a replay (or simulation) held, let go, one frame on
//   {"seek_s": 12.5}                         a replay's place, seconds from its first record
// Refused as a whole, with the reason, when any key is unknown or any value wrong.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rd/result.hpp"
#include "rd/vision/types.hpp"

namespace rd::view {

enum class RequestKind : std::uint8_t { TeamColor, MaxRobots, PlayLock, Pause, Resume, Step, Seek };

struct ViewRequest {
    RequestKind kind = RequestKind::Pause;
    vision::TeamColor color = vision::TeamColor::Yellow;  // TeamColor
    int max_robots = 0;                                   // MaxRobots
    std::optional<std::string> play;                      // PlayLock; nullopt: unlock
    double seek_s = 0.0;                                  // Seek
};

enum class RequestError : std::uint8_t { Malformed };

inline constexpr int kMaxRobotsSetting = 8;  // what a command frame holds

[[nodiscard]] Result<std::vector<ViewRequest>, RequestError> parse_requests(std::string_view json);

}  // namespace rd::view
