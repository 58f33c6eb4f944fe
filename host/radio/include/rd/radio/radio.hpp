#pragma once
// The radio to the robots, one interface for every transport: frames out (one broadcast
// command frame per batch for all robots; bench, parameter and flash frames to one
// robot or all), frames back with the modem address they came from, and what became of
// each send. Robots are named by id; the transport knows how to reach them (a Futaba
// modem's address, a simulator's robot). Non-blocking but for poll()'s bounded wait, and
// time comes from the caller (a wall clock live, simulated time in the simulator), so
// the same code runs at 50x real time in the built-in simulator.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rd/radio/serial_port.hpp"
#include "rd/result.hpp"

namespace rd::radio {

// What became of one send (the modem's final reply, or why there was none).
enum class SendOutcome : std::uint8_t {
    Delivered = 0,  // P0: the destination acknowledged (for broadcast: all repeats sent)
    NoAnswer,       // N1: the destination's modem did not answer
    NotAccepting,   // N2
    BufferFull,     // N3: the destination's receive buffer is full
    CommandError,   // N0: the modem refused the command (a bug on our side)
    NoReply,        // the modem never answered P1 within the timeout: is it there, at this baud rate?
    NoFinal,        // P1 came, then nothing within the reply timeout
    Replaced,       // a command frame replaced by a newer one before the modem was free
};
[[nodiscard]] const char* to_string(SendOutcome outcome);

using SendId = std::uint32_t;

// What a received frame holds: a robot's frame (shared/ codec bytes), or a message another
// simulator sent about our robots (the grsim: and simctl: transports), as it came.
enum class FrameOrigin : std::uint8_t { Robot, GrsimStatus, RobotFeedback };

struct ReceivedFrame {
    std::int64_t at_ns = 0;
    std::uint16_t source = 0;  // the sender's modem address (RBN); 0 for a simulator's
    std::vector<std::uint8_t> bytes;
    FrameOrigin origin = FrameOrigin::Robot;
};

struct SendDone {
    SendId id = 0;
    SendOutcome outcome = SendOutcome::Delivered;
    std::int64_t at_ns = 0;
};

struct RadioEvents {
    std::vector<ReceivedFrame> frames;
    std::vector<SendDone> sends;
    std::vector<std::string> notices;  // the transport went away or came back
    void clear() {
        frames.clear();
        sends.clear();
        notices.clear();
    }
};

struct RadioStats {
    std::uint64_t sent = 0;              // commands written to the modem
    std::uint64_t replies_accepted = 0;  // P1 (and P2)
    std::uint64_t delivered = 0;         // P0
    std::uint64_t no_answer = 0;         // N1..N3
    std::uint64_t command_errors = 0;    // N0
    std::uint64_t no_reply = 0;          // no P1 in time
    std::uint64_t no_final = 0;          // no P0/N in time after P1
    std::uint64_t replaced = 0;          // command frames that never went out (a newer one did)
    std::uint64_t frames_received = 0;
    std::uint64_t receive_errors = 0;  // damaged RBN packets, bytes outside packets
    std::uint64_t bytes_out = 0;
    std::uint64_t bytes_in = 0;
};

enum class RadioError : std::uint8_t {
    Port,      // the transport failed (the message says how); poll again to retry
    TooLarge,  // a frame longer than one modem packet
};

class Radio {
   public:
    virtual ~Radio() = default;
    // The command frame for all robots; replaces one that is still waiting (the newest wins).
    virtual SendId send_command(std::span<const std::uint8_t> frame) = 0;
    // Any other frame, for one robot (robot_id) or all (nullopt), in order, after what
    // waits already; ahead of the next command frame.
    virtual Result<SendId, RadioError> send(std::optional<std::uint8_t> robot_id,
                                            std::span<const std::uint8_t> frame) = 0;
    // Writes what waits when the modem is free, reads what came (waiting at most wait_ms
    // if there is nothing to do), and reports it in `out` (appended).
    virtual Result<Ok, RadioError> poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) = 0;
    // Nothing waits and nothing is in flight.
    [[nodiscard]] virtual bool idle() const = 0;
    [[nodiscard]] virtual std::string describe() const = 0;
    [[nodiscard]] virtual const RadioStats& stats() const = 0;
};

// The robot id a robot's frame names (telemetry, parameter value, flash status), if any.
[[nodiscard]] std::optional<std::uint8_t> sender_robot(std::span<const std::uint8_t> frame);

}  // namespace rd::radio
