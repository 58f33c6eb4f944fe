#include "flash_vectors.hpp"

#include "rd/codec/crc32.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/codec/flash_frames.hpp"

namespace rd::testing::vectors {
namespace {

constexpr sv kBoardNames[] = {"none", "gen5", "sh2a-sim", "sim"};
constexpr sv kFlashStateNames[] = {"idle", "erasing", "receiving", "verifying", "committed", "failed", "restarting"};
constexpr sv kFlashFaultNames[] = {"none",          "wrong-board", "too-large",     "bad-chunk", "flash-error",
                                   "verify-failed", "incomplete",  "not-committed", "busy",      "unknown"};
constexpr sv kControlNames[] = {"query", "commit", "restart", "abort"};
constexpr FrameType kControlTypes[] = {FrameType::FlashQuery, FrameType::FlashCommit, FrameType::FlashRestart,
                                       FrameType::FlashAbort};
constexpr sv kImageErrorNames[] = {"ok", "too-short", "bad-magic", "bad-format", "bad-header-crc", "bad-field"};

ImageHeader read_image(Fields& x) {
    ImageHeader h;
    h.board = static_cast<std::uint8_t>(x.e("board", BoardId::Sim, kBoardNames));
    h.version = x.u("version", 0);
    h.payload_bytes = x.u("length", 0);
    h.payload_crc = x.u("crc", 0);
    h.build_time = x.u("build", 0);
    return h;
}

void digest_image(const ImageHeader& h, Digest& d) {
    d.u(h.board);
    d.u(h.version);
    d.u(h.payload_bytes);
    d.u(h.payload_crc);
    d.u(h.build_time);
}

struct FlashBeginAdapter {
    using Frame = FlashBegin;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        f.team_id = static_cast<std::uint8_t>(x.u("team", 0));
        f.sequence = static_cast<std::uint16_t>(x.u("seq", 0));
        f.robots = static_cast<std::uint16_t>(x.u("robots", 0));
        f.session = static_cast<std::uint16_t>(x.u("session", 0));
        f.chunk_bytes = static_cast<std::uint8_t>(x.u("chunk", 0));
        if (x.u("chunk", 0) > 255) x.bad = true;
        f.image = read_image(x);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_flash_begin(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_flash_begin(in, f); }
    static void digest(const Frame& f, Digest& d) {
        d.u(f.team_id);
        d.u(f.sequence);
        d.u(f.robots);
        d.u(f.session);
        d.u(f.chunk_bytes);
        digest_image(f.image, d);
    }
};

struct FlashDataAdapter {
    using Frame = FlashData;
    static bool parse(sv body, Frame& f, Fields& x) {
        static Bytes data{};  // the frame points into it
        x = fields_of(body);
        f.team_id = static_cast<std::uint8_t>(x.u("team", 0));
        f.sequence = static_cast<std::uint16_t>(x.u("seq", 0));
        f.session = static_cast<std::uint16_t>(x.u("session", 0));
        f.offset = x.u("offset", 0);
        std::size_t len = 0;
        const sv* hex = x.find("data");
        if (hex == nullptr || !parse_bytes(*hex, data, len)) return false;
        f.data = std::span<const std::uint8_t>(data).first(len);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_flash_data(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_flash_data(in, f); }
    static void digest(const Frame& f, Digest& d) {
        d.u(f.team_id);
        d.u(f.sequence);
        d.u(f.session);
        d.u(f.offset);
        d.u(static_cast<std::uint32_t>(f.data.size()));
        d.u(crc32(f.data));
    }
};

struct FlashControlAdapter {
    using Frame = FlashControl;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        f.type = kControlTypes[static_cast<std::size_t>(x.e("type", std::uint8_t{0}, kControlNames)) % 4];
        f.team_id = static_cast<std::uint8_t>(x.u("team", 0));
        f.sequence = static_cast<std::uint16_t>(x.u("seq", 0));
        f.robots = static_cast<std::uint16_t>(x.u("robots", 0));
        f.session = static_cast<std::uint16_t>(x.u("session", 0));
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_flash_control(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_flash_control(in, f); }
    static void digest(const Frame& f, Digest& d) {
        d.u(static_cast<std::uint32_t>(f.type));
        d.u(f.team_id);
        d.u(f.sequence);
        d.u(f.robots);
        d.u(f.session);
    }
};

struct FlashStatusAdapter {
    using Frame = FlashStatus;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.session = static_cast<std::uint16_t>(x.u("session", 0));
        f.state = x.e("state", FlashState::Idle, kFlashStateNames);
        f.fault = x.e("fault", FlashFault::None, kFlashFaultNames);
        f.board = static_cast<std::uint8_t>(x.u("board", 0));
        f.running_version = x.u("running", 0);
        f.received = x.u("received", 0);
        f.staged_version = x.u("staged", 0);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_flash_status(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_flash_status(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(f.session);
        d.u(static_cast<std::uint32_t>(f.state));
        d.u(static_cast<std::uint32_t>(f.fault));
        d.u(f.board);
        d.u(f.running_version);
        d.u(f.received);
        d.u(f.staged_version);
    }
};

bool check_crc32(const Line& line, Text& report) {
    Bytes in{};
    std::size_t len = 0;
    if (!parse_byte_tokens(line.body, in, len)) {
        report << " malformed-vector";
        return false;
    }
    const std::uint32_t crc = crc32(std::span<const std::uint8_t>(in).first(len));
    // In two pieces too: the incremental form the robot uses while verifying.
    const std::size_t half = len / 2;
    const std::uint32_t pieces =
        crc32_final(crc32_update(crc32_update(kCrc32Init, std::span<const std::uint8_t>(in).first(half)),
                                 std::span<const std::uint8_t>(in).subspan(half, len - half)));
    std::uint32_t expected = 0;
    report << " crc32=";
    report.hex(crc, 8);
    return parse_uint(trim(line.expected), expected) && expected == crc && pieces == crc;
}

bool check_image_header(const Line& line, Text& report) {
    Fields x = fields_of(line.body);
    const ImageHeader h = read_image(x);
    if (x.bad) {
        report << " malformed-vector";
        return false;
    }
    std::uint8_t out[kImageHeaderBytes]{};
    const bool encoded = encode_image_header(h, out);
    if (line.expected == "!refused") {
        report << (encoded ? " encoded" : " refused");
        return !encoded;
    }
    Bytes golden{};
    std::size_t golden_len = 0;
    if (!encoded || !parse_byte_tokens(line.expected, golden, golden_len) || golden_len != kImageHeaderBytes) {
        report << " encode-failed";
        return false;
    }
    report << " bytes=";
    report.hex_bytes(out);
    ImageHeader decoded;
    const ImageError e = decode_image_header(std::span<const std::uint8_t>(golden).first(golden_len), decoded);
    Digest d;
    digest_image(decoded, d);
    report << " decoded=";
    report.hex(d.value(), 4);
    return e == ImageError::Ok && decoded == h && std::equal(out, out + kImageHeaderBytes, golden.begin());
}

bool check_image_error(const Line& line, Text& report) {
    Bytes in{};
    std::size_t len = 0;
    if (!parse_byte_tokens(line.body, in, len)) {
        report << " malformed-vector";
        return false;
    }
    ImageHeader h;
    const ImageError e = decode_image_header(std::span<const std::uint8_t>(in).first(len), h);
    const auto index = static_cast<std::size_t>(e);
    report << " error=" << (index < std::size(kImageErrorNames) ? kImageErrorNames[index] : sv("?"));
    return index < std::size(kImageErrorNames) && kImageErrorNames[index] == trim(line.expected);
}

}  // namespace

bool run_flash_line(const Line& line, Text& report, bool& known) {
    known = true;
    if (line.kind == "crc32") return check_crc32(line, report);
    if (line.kind == "image-header") return check_image_header(line, report);
    if (line.kind == "image-error") return check_image_error(line, report);
    if (line.kind == "flash-begin") return check_frame<FlashBeginAdapter>(line, report);
    if (line.kind == "flash-data") return check_frame<FlashDataAdapter>(line, report);
    if (line.kind == "flash-control") return check_frame<FlashControlAdapter>(line, report);
    if (line.kind == "flash-status") return check_frame<FlashStatusAdapter>(line, report);
    known = false;
    return false;
}

bool decode_with_flash_decoder(sv decoder, std::span<const std::uint8_t> bytes, DecodeError& got) {
    if (decoder == "flash-begin") {
        FlashBegin f;
        got = decode_flash_begin(bytes, f);
    } else if (decoder == "flash-data") {
        FlashData f;
        got = decode_flash_data(bytes, f);
    } else if (decoder == "flash-control") {
        FlashControl f;
        got = decode_flash_control(bytes, f);
    } else if (decoder == "flash-status") {
        FlashStatus f;
        got = decode_flash_status(bytes, f);
    } else {
        return false;
    }
    return true;
}

}  // namespace rd::testing::vectors
