#include "sim_param_flash.hpp"

namespace rd::sim {

hal::FlashStatus SimParamFlash::read(std::uint32_t offset, std::span<std::uint8_t> out) {
    if (busy_polls_ > 0) return hal::FlashStatus::Busy;
    if (!in_range(offset, static_cast<std::uint32_t>(out.size()))) return hal::FlashStatus::OutOfRange;
    for (std::uint32_t i = 0; i < out.size(); ++i) {
        const std::uint32_t cell = offset + i;
        noise_ = noise_ * 1664525u + 1013904223u;
        out[i] = programmed_[cell / kGeometry.program_unit] ? cells_[cell] : static_cast<std::uint8_t>(noise_ >> 24);
    }
    return hal::FlashStatus::Ok;
}

hal::FlashStatus SimParamFlash::blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) {
    if (busy_polls_ > 0) return hal::FlashStatus::Busy;
    if (!in_range(offset, length)) return hal::FlashStatus::OutOfRange;
    blank = true;
    for (std::uint32_t cell = offset; cell < offset + length; ++cell)
        blank = blank && !programmed_[cell / kGeometry.program_unit];
    return hal::FlashStatus::Ok;
}

hal::FlashStatus SimParamFlash::start_erase(std::uint8_t sector) {
    if (busy_polls_ > 0) return hal::FlashStatus::Busy;
    if (sector >= kGeometry.sector_count) return hal::FlashStatus::OutOfRange;
    const std::uint32_t units = kGeometry.sector_bytes / kGeometry.program_unit;
    for (std::uint32_t u = sector * units; u < (sector + 1u) * units; ++u) programmed_[u] = false;
    ++erases;
    busy_polls_ = kErasePolls;
    result_ = hal::FlashStatus::Ok;
    return hal::FlashStatus::Ok;
}

hal::FlashStatus SimParamFlash::start_program(std::uint32_t offset, std::span<const std::uint8_t> data) {
    if (busy_polls_ > 0) return hal::FlashStatus::Busy;
    if (data.size() != kGeometry.program_unit || offset % kGeometry.program_unit != 0)
        return hal::FlashStatus::Misaligned;
    if (!in_range(offset, kGeometry.program_unit)) return hal::FlashStatus::OutOfRange;
    const std::uint32_t unit = offset / kGeometry.program_unit;
    result_ = programmed_[unit] ? hal::FlashStatus::ProgramFailed : hal::FlashStatus::Ok;
    if (!programmed_[unit]) {
        for (std::uint32_t i = 0; i < kGeometry.program_unit; ++i) cells_[offset + i] = data[i];
        programmed_[unit] = true;
    }
    ++programs;
    busy_polls_ = kProgramPolls;
    return hal::FlashStatus::Ok;
}

hal::FlashStatus SimParamFlash::poll() {
    if (busy_polls_ == 0) return hal::FlashStatus::Ok;
    if (--busy_polls_ > 0) return hal::FlashStatus::Busy;
    return result_;
}

}  // namespace rd::sim
