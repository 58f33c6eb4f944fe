#include "rd/view/view_request.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace rd::view {

namespace {

using Json = nlohmann::json;
using Requests = Result<std::vector<ViewRequest>, RequestError>;

Requests refuse(const std::string& why) { return fail(RequestError::Malformed, why); }

// [x, y], finite metres.
bool read_point(const Json& value, Eigen::Vector2d& out) {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) return false;
    out = {value[0].get<double>(), value[1].get<double>()};
    return out.allFinite();
}

std::optional<std::string> read_robot_place(const Json& value, ViewRequest& out) {
    constexpr const char* kShape =
        "place_robot: expected {\"team\": \"yellow\" | \"blue\", \"id\": 0..15, \"pos_m\": [x, y]} "
        "and an optional \"theta_rad\"";
    if (!value.is_object()) return kShape;
    for (const auto& [name, field] : value.items()) {
        bool ok = false;
        if (name == "team") {
            ok = field == "yellow" || field == "blue";
            out.color = field == "blue" ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
        } else if (name == "id") {
            ok =
                field.is_number_integer() && field.get<std::int64_t>() >= 0 && field.get<std::int64_t>() <= kMaxRobotId;
            if (ok) out.robot_id = static_cast<std::uint8_t>(field.get<int>());
        } else if (name == "pos_m") {
            ok = read_point(field, out.pos_m);
        } else if (name == "theta_rad") {
            ok = field.is_number() && std::isfinite(field.get<double>());
            if (ok) out.theta_rad = field.get<double>();
        }
        if (!ok) return std::string(kShape) + " ('" + name + "' is not that)";
    }
    if (!value.contains("team") || !value.contains("id") || !value.contains("pos_m")) return kShape;
    out.kind = RequestKind::PlaceRobot;
    return std::nullopt;
}

// One key's request; the reason when its value is wrong.
std::optional<std::string> read_key(const std::string& key, const Json& value, ViewRequest& out) {
    if (key == "team_color") {
        if (value == "yellow" || value == "blue") {
            out.kind = RequestKind::TeamColor;
            out.color = value == "blue" ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
            return std::nullopt;
        }
        return "team_color: expected \"yellow\" or \"blue\"";
    }
    if (key == "max_robots") {
        if (value.is_number_integer() && value.get<std::int64_t>() >= 1 &&
            value.get<std::int64_t>() <= kMaxRobotsSetting) {
            out.kind = RequestKind::MaxRobots;
            out.max_robots = value.get<int>();
            return std::nullopt;
        }
        return "max_robots: expected an integer from 1 to " + std::to_string(kMaxRobotsSetting);
    }
    if (key == "play_lock") {
        if (value.is_null() || (value.is_string() && !value.get<std::string>().empty())) {
            out.kind = RequestKind::PlayLock;
            if (value.is_string()) out.play = value.get<std::string>();
            return std::nullopt;
        }
        return "play_lock: expected a play's name, or null to unlock";
    }
    if (key == "playback") {
        const RequestKind kinds[] = {RequestKind::Pause, RequestKind::Resume, RequestKind::Step};
        const char* names[] = {"pause", "resume", "step"};
        for (std::size_t i = 0; i < 3; ++i) {
            if (value == names[i]) {
                out.kind = kinds[i];
                return std::nullopt;
            }
        }
        return "playback: expected \"pause\", \"resume\" or \"step\"";
    }
    if (key == "seek_s") {
        if (value.is_number() && std::isfinite(value.get<double>()) && value.get<double>() >= 0.0) {
            out.kind = RequestKind::Seek;
            out.seek_s = value.get<double>();
            return std::nullopt;
        }
        return "seek_s: expected a number of seconds, 0 or more";
    }
    if (key == "speed") {
        if (value.is_number()) {
            const double x = value.get<double>();
            if (x == 0.0 || (x >= kMinSpeed && x <= kMaxSpeed)) {
                out.kind = RequestKind::Speed;
                out.speed = x;
                return std::nullopt;
            }
        }
        return "speed: expected x real time from 0.1 to 100, or 0 (as fast as possible)";
    }
    if (key == "place_ball") {
        if (read_point(value, out.pos_m)) {
            out.kind = RequestKind::PlaceBall;
            return std::nullopt;
        }
        return "place_ball: expected [x, y] in metres";
    }
    if (key == "place_robot") return read_robot_place(value, out);
    return "unknown setting '" + key +
           "'; expected team_color, max_robots, play_lock, playback, seek_s, speed, place_ball or place_robot";
}

}  // namespace

Requests parse_requests(std::string_view json) {
    const Json doc = Json::parse(json.begin(), json.end(), nullptr, false);
    if (doc.is_discarded()) return refuse("not JSON");
    if (!doc.is_object()) return refuse("expected a JSON object of settings");
    std::vector<ViewRequest> out;
    for (const auto& [key, value] : doc.items()) {
        ViewRequest r;
        if (const auto why = read_key(key, value, r)) return refuse(*why);
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace rd::view
