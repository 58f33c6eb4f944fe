#include "boot/boot_loader.hpp"

#include <array>

namespace rd::fw {
namespace {

struct Area {
    SlotImage image{};
    bool intact = false;  // header, board and payload CRC-32 all check
};

hal::FlashStatus examine(hal::ImageFlash& flash, std::uint8_t board, Area& area) {
    area = {};
    if (const auto s = read_slot_header(flash, board, area.image); s != hal::FlashStatus::Ok) return s;
    if (!area.image.present) return hal::FlashStatus::Ok;
    return check_payload(flash, area.image.header, area.intact);
}

// Erases the running area's blocks over the image, copies it unit by unit from the
// inactive area, and checks what was written.
hal::FlashStatus copy_image(hal::ImageFlash& running, hal::ImageFlash& inactive, const codec::ImageHeader& header,
                            const BootConfig& config, FlashIdle& idle) {
    const SlotLayout to = layout_of(running);
    const SlotLayout from = layout_of(inactive);
    const std::uint32_t span = to.image_span(header.payload_bytes);
    for (std::uint32_t at = 0; at < span;) {
        const hal::FlashBlock block = running.block_at(at);
        if (block.bytes == 0 || block.offset != at) return hal::FlashStatus::OutOfRange;
        if (const auto s = running.start_erase(block.offset); s != hal::FlashStatus::Ok) return s;
        if (const auto s = finish_operation(running, idle, config.max_polls_per_op); s != hal::FlashStatus::Ok)
            return s;
        at += block.bytes;
    }
    std::array<std::uint8_t, kMaxImageUnit> unit{};
    const std::uint32_t step = to.unit;
    const std::uint32_t copied = from.image_span(header.payload_bytes);  // what the updater programmed
    for (std::uint32_t at = 0; at < span; at += step) {
        const auto piece = std::span<std::uint8_t>(unit).first(step);
        for (auto& b : piece) b = 0xFF;  // beyond what the inactive area holds (a larger running unit)
        const std::uint32_t available = at < copied ? copied - at : 0;
        const auto read = piece.first(available < step ? available : step);
        if (!read.empty()) {
            if (const auto s = inactive.read(at, read); s != hal::FlashStatus::Ok) return s;
        }
        if (const auto s = running.start_program(at, piece); s != hal::FlashStatus::Ok) return s;
        if (const auto s = finish_operation(running, idle, config.max_polls_per_op); s != hal::FlashStatus::Ok)
            return s;
    }
    return hal::FlashStatus::Ok;
}

// The installed mark only spares the next reset a comparison: if its unit is not blank
// (a mark cut short by a power loss) or programming it fails, the image runs all the same.
void mark_installed(hal::ImageFlash& inactive, const codec::ImageHeader& image, const BootConfig& config,
                    FlashIdle& idle) {
    const SlotLayout layout = layout_of(inactive);
    const std::uint32_t at = layout.mark_offset(SlotMark::Installed);
    bool blank = false;
    if (inactive.blank_check(at, layout.unit, blank) != hal::FlashStatus::Ok || !blank) return;
    std::array<std::uint8_t, kMaxImageUnit> mark{};
    const auto unit = std::span<std::uint8_t>(mark).first(layout.unit);
    make_mark(SlotMark::Installed, header_crc(image), unit);
    if (inactive.start_program(at, unit) != hal::FlashStatus::Ok) return;
    (void)finish_operation(inactive, idle, config.max_polls_per_op);
}

}  // namespace

const char* to_string(BootAction action) {
    switch (action) {
        case BootAction::Run: return "run";
        case BootAction::Installed: return "installed";
        case BootAction::NoImage: return "no-image";
        case BootAction::FlashError: return "flash-error";
    }
    return "?";
}

BootResult run_bootloader(hal::ImageFlash& running, hal::ImageFlash& inactive, const BootConfig& config,
                          FlashIdle& idle) {
    BootResult result;
    const auto failed = [&](hal::FlashStatus s) {
        result.action = BootAction::FlashError;
        result.flash = s;
        return result;
    };
    if (!layout_of(running).valid() || !layout_of(inactive).valid()) return failed(hal::FlashStatus::OutOfRange);

    Area staged;
    if (const auto s = examine(inactive, config.board, staged); s != hal::FlashStatus::Ok) return failed(s);
    bool committed = false;
    bool installed = false;
    if (staged.intact) {
        if (const auto s = read_mark(inactive, SlotMark::Commit, staged.image.header, committed);
            s != hal::FlashStatus::Ok)
            return failed(s);
        if (const auto s = read_mark(inactive, SlotMark::Installed, staged.image.header, installed);
            s != hal::FlashStatus::Ok)
            return failed(s);
    }
    result.inactive_committed = committed;
    Area current;
    if (const auto s = examine(running, config.board, current); s != hal::FlashStatus::Ok) return failed(s);

    const codec::ImageHeader& image = staged.image.header;
    const bool fits = layout_of(running).image_span(image.payload_bytes) <= layout_of(running).size_bytes;
    const bool there = current.intact && current.image.header == image;
    if (committed && fits && (!installed || !there)) {
        if (!there) {
            if (const auto s = copy_image(running, inactive, image, config, idle); s != hal::FlashStatus::Ok)
                return failed(s);
            if (const auto s = examine(running, config.board, current); s != hal::FlashStatus::Ok) return failed(s);
            if (!current.intact || !(current.image.header == image)) return failed(hal::FlashStatus::ProgramFailed);
        }
        if (!installed) mark_installed(inactive, image, config, idle);
        result.action = BootAction::Installed;
        result.image = image;
        return result;
    }
    if (current.intact) {
        result.action = BootAction::Run;
        result.image = current.image.header;
        return result;
    }
    result.action = BootAction::NoImage;
    return result;
}

}  // namespace rd::fw
