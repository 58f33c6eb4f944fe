#pragma once
// What the golden-vector checks share: key=value fields of a vector line, the digest of
// decoded values, and the encode -> compare -> decode -> re-encode check of one frame
// kind (check_frame, given an adapter: parse, encode, decode, digest).
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <string_view>

#include "rd/codec/codec_error.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/crc16.hpp"
#include "text.hpp"

namespace rd::testing::vectors {

using namespace rd::codec;
using Bytes = std::array<std::uint8_t, 1024>;
using sv = std::string_view;

struct NamedDecodeError {
    sv name;
    DecodeError error;
};
inline constexpr NamedDecodeError kDecodeErrors[] = {
    {"ok", DecodeError::Ok},
    {"too-short", DecodeError::TooShort},
    {"too-long", DecodeError::TooLong},
    {"bad-crc", DecodeError::BadCrc},
    {"bad-version", DecodeError::BadVersion},
    {"unknown-type", DecodeError::UnknownType},
    {"wrong-type", DecodeError::WrongType},
    {"too-many-robots", DecodeError::TooManyRobots},
    {"length-mismatch", DecodeError::LengthMismatch},
    {"reserved-value", DecodeError::ReservedValue},
    {"bad-robot-id", DecodeError::BadRobotId},
};
struct NamedEncodeError {
    sv name;
    EncodeError error;
};
inline constexpr NamedEncodeError kEncodeErrors[] = {
    {"buffer-too-small", EncodeError::BufferTooSmall},
    {"too-many-robots", EncodeError::TooManyRobots},
    {"duplicate-robot-id", EncodeError::DuplicateRobotId},
    {"bad-robot-id", EncodeError::BadRobotId},
    {"not-finite", EncodeError::NotFinite},
    {"bad-enum", EncodeError::BadEnum},
};
// key=value tokens of one segment of a vector line.
struct Fields {
    std::array<sv, 32> keys{};
    std::array<sv, 32> values{};
    std::size_t count = 0;
    bool bad = false;  // a malformed or unknown token: the vector file itself is wrong

    void add(sv token) {
        const std::size_t eq = token.find('=');
        if (eq == sv::npos || count == keys.size()) {
            bad = true;
            return;
        }
        keys[count] = token.substr(0, eq);
        values[count] = token.substr(eq + 1);
        ++count;
    }
    [[nodiscard]] const sv* find(sv key) const {
        for (std::size_t i = 0; i < count; ++i) {
            if (keys[i] == key) return &values[i];
        }
        return nullptr;
    }
    float f(sv key, float fallback) {
        const sv* v = find(key);
        float out = fallback;
        if (v && !parse_float(*v, out)) bad = true;
        return out;
    }
    std::uint32_t u(sv key, std::uint32_t fallback) {
        const sv* v = find(key);
        std::uint32_t out = fallback;
        if (v && !parse_uint(*v, out)) bad = true;
        return out;
    }
    template <typename Enum, std::size_t N>
    Enum e(sv key, Enum fallback, const sv (&names)[N]) {
        const sv* v = find(key);
        if (!v) return fallback;
        for (std::size_t i = 0; i < N; ++i) {
            if (names[i] == *v) return static_cast<Enum>(i);
        }
        std::uint32_t raw = 0;  // a number: deliberately out-of-range enums for error vectors
        if (parse_uint(*v, raw)) return static_cast<Enum>(raw);
        bad = true;
        return fallback;
    }
};

[[nodiscard]] inline Fields fields_of(sv body) {
    Fields fields;
    Tokens tokens(body);
    sv token;
    while (tokens.next(token)) fields.add(token);
    return fields;
}

// Digest of decoded values (floats by bit pattern) so reports from the two CPUs can
// be compared exactly.
class Digest {
   public:
    void u(std::uint32_t v) {
        const std::uint8_t b[] = {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
                                  static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
        crc_ = crc16_ccitt_false(b, crc_);
    }
    void f(float v) { u(std::bit_cast<std::uint32_t>(v)); }
    [[nodiscard]] std::uint16_t value() const { return crc_; }

   private:
    std::uint16_t crc_ = kCrc16Init;
};

// Team, sequence and robot id: the addressing every single-robot frame carries.
template <typename Frame>
void read_addressing(Fields& x, Frame& f) {
    f.team_id = static_cast<std::uint8_t>(x.u("team", 0));
    f.sequence = static_cast<std::uint16_t>(x.u("seq", 0));
    f.robot_id = static_cast<std::uint8_t>(x.u("id", 0));
}

template <typename Frame>
void digest_addressing(const Frame& f, Digest& d) {
    d.u(f.team_id);
    d.u(f.sequence);
    d.u(f.robot_id);
}

inline bool parse_byte_tokens(sv text, std::span<std::uint8_t> out, std::size_t& len) {
    Tokens tokens(text);
    sv token;
    len = 0;
    while (tokens.next(token)) {
        if (!parse_bytes(token, out, len)) return false;
    }
    return true;
}

struct Line {
    sv kind, name, body, expected;
};

// Encodes the given values and compares with the golden bytes (or the expected
// encode error); then decodes the golden bytes, re-encodes them bit for bit, and
// reports a digest of the decoded values.
template <typename Adapter>
bool check_frame(const Line& line, Text& report) {
    typename Adapter::Frame frame{};
    Fields fields;
    if (!Adapter::parse(line.body, frame, fields)) {
        report << " malformed-vector";
        return false;
    }
    const std::uint32_t buffer_size = fields.u("buf", 300);
    const std::uint32_t expected_saturated = fields.u("sat", 0);
    Bytes out{};
    const EncodeResult result =
        Adapter::encode(frame, std::span(out).first(std::min<std::size_t>(buffer_size, out.size())));

    if (!line.expected.empty() && line.expected.front() == '!') {
        for (const NamedEncodeError& e : kEncodeErrors) {
            if (e.name == line.expected.substr(1)) {
                report << " encode-error=" << to_string(result.error);
                return result.error == e.error;
            }
        }
        report << " unknown-error-name";
        return false;
    }
    Bytes golden{};
    std::size_t golden_len = 0;
    if (!parse_byte_tokens(line.expected, golden, golden_len)) {
        report << " malformed-expected";
        return false;
    }
    if (result.error != EncodeError::Ok) {
        report << " encode-error=" << to_string(result.error);
        return false;
    }
    report << " size=";
    report.dec(static_cast<std::int64_t>(result.size)) << " bytes=";
    report.hex_bytes(std::span(out).first(result.size));
    bool ok = result.size == golden_len &&
              std::equal(golden.begin(), golden.begin() + static_cast<std::ptrdiff_t>(golden_len), out.begin());
    if (result.saturated_fields != expected_saturated) {
        report << " saturated=";
        report.dec(result.saturated_fields);
        ok = false;
    }
    typename Adapter::Frame decoded{};
    const DecodeError de = Adapter::decode(std::span(golden).first(golden_len), decoded);
    if (de != DecodeError::Ok) {
        report << " decode-error=" << to_string(de);
        return false;
    }
    Bytes again{};
    const EncodeResult re = Adapter::encode(decoded, again);
    ok = ok && re.error == EncodeError::Ok && re.saturated_fields == 0 && re.size == golden_len &&
         std::equal(golden.begin(), golden.begin() + static_cast<std::ptrdiff_t>(golden_len), again.begin());
    Digest digest;
    Adapter::digest(decoded, digest);
    report << " decoded=";
    report.hex(digest.value(), 4);
    return ok;
}

}  // namespace rd::testing::vectors
