// The settings a page sends (POST /api/settings): any bytes must be refused with a reason
// or give requests whose values are in range (speeds, places, robot ids); a play name taken from them goes back out
// in the view's message, which must still be JSON.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>

#include "rd/view/view_message.hpp"
#include "rd/view/view_request.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto parsed = rd::view::parse_requests(text);
    if (!parsed) {
        if (parsed.message().empty()) std::abort();
        return 0;
    }
    auto status = std::make_shared<rd::view::ViewStatus>();
    for (const auto& r : parsed.value()) {
        using rd::view::RequestKind;
        if (r.kind == RequestKind::MaxRobots && (r.max_robots < 1 || r.max_robots > rd::view::kMaxRobotsSetting)) {
            std::abort();
        }
        if (r.kind == RequestKind::Seek && !(std::isfinite(r.seek_s) && r.seek_s >= 0.0)) std::abort();
        if (r.kind == RequestKind::Speed &&
            !(r.speed == 0.0 || (r.speed >= rd::view::kMinSpeed && r.speed <= rd::view::kMaxSpeed))) {
            std::abort();
        }
        if ((r.kind == RequestKind::PlaceBall || r.kind == RequestKind::PlaceRobot) && !r.pos_m.allFinite())
            std::abort();
        if (r.kind == RequestKind::PlaceRobot &&
            (r.robot_id > rd::view::kMaxRobotId || (r.theta_rad && !std::isfinite(*r.theta_rad)))) {
            std::abort();
        }
        if (r.kind == RequestKind::PlayLock && r.play) {
            if (r.play->empty()) std::abort();
            status->play_lock = r.play;
            status->plays.push_back(*r.play);
        }
    }
    const std::string message = rd::view::to_message({nullptr, nullptr, status, std::nullopt});
    if (nlohmann::json::parse(message, nullptr, false).is_discarded()) std::abort();
    return 0;
}
