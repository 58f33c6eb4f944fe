// The modem's side of the framing (TbnCommandParser) over arbitrary bytes, fed whole and
// in random chunks with quiet-line breaks. Properties: no crash or out-of-bounds access;
// every command reported has a destination 0..255 and a length 1..max, and appears byte
// for byte ("@TBN" ddd lll message CR LF) in the input, so re-encoding it with the
// terminal side's encoder gives those bytes; counters agree with the events.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "rd/codec/futaba_modem_side.hpp"

using namespace rd::codec;

namespace {

struct Seen {
    std::vector<std::vector<std::uint8_t>> commands;  // re-encoded
    std::uint32_t errors = 0;
};

void record(TbnEvent event, const TbnCommandParser& parser, std::uint16_t max_message, Seen& seen) {
    if (event == TbnEvent::CommandError) {
        ++seen.errors;
        if (parser.error() == TbnParseError::None) std::abort();
        return;
    }
    if (event != TbnEvent::Command) return;
    const auto message = parser.message();
    if (parser.destination() > kModemMaxDestination || message.empty() || message.size() > max_message) std::abort();
    const ModemConfig config;
    std::vector<std::uint8_t> packet(kTbnOverheadBytes + message.size());
    const auto e = encode_tbn(config, parser.destination(), message, packet);
    if (e.error != ModemEncodeError::Ok || e.size != packet.size()) std::abort();
    seen.commands.push_back(std::move(packet));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> in(data, size);
    const auto max_message = static_cast<std::uint16_t>(size > 0 ? 1 + data[0] % kModemMaxMessageBytes : 255);

    TbnCommandParser whole(max_message);
    Seen a;
    for (const std::uint8_t b : in) record(whole.push(b), whole, max_message, a);
    std::uint32_t counted = 0;
    for (const auto e : whole.stats().errors) counted += e;
    if (counted != a.errors || whole.stats().commands != a.commands.size()) std::abort();
    for (const auto& p : a.commands)
        if (std::search(in.begin(), in.end(), p.begin(), p.end()) == in.end()) std::abort();

    // Chunked with quiet-line breaks between some chunks: every command found is still in the input.
    TbnCommandParser chunked(max_message);
    Seen b;
    std::size_t i = 0;
    std::uint32_t lcg = static_cast<std::uint32_t>(size) * 2654435761u + 1u;
    while (i < size) {
        lcg = lcg * 1664525u + 1013904223u;
        const std::size_t n = std::min<std::size_t>(size - i, 1 + (lcg >> 24) % 64);
        for (std::size_t k = 0; k < n; ++k) record(chunked.push(data[i + k]), chunked, max_message, b);
        i += n;
        if ((lcg >> 8) % 4 == 0) record(chunked.line_idle(), chunked, max_message, b);
    }
    for (const auto& p : b.commands)
        if (std::search(in.begin(), in.end(), p.begin(), p.end()) == in.end()) std::abort();
    return 0;
}
