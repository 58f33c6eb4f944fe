#include "boot/image_slot.hpp"

#include <array>

namespace rd::fw {
namespace {

constexpr std::uint8_t kCommitName[8] = {'R', 'D', 'C', 'O', 'M', 'M', 'I', 'T'};
constexpr std::uint8_t kInstalledName[8] = {'R', 'D', 'I', 'N', 'S', 'T', 'A', 'L'};
constexpr std::uint8_t kMarkFill = 0x5A;
constexpr std::uint32_t kReadPiece = 64;  // stack bytes per synchronous read

void put_u32(std::span<std::uint8_t> out, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}

}  // namespace

SlotLayout layout_of(hal::ImageFlash& flash) {
    const hal::ImageFlashGeometry g = flash.geometry();
    return {g.size_bytes, g.program_unit};
}

std::uint32_t header_crc(const codec::ImageHeader& header) {
    std::array<std::uint8_t, codec::kImageHeaderBytes> bytes{};
    if (!codec::encode_image_header(header, bytes)) return 0;
    std::uint32_t crc = 0;
    for (std::size_t i = bytes.size() - 4; i < bytes.size(); ++i) crc = crc << 8 | bytes[i];
    return crc;
}

void make_mark(SlotMark mark, std::uint32_t crc, std::span<std::uint8_t> out) {
    for (auto& b : out) b = kMarkFill;
    const std::uint8_t* name = mark == SlotMark::Commit ? kCommitName : kInstalledName;
    for (std::size_t i = 0; i < 8 && i < out.size(); ++i) out[i] = name[i];
    if (out.size() < kMinImageUnit) return;
    put_u32(out, 8, crc);
    put_u32(out, 12, ~crc);
}

hal::FlashStatus read_slot_header(hal::ImageFlash& flash, std::uint8_t board, SlotImage& out) {
    out = {};
    const SlotLayout layout = layout_of(flash);
    if (!layout.valid()) return hal::FlashStatus::OutOfRange;
    std::array<std::uint8_t, codec::kImageHeaderBytes> bytes{};
    if (const auto s = flash.read(0, bytes); s != hal::FlashStatus::Ok) return s;
    codec::ImageHeader h;
    if (codec::decode_image_header(bytes, h) != codec::ImageError::Ok) return hal::FlashStatus::Ok;
    if (h.board != board || h.payload_bytes > layout.max_payload()) return hal::FlashStatus::Ok;
    out = {true, h};
    return hal::FlashStatus::Ok;
}

hal::FlashStatus read_mark(hal::ImageFlash& flash, SlotMark mark, const codec::ImageHeader& header, bool& marked) {
    marked = false;
    const SlotLayout layout = layout_of(flash);
    if (!layout.valid()) return hal::FlashStatus::OutOfRange;
    std::array<std::uint8_t, kMaxImageUnit> want{};
    const auto expected = std::span<std::uint8_t>(want).first(layout.unit);
    make_mark(mark, header_crc(header), expected);
    std::array<std::uint8_t, kReadPiece> got{};
    for (std::uint32_t at = 0; at < layout.unit; at += kReadPiece) {
        const auto piece =
            std::span<std::uint8_t>(got).first(layout.unit - at < kReadPiece ? layout.unit - at : kReadPiece);
        if (const auto s = flash.read(layout.mark_offset(mark) + at, piece); s != hal::FlashStatus::Ok) return s;
        for (std::size_t i = 0; i < piece.size(); ++i)
            if (piece[i] != expected[at + i]) return hal::FlashStatus::Ok;
    }
    marked = true;
    return hal::FlashStatus::Ok;
}

hal::FlashStatus PayloadCheck::step(hal::ImageFlash& flash, std::uint32_t piece_bytes) {
    std::array<std::uint8_t, kMaxImageUnit> buffer{};
    const std::uint32_t left = header_.payload_bytes - done_;
    std::uint32_t n = piece_bytes < left ? piece_bytes : left;
    if (n > buffer.size()) n = static_cast<std::uint32_t>(buffer.size());
    if (n == 0) return hal::FlashStatus::Ok;
    const auto piece = std::span<std::uint8_t>(buffer).first(n);
    if (const auto s = flash.read(static_cast<std::uint32_t>(codec::kImageHeaderBytes) + done_, piece);
        s != hal::FlashStatus::Ok) {
        return s;
    }
    state_ = codec::crc32_update(state_, piece);
    done_ += n;
    return hal::FlashStatus::Ok;
}

bool PayloadCheck::matches() const { return finished() && codec::crc32_final(state_) == header_.payload_crc; }

hal::FlashStatus check_payload(hal::ImageFlash& flash, const codec::ImageHeader& header, bool& matches) {
    PayloadCheck check;
    check.start(header);
    while (!check.finished()) {
        if (const auto s = check.step(flash, kMaxImageUnit); s != hal::FlashStatus::Ok) {
            matches = false;
            return s;
        }
    }
    matches = check.matches();
    return hal::FlashStatus::Ok;
}

hal::FlashStatus finish_operation(hal::ImageFlash& flash, FlashIdle& idle, std::uint32_t max_polls) {
    for (std::uint32_t i = 0; i < max_polls; ++i) {
        const hal::FlashStatus s = flash.poll();
        if (s != hal::FlashStatus::Busy) return s;
        idle.wait();
    }
    flash.abort();
    return hal::FlashStatus::DeviceError;
}

}  // namespace rd::fw
