#include "rd/flash/image_file.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "rd/codec/crc32.hpp"

namespace rd::flash {

std::string describe(const codec::ImageHeader& h) {
    std::array<char, 12> version{};
    return fmt::format("{} {}, {} bytes, CRC-32 {:08x}", codec::board_name(h.board),
                       codec::format_version(h.version, version), h.payload_bytes, h.payload_crc);
}

Result<ImageFile, ImageFileError> read_image_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(ImageFileError::Read, path + ": " + std::strerror(errno));
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ImageFile image;
    const auto e = codec::decode_image_header(bytes, image.header);
    if (e != codec::ImageError::Ok) return fail(ImageFileError::NotAnImage, path + ": " + codec::to_string(e));
    const std::size_t have = bytes.size() - codec::kImageHeaderBytes;
    if (have < image.header.payload_bytes) {
        return fail(ImageFileError::Truncated, fmt::format("{}: truncated: the header announces {} bytes of payload, "
                                                           "the file holds {}",
                                                           path, image.header.payload_bytes, have));
    }
    if (have > image.header.payload_bytes) {
        return fail(ImageFileError::TooLong,
                    fmt::format("{}: {} bytes after the {} the header announces", path,
                                have - image.header.payload_bytes, image.header.payload_bytes));
    }
    image.payload.assign(bytes.begin() + codec::kImageHeaderBytes, bytes.end());
    const std::uint32_t crc = codec::crc32(image.payload);
    if (crc != image.header.payload_crc) {
        return fail(ImageFileError::Corrupted, fmt::format("{}: corrupted: the payload's CRC-32 is {:08x}, the header "
                                                           "says {:08x}",
                                                           path, crc, image.header.payload_crc));
    }
    return image;
}

Result<codec::ImageHeader, ImageFileError> write_image_file(const std::string& path, std::uint8_t board,
                                                            std::uint32_t version, std::uint32_t build_time,
                                                            const std::vector<std::uint8_t>& payload) {
    const codec::ImageHeader h{board, version, static_cast<std::uint32_t>(payload.size()), codec::crc32(payload),
                               build_time};
    std::array<std::uint8_t, codec::kImageHeaderBytes> header{};
    if (payload.empty() || payload.size() > 0xFFFFFFFFu || !codec::encode_image_header(h, header))
        return fail(ImageFileError::Write, path + ": an image needs a payload and a version up to 255.255.255");
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(header.data()), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
    if (!out) return fail(ImageFileError::Write, path + ": cannot write: " + std::strerror(errno));
    return h;
}

}  // namespace rd::flash
