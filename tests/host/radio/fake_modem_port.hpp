#pragma once
// A serial port with a scripted Futaba modem behind it, for the host's modem protocol:
// every @TBN command the host writes is parsed by shared/'s modem side and answered as
// the test says (P1 then P0, P1 then N1, nothing at all, P1 only), after a delay in the
// test's time; frames can be handed to the host as RBN packets.
#include <deque>
#include <optional>
#include <vector>

#include "rd/codec/futaba_modem_side.hpp"
#include "rd/radio/serial_port.hpp"

namespace rd::radio::test {

enum class ModemReply : std::uint8_t { P1P0, P1N1, P1N3, N0, Silent, P1Only };

class FakeModemPort final : public SerialPort {
   public:
    Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int /*wait_ms*/) override {
        std::size_t n = 0;
        while (n < out.size() && !to_host.empty()) {
            out[n++] = to_host.front();
            to_host.pop_front();
        }
        return n;
    }
    Result<Ok, PortError> write(std::span<const std::uint8_t> bytes) override {
        if (unplugged) return fail(PortError::Gone, "fake: unplugged");
        for (const std::uint8_t b : bytes) {
            const auto e = parser.push(b);
            if (e == codec::TbnEvent::Command) {
                commands.push_back({parser.destination(), {parser.message().begin(), parser.message().end()}});
                answer(reply);
            } else if (e == codec::TbnEvent::CommandError) {
                answer(ModemReply::N0);
            }
        }
        return Ok{};
    }
    std::string describe() const override { return "fake modem"; }

    void deliver(std::uint16_t source, std::span<const std::uint8_t> frame) {
        std::vector<std::uint8_t> packet(codec::kRbnOverheadBytes + frame.size());
        const auto e = codec::encode_rbn(source, frame, packet);
        to_host.insert(to_host.end(), packet.begin(), packet.begin() + static_cast<std::ptrdiff_t>(e.size));
    }
    void put(const char* text) {
        for (const char* c = text; *c != '\0'; ++c) to_host.push_back(static_cast<std::uint8_t>(*c));
    }

    struct Command {
        std::uint16_t destination;
        std::vector<std::uint8_t> message;
    };
    ModemReply reply = ModemReply::P1P0;
    bool unplugged = false;
    std::vector<Command> commands;
    std::deque<std::uint8_t> to_host;

   private:
    void answer(ModemReply r) {
        switch (r) {
            case ModemReply::P1P0: put("P1\r\nP0\r\n"); break;
            case ModemReply::P1N1: put("P1\r\nN1\r\n"); break;
            case ModemReply::P1N3: put("P1\r\nN3\r\n"); break;
            case ModemReply::N0: put("N0\r\n"); break;
            case ModemReply::P1Only: put("P1\r\n"); break;
            case ModemReply::Silent: break;
        }
    }
    codec::TbnCommandParser parser;
};

}  // namespace rd::radio::test
