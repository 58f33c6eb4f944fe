#pragma once
// rd bench: one robot on the bench, over any radio (host/radio). Each command says what
// the robot really did, from its telemetry and its answers: voltages before and after a
// kick, the time to charge, the speed a wheel or the roller reached. While a command
// runs the bench sends the robot a command frame every 20 ms (standing still, charging
// or discharging as the command needs), so the robot's failsafe keeps it alive; when the
// bench stops, the robot's failsafe stops it (and discharges its capacitor).
//
// Anything that fires a solenoid (kick, chip, discharge) needs `yes`.
#include <atomic>
#include <cstdint>
#include <string>

#include "rd/codec/command_frame.hpp"
#include "rd/radio/station.hpp"

namespace rd::bench {

// Exit codes: what went wrong, for scripts.
enum class Exit : int {
    Ok = 0,
    Transport = 1,  // the radio could not be opened
    Usage = 2,      // the command or a value was refused before anything was sent
    NoModem = 3,    // the modem does not answer
    NoRobot = 4,    // the modem answers, the robot does not
    NotDone = 5,    // the robot answered but did not do it (refused, faulted, too slow)
};

// Where the bench's words go: whole lines, and a live line rewritten in place on a
// terminal (on anything else, printed as a line at most every half second).
class Output {
   public:
    virtual ~Output() = default;
    virtual void line(const std::string& text) = 0;
    virtual void live(const std::string& text) = 0;
};

struct BenchConfig {
    std::uint8_t robot = 0;
    bool yes = false;            // solenoids may fire
    double for_s = 0.0;          // status / ir: this long (0: until stopped)
    double answer_wait_s = 1.5;  // the robot's telemetry must come within this
};

class Bench {
   public:
    Bench(radio::Station& station, Output& out, const BenchConfig& config, const std::atomic<bool>& stop);

    Exit status();
    Exit ir();
    Exit kick(codec::KickKind kind, float speed_mps);
    Exit charge(float volts, double hold_s);
    Exit discharge();
    Exit dribble(float speed_radps, double seconds);
    Exit wheels(float speed_radps, double seconds);
    Exit param_list();
    Exit param_get(const std::string& which);
    Exit param_set(const std::string& which, const std::string& value);

   private:
    struct Keep {
        bool charge = false;
        bool discharge = false;
    };
    struct ParamAnswer {
        bool answered = false;
        codec::ParamValue value{};
    };

    // Waits for the robot's telemetry; false (and says why, with what to check) if none.
    bool reached();
    // After reached() said no: the modem silent (NoModem) or the robot (NoRobot).
    [[nodiscard]] Exit unreached() const;
    // Runs the radio for `ms`, sending the keep-alive command frames; false when stopped.
    bool run(int ms, const std::function<bool()>& done = {});
    void keep_alive();
    [[nodiscard]] const codec::Telemetry* telemetry() const;
    [[nodiscard]] double age_s() const;  // of the newest telemetry
    ParamAnswer read_param(std::uint16_t id);
    ParamAnswer write_param(std::uint16_t id, float value);
    ParamAnswer param_exchange(std::span<const std::uint8_t> frame, std::uint16_t sequence);
    // Sends a bench frame to the robot (its resends have the same sequence).
    bool send_frame(std::span<const std::uint8_t> frame);
    Exit silent();  // the robot stopped answering mid-command
    [[nodiscard]] std::string who() const;
    [[nodiscard]] std::string explain_silence() const;
    [[nodiscard]] double since_s(std::int64_t t0_ns) const;

    radio::Station& station_;
    Output& out_;
    BenchConfig config_;
    const std::atomic<bool>& stop_;
    Keep keep_{};
    std::int64_t last_command_ns_ = 0;
};

// One telemetry frame as a status line: battery, capacitor and kicker, ball and IR,
// wheels, link quality, faults.
[[nodiscard]] std::string status_line(const codec::Telemetry& t, std::uint16_t modem_address, double age_s);
[[nodiscard]] std::string fault_names(std::uint16_t faults);

}  // namespace rd::bench
