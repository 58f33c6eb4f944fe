#pragma once
// The host's end of the radio for tools that talk to robots one exchange at a time
// (rd bench, rd flash): sends frames with the next sequence number, keeps what the
// robots send back (the newest telemetry per robot, parameter values, flash status),
// and says what became of each send. Time is a steady clock the caller gives.
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/radio/radio.hpp"

namespace rd::radio {

struct Heard {
    std::int64_t at_ns = 0;
    std::uint16_t address = 0;  // the robot's modem
};

struct TelemetrySeen {
    codec::Telemetry telemetry{};
    Heard heard{};
    std::uint64_t count = 0;
};

struct StationStats {
    std::uint64_t telemetry = 0;
    std::uint64_t other_team = 0;  // valid frames of another team
    std::uint64_t undecodable = 0;
};

class Station {
   public:
    using NowNs = std::function<std::int64_t()>;
    Station(Radio& radio, std::uint8_t team, NowNs now);

    [[nodiscard]] std::uint8_t team() const { return team_; }
    [[nodiscard]] std::uint16_t next_sequence() { return ++sequence_; }
    [[nodiscard]] std::int64_t now_ns() const { return now_(); }

    // A command frame with these robots' entries (the team and sequence filled in).
    [[nodiscard]] SendId command(std::span<const codec::RobotCommand> robots);
    [[nodiscard]] Result<SendId, RadioError> send(std::optional<std::uint8_t> robot,
                                                  std::span<const std::uint8_t> frame);

    // Polls for up to `ms` milliseconds, returning early once `done` says so (checked
    // after every poll). `every` is called after each poll too (keep-alive frames).
    [[nodiscard]] Result<Ok, RadioError> pump(int ms, const std::function<bool()>& done = {},
                                              const std::function<void()>& every = {});

    [[nodiscard]] const std::optional<TelemetrySeen>& telemetry(std::uint8_t robot) const { return telemetry_[robot]; }
    // Whether the robot's newest telemetry echoes a command frame this station sent. A
    // robot keeps taking the host it took last (newer sequences only) until that host has
    // been silent for the failsafe timeout, so a bench started right after another host
    // must wait for this before anything that needs the robot commanded (a wheel test).
    [[nodiscard]] bool takes_our_commands(std::uint8_t robot) const;
    // The newest ParamValue answering `sequence`, if it came.
    [[nodiscard]] std::optional<codec::ParamValue> param_value(std::uint16_t sequence) const;
    [[nodiscard]] const std::optional<codec::FlashStatus>& flash_status(std::uint8_t robot) const {
        return flash_[robot];
    }
    [[nodiscard]] std::optional<Heard> flash_heard(std::uint8_t robot) const { return flash_heard_[robot]; }
    void forget_flash_status(std::uint8_t robot) { flash_[robot].reset(); }
    // What became of a send, once the modem has said (or given up).
    [[nodiscard]] std::optional<SendOutcome> outcome(SendId id) const;
    // Robots heard from (any frame), and robots of other teams seen.
    [[nodiscard]] std::vector<std::uint8_t> robots_heard() const;
    [[nodiscard]] const StationStats& stats() const { return stats_; }
    [[nodiscard]] const RadioStats& radio_stats() const { return radio_.stats(); }
    [[nodiscard]] std::string describe() const { return radio_.describe(); }
    // Notices from the transport (unplugged, back), and the last transport error.
    [[nodiscard]] std::vector<std::string> take_notices() { return std::exchange(notices_, {}); }
    [[nodiscard]] const std::string& last_error() const { return last_error_; }

   private:
    void take(const ReceivedFrame& frame);

    Radio& radio_;
    std::uint8_t team_;
    NowNs now_;
    std::uint16_t sequence_ = 0;
    std::optional<std::uint16_t> first_command_sequence_;
    std::uint16_t last_command_sequence_ = 0;
    RadioEvents events_;
    std::array<std::optional<TelemetrySeen>, 16> telemetry_{};
    std::array<std::optional<codec::FlashStatus>, 16> flash_{};
    std::array<std::optional<Heard>, 16> flash_heard_{};
    std::deque<codec::ParamValue> values_;
    std::map<SendId, SendOutcome> outcomes_;
    std::vector<std::string> notices_;
    std::string last_error_;
    StationStats stats_{};
};

// Why a robot (or, nullopt, any robot) did not answer, with what to check: the modem
// silent (no P1 ever: power, port, baud rate), other robots or another team heard, or
// the modem delivering while the robot stays silent.
[[nodiscard]] std::string explain_no_answer(const Station& station, std::optional<std::uint8_t> robot, double waited_s);

// A steady clock in nanoseconds (the live tools' time).
[[nodiscard]] std::int64_t steady_now_ns();

}  // namespace rd::radio
