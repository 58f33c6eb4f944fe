#include "rd/codec/firmware_image.hpp"

#include "rd/codec/byte_io.hpp"
#include "rd/codec/crc32.hpp"

namespace rd::codec {
namespace {

constexpr std::size_t kHeaderCrcOffset = kImageHeaderBytes - 4;

bool equal(const char* a, const char* b) {
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

}  // namespace

const char* board_name(std::uint8_t board) {
    switch (static_cast<BoardId>(board)) {
        case BoardId::Gen5: return "gen5";
        case BoardId::Sh2aSim: return "sh2a-sim";
        case BoardId::Sim: return "sim";
    }
    return "unknown";
}

bool board_from_name(const char* name, BoardId& out) {
    for (const BoardId b : {BoardId::Gen5, BoardId::Sh2aSim, BoardId::Sim}) {
        if (equal(name, board_name(static_cast<std::uint8_t>(b)))) {
            out = b;
            return true;
        }
    }
    return false;
}

const char* to_string(ImageError error) {
    switch (error) {
        case ImageError::Ok: return "ok";
        case ImageError::TooShort: return "shorter than an image header";
        case ImageError::BadMagic: return "not a firmware image (no RDFW magic)";
        case ImageError::BadFormat: return "unknown image format";
        case ImageError::BadHeaderCrc: return "image header damaged (CRC)";
        case ImageError::BadField: return "image header field out of range";
    }
    return "unknown image error";
}

const char* format_version(std::uint32_t version, std::span<char> out) {
    if (out.size() < 12) {
        if (!out.empty()) out[0] = '\0';
        return out.data();
    }
    std::size_t pos = 0;
    const auto put = [&](std::uint32_t n) {
        char digits[3];
        std::size_t k = 0;
        do {
            digits[k++] = static_cast<char>('0' + n % 10);
            n /= 10;
        } while (n != 0);
        while (k > 0) out[pos++] = digits[--k];
    };
    put(version >> 16 & 0xFFu);
    out[pos++] = '.';
    put(version >> 8 & 0xFFu);
    out[pos++] = '.';
    put(version & 0xFFu);
    out[pos] = '\0';
    return out.data();
}

bool encode_image_header(const ImageHeader& h, std::span<std::uint8_t> out) {
    if (out.size() < kImageHeaderBytes || h.version > kMaxImageVersion || h.payload_bytes == 0) return false;
    ByteWriter w(out);
    for (const std::uint8_t m : kImageMagic) w.u8(m);
    w.u8(kImageFormat);
    w.u8(h.board);
    w.u16(static_cast<std::uint16_t>(kImageHeaderBytes));
    w.u32(h.version);
    w.u32(h.payload_bytes);
    w.u32(h.payload_crc);
    w.u32(h.build_time);
    w.u32(0);
    w.u32(crc32(out.first(kHeaderCrcOffset)));
    return !w.overflow();
}

ImageError decode_image_header(std::span<const std::uint8_t> in, ImageHeader& header) {
    if (in.size() < kImageHeaderBytes) return ImageError::TooShort;
    for (std::size_t i = 0; i < sizeof kImageMagic; ++i)
        if (in[i] != kImageMagic[i]) return ImageError::BadMagic;
    ByteReader r(in.subspan(4, kImageHeaderBytes - 4));
    const std::uint8_t format = r.u8();
    const std::uint8_t board = r.u8();
    const std::uint16_t size = r.u16();
    if (format != kImageFormat || size != kImageHeaderBytes) return ImageError::BadFormat;
    ImageHeader h;
    h.board = board;
    h.version = r.u32();
    h.payload_bytes = r.u32();
    h.payload_crc = r.u32();
    h.build_time = r.u32();
    const std::uint32_t reserved = r.u32();
    const std::uint32_t crc = r.u32();
    if (crc != crc32(in.first(kHeaderCrcOffset))) return ImageError::BadHeaderCrc;
    if (h.version > kMaxImageVersion || h.payload_bytes == 0 || reserved != 0) return ImageError::BadField;
    header = h;
    return ImageError::Ok;
}

}  // namespace rd::codec
