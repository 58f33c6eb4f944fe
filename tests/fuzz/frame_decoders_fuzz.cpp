// Every frame decoder over arbitrary bytes. Properties checked, beyond "no crash,
// no out-of-bounds" (ASan/UBSan):
//  - a decoder that accepts a frame re-encodes it to exactly the same bytes;
//  - a rejected frame leaves the output object untouched.
// If the first byte is odd, the trailing CRC is recomputed first so the fuzzer gets
// past the CRC into the body decoders. The firmware image header decoder runs on the
// same bytes.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/crc16.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/telemetry_frame.hpp"

using namespace rd::codec;

namespace {

template <typename Frame, typename Decode, typename Encode>
void check(std::span<const std::uint8_t> in, Decode decode, Encode encode) {
    Frame sentinel{};
    sentinel.team_id = 0xA5;
    Frame out = sentinel;
    const DecodeError e = decode(in, out);
    if (e != DecodeError::Ok) {
        if (out.team_id != 0xA5) std::abort();  // rejected input changed the output
        return;
    }
    std::array<std::uint8_t, 300> again{};
    const EncodeResult r = encode(out, std::span(again));
    if (r.error != EncodeError::Ok || r.saturated_fields != 0 || r.size != in.size() ||
        !std::equal(in.begin(), in.end(), again.begin())) {
        std::abort();  // accepted bytes are not the canonical encoding of what was decoded
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool fix_crc = data[0] & 1;
    std::vector<std::uint8_t> frame(data + 1, data + size);
    if (fix_crc && frame.size() >= 2) {
        const std::uint16_t crc = crc16_ccitt_false(std::span(frame).first(frame.size() - 2));
        frame[frame.size() - 2] = static_cast<std::uint8_t>(crc >> 8);
        frame[frame.size() - 1] = static_cast<std::uint8_t>(crc);
    }
    const std::span<const std::uint8_t> in(frame);
    check<CommandFrame>(in, decode_command, encode_command);
    check<Telemetry>(in, decode_telemetry, encode_telemetry);
    check<BenchKick>(in, decode_bench_kick, encode_bench_kick);
    check<BenchDribble>(in, decode_bench_dribble, encode_bench_dribble);
    check<ParamRead>(in, decode_param_read, encode_param_read);
    check<ParamWrite>(in, decode_param_write, encode_param_write);
    check<ParamValue>(in, decode_param_value, encode_param_value);
    check<BenchWheel>(in, decode_bench_wheel, encode_bench_wheel);
    check<FlashBegin>(in, decode_flash_begin, encode_flash_begin);
    check<FlashData>(in, decode_flash_data, encode_flash_data);
    check<FlashControl>(in, decode_flash_control, encode_flash_control);
    check<FlashStatus>(in, decode_flash_status, encode_flash_status);
    // An image header that decodes is the canonical encoding of what it says.
    ImageHeader image;
    if (decode_image_header(in, image) == ImageError::Ok) {
        std::array<std::uint8_t, kImageHeaderBytes> again{};
        if (!encode_image_header(image, again) || !std::equal(again.begin(), again.end(), in.begin())) std::abort();
    }
    FrameHeader header;
    (void)read_envelope(in, header);
    return 0;
}
