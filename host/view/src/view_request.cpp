#include "rd/view/view_request.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace rd::view {

namespace {

using Json = nlohmann::json;
using Requests = Result<std::vector<ViewRequest>, RequestError>;

Requests refuse(const std::string& why) { return fail(RequestError::Malformed, why); }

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
    return "unknown setting '" + key + "'; expected team_color, max_robots, play_lock, playback or seek_s";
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
