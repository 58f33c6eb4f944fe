#include "rd/radio/station.hpp"

#include <fmt/format.h>

#include <chrono>

namespace rd::radio {
namespace {

constexpr std::size_t kKeptValues = 64;
constexpr std::size_t kKeptOutcomes = 4096;
constexpr int kPollMs = 5;

}  // namespace

std::int64_t steady_now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

Station::Station(Radio& radio, std::uint8_t team, NowNs now) : radio_(radio), team_(team), now_(std::move(now)) {}

SendId Station::command(std::span<const codec::RobotCommand> robots) {
    codec::CommandFrame f{};
    f.team_id = team_;
    f.sequence = next_sequence();
    if (!first_command_sequence_) first_command_sequence_ = f.sequence;
    last_command_sequence_ = f.sequence;
    f.robot_count = static_cast<std::uint8_t>(std::min(robots.size(), codec::kMaxRobotsPerCommand));
    for (std::size_t i = 0; i < f.robot_count; ++i) f.robots[i] = robots[i];
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> bytes{};
    const auto e = codec::encode_command(f, bytes);
    return radio_.send_command(std::span<const std::uint8_t>(bytes).first(e.size));
}

bool Station::takes_our_commands(std::uint8_t robot) const {
    const auto& seen = telemetry_[robot];
    if (!first_command_sequence_ || !seen) return false;
    const std::uint16_t echoed = seen->telemetry.last_command_sequence;
    return !codec::sequence_newer(*first_command_sequence_, echoed) &&
           !codec::sequence_newer(echoed, last_command_sequence_);
}

Result<SendId, RadioError> Station::send(std::optional<std::uint8_t> robot, std::span<const std::uint8_t> frame) {
    return radio_.send(robot, frame);
}

Result<Ok, RadioError> Station::pump(int ms, const std::function<bool()>& done, const std::function<void()>& every) {
    const std::int64_t until = now_() + std::int64_t{ms} * 1'000'000;
    Result<Ok, RadioError> result = Ok{};
    do {
        events_.clear();
        auto r = radio_.poll(now_(), kPollMs, events_);
        for (const auto& f : events_.frames) take(f);
        for (const auto& s : events_.sends) {
            if (outcomes_.size() >= kKeptOutcomes) outcomes_.erase(outcomes_.begin());
            outcomes_[s.id] = s.outcome;
        }
        for (auto& n : events_.notices) notices_.push_back(std::move(n));
        if (!r) {
            last_error_ = r.message();
            result = r;
        }
        if (every) every();
        if (done && done()) break;
    } while (now_() < until);
    return result;
}

void Station::take(const ReceivedFrame& frame) {
    codec::FrameHeader header{};
    if (codec::read_envelope(frame.bytes, header) != codec::DecodeError::Ok) {
        ++stats_.undecodable;
        return;
    }
    if (header.team_id != team_) {
        ++stats_.other_team;
        return;
    }
    const Heard heard{frame.at_ns, frame.source};
    switch (header.type) {
        case codec::FrameType::Telemetry: {
            codec::Telemetry t{};
            if (codec::decode_telemetry(frame.bytes, t) != codec::DecodeError::Ok) break;
            auto& seen = telemetry_[t.robot_id];
            const std::uint64_t count = seen ? seen->count + 1 : 1;
            seen = TelemetrySeen{t, heard, count};
            ++stats_.telemetry;
            return;
        }
        case codec::FrameType::ParamValue: {
            codec::ParamValue v{};
            if (codec::decode_param_value(frame.bytes, v) != codec::DecodeError::Ok) break;
            if (values_.size() == kKeptValues) values_.pop_front();
            values_.push_back(v);
            return;
        }
        case codec::FrameType::FlashStatus: {
            codec::FlashStatus s{};
            if (codec::decode_flash_status(frame.bytes, s) != codec::DecodeError::Ok) break;
            flash_[s.robot_id] = s;
            flash_heard_[s.robot_id] = heard;
            return;
        }
        default: return;  // host frames from another host on the channel
    }
    ++stats_.undecodable;
}

std::optional<codec::ParamValue> Station::param_value(std::uint16_t sequence) const {
    for (auto it = values_.rbegin(); it != values_.rend(); ++it)
        if (it->sequence == sequence) return *it;
    return std::nullopt;
}

std::optional<SendOutcome> Station::outcome(SendId id) const {
    const auto it = outcomes_.find(id);
    if (it == outcomes_.end()) return std::nullopt;
    return it->second;
}

std::vector<std::uint8_t> Station::robots_heard() const {
    std::vector<std::uint8_t> ids;
    for (std::uint8_t i = 0; i < 16; ++i)
        if (telemetry_[i] || flash_[i]) ids.push_back(i);
    return ids;
}

}  // namespace rd::radio

namespace rd::radio {

std::string explain_no_answer(const Station& station, std::optional<std::uint8_t> robot, double waited_s) {
    const auto& r = station.radio_stats();
    const std::string wait = fmt::format("{:.1f} s", waited_s);
    if (!station.last_error().empty() && r.replies_accepted == 0) return station.last_error();
    if (r.sent > 0 && r.replies_accepted == 0) {
        return fmt::format(
            "the modem on {} does not answer: no reply to {} frame{} in {} (the Futaba modem says P1 to every one). "
            "Check that it is powered and connected, that this is its port, and that it runs at the baud rate given "
            "(?baud=N in --radio)",
            station.describe(), r.sent, r.sent == 1 ? "" : "s", wait);
    }
    const std::string who = robot ? fmt::format("robot {}", *robot) : std::string("no robot");
    std::string heard;
    for (const auto id : station.robots_heard())
        if (!robot || id != *robot) heard += (heard.empty() ? "" : ", ") + std::to_string(id);
    std::string s = fmt::format("{} {} in {} ({} frame{} sent through {}: {} delivered (P0), {} not (N1..N3))", who,
                                robot ? "does not answer" : "answered", wait, r.sent, r.sent == 1 ? "" : "s",
                                station.describe(), r.delivered, r.no_answer);
    if (!heard.empty())
        s += fmt::format("; heard robots {} of team {} (is the robot id right?)", heard, station.team());
    if (station.stats().other_team > 0)
        s += fmt::format("; heard {} frames of another team (is --team {} right?)", station.stats().other_team,
                         station.team());
    s += ". Check that the robot is switched on, that its modem is on this channel";
    if (robot) s += fmt::format(", and that it is robot {} of team {}", *robot, station.team());
    return s;
}

}  // namespace rd::radio
