#include <CppUTest/TestHarness.h>
#include <zlib.h>

#include <array>
#include <random>
#include <vector>

#include "rd/codec/crc32.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/codec/flash_frames.hpp"

using namespace rd::codec;

TEST_GROUP(Crc32){};

TEST(Crc32, AgreesWithZlibOnRandomData) {
    std::mt19937 rng(5);
    for (int n = 0; n < 200; ++n) {
        std::vector<std::uint8_t> data(rng() % 2000);
        for (auto& b : data) b = static_cast<std::uint8_t>(rng());
        const auto z = static_cast<std::uint32_t>(::crc32(0L, data.data(), static_cast<uInt>(data.size())));
        UNSIGNED_LONGS_EQUAL(z, crc32(data));
        // Any split gives the same CRC incrementally.
        const std::size_t cut = data.empty() ? 0 : rng() % data.size();
        const std::uint32_t s = crc32_update(kCrc32Init, std::span(data).first(cut));
        UNSIGNED_LONGS_EQUAL(z, crc32_final(crc32_update(s, std::span(data).subspan(cut))));
    }
}

TEST_GROUP(ImageHeader){};

TEST(ImageHeader, RoundTripsAndRefusesEveryDamagedByte) {
    ImageHeader h{static_cast<std::uint8_t>(BoardId::Gen5), make_version(1, 4, 2), 44436, 0x12345678u, 1767225600u};
    std::array<std::uint8_t, kImageHeaderBytes> bytes{};
    CHECK(encode_image_header(h, bytes));
    ImageHeader back;
    CHECK(decode_image_header(bytes, back) == ImageError::Ok);
    CHECK(back == h);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        for (unsigned bit = 0; bit < 8; ++bit) {
            auto damaged = bytes;
            damaged[i] = static_cast<std::uint8_t>(damaged[i] ^ (1u << bit));
            CHECK_TEXT(decode_image_header(damaged, back) != ImageError::Ok, "a flipped bit must be refused");
        }
    }
    CHECK(decode_image_header(std::span(bytes).first(31), back) == ImageError::TooShort);
}

TEST(ImageHeader, VersionsAndBoards) {
    std::array<char, 12> text{};
    STRCMP_EQUAL("1.4.2", format_version(make_version(1, 4, 2), text));
    STRCMP_EQUAL("255.0.10", format_version(make_version(255, 0, 10), text));
    BoardId b{};
    CHECK(board_from_name("sim", b) && b == BoardId::Sim);
    CHECK(board_from_name("gen5", b) && b == BoardId::Gen5);
    CHECK_FALSE(board_from_name("gen6", b));
    STRCMP_EQUAL("unknown", board_name(9));
}

TEST_GROUP(FlashFrames){};

TEST(FlashFrames, DataCarriesItsBytesAndRefusesOversizedChunks) {
    std::array<std::uint8_t, kMaxFlashChunkBytes + 1> chunk{};
    for (std::size_t i = 0; i < chunk.size(); ++i) chunk[i] = static_cast<std::uint8_t>(i);
    std::array<std::uint8_t, 300> out{};
    FlashData d{1, 2, 3, 1000, std::span(chunk).first(kMaxFlashChunkBytes)};
    const auto e = encode_flash_data(d, out);
    CHECK(e.error == EncodeError::Ok);
    LONGS_EQUAL(kMaxFlashDataFrameBytes, e.size);
    FlashData back;
    CHECK(decode_flash_data(std::span(out).first(e.size), back) == DecodeError::Ok);
    LONGS_EQUAL(1000, back.offset);
    CHECK(std::equal(back.data.begin(), back.data.end(), chunk.begin()) && back.data.size() == kMaxFlashChunkBytes);
    d.data = chunk;
    CHECK(encode_flash_data(d, out).error == EncodeError::BadEnum);
    d.data = {};
    CHECK(encode_flash_data(d, out).error == EncodeError::BadEnum);
}

TEST(FlashFrames, StatusAndControlRoundTrip) {
    std::array<std::uint8_t, 64> out{};
    const FlashStatus s{1, 9, 15, 77, FlashState::Committed, FlashFault::None, 3, 0x010000, 9000, 0x010001};
    const auto e = encode_flash_status(s, out);
    LONGS_EQUAL(kFlashStatusFrameBytes, e.size);
    FlashStatus back;
    CHECK(decode_flash_status(std::span(out).first(e.size), back) == DecodeError::Ok);
    LONGS_EQUAL(15, back.robot_id);
    CHECK(back.state == FlashState::Committed);
    LONGS_EQUAL(9000, back.received);
    const FlashControl c{FrameType::FlashRestart, 1, 2, 0x8001, 77};
    const auto ce = encode_flash_control(c, out);
    FlashControl cb;
    CHECK(decode_flash_control(std::span(out).first(ce.size), cb) == DecodeError::Ok);
    CHECK(cb.type == FrameType::FlashRestart);
    CHECK(robot_in_mask(cb.robots, 0) && robot_in_mask(cb.robots, 15) && !robot_in_mask(cb.robots, 1));
    CHECK(encode_flash_control({FrameType::Command, 1, 2, 1, 1}, out).error == EncodeError::BadEnum);
    CHECK_FALSE(robot_in_mask(0xFFFF, 16));
}
