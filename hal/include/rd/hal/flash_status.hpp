#pragma once
// What a flash operation reports: the parameter flash (param_flash.hpp) and the code
// flash's image areas (image_flash.hpp) answer alike.
#include <cstdint>

namespace rd::hal {

enum class FlashStatus : std::uint8_t {
    Ok = 0,
    Busy,         // an operation is running (poll), or was running when another was asked
    OutOfRange,   // offset/length/sector outside the geometry
    Misaligned,   // program offset or size not one aligned program unit
    EraseFailed,  // the device reported an erase error
    ProgramFailed,
    DeviceError,  // the flash controller refused the command sequence or is unpowered
};

[[nodiscard]] constexpr const char* to_string(FlashStatus status) {
    switch (status) {
        case FlashStatus::Ok: return "ok";
        case FlashStatus::Busy: return "busy";
        case FlashStatus::OutOfRange: return "out-of-range";
        case FlashStatus::Misaligned: return "misaligned";
        case FlashStatus::EraseFailed: return "erase-failed";
        case FlashStatus::ProgramFailed: return "program-failed";
        case FlashStatus::DeviceError: return "device-error";
    }
    return "?";
}

}  // namespace rd::hal
