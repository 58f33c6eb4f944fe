#pragma once
// Helpers of the FCU driver tests: bus traces as text (so a failing test shows the
// accesses it expected and those it got), and the checks every driver test ends with.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fcu_data_flash.hpp"
#include "fcu_model.hpp"

// After the standard headers (CppUTest may redefine new).
#include <CppUTest/TestHarness.h>

namespace rd::gen5::test {

using Flash = FcuDataFlash<FcuModel>;
static_assert(FcuBus<FcuModel>);

inline constexpr FcuDataFlashConfig kTestConfig{};  // blocks 0 and 1, 50 MHz
inline constexpr std::uint32_t kBlock0 = fcu::kDataFlashBase;
inline constexpr std::uint32_t kBlock1 = fcu::kDataFlashBase + fcu::kBlockBytes;

struct Step {
    AccessKind kind;
    std::uint32_t address;
    std::uint32_t value;
};

inline std::string describe(const std::vector<Step>& steps) {
    static const char* const kNames[] = {"R8", "R16", "W8", "W16", "RB", "DELAY"};
    std::string text;
    for (const auto& s : steps) {
        char line[48];
        std::snprintf(line, sizeof line, "%s %08X %X\n", kNames[static_cast<int>(s.kind)],
                      static_cast<unsigned>(s.address), static_cast<unsigned>(s.value));
        text += line;
    }
    return text;
}

// The accesses logged since `from`; with writes_only, only writes and delays.
inline std::vector<Step> trace(const FcuModel& model, std::size_t from = 0, bool writes_only = false) {
    std::vector<Step> steps;
    const auto& log = model.log();
    for (std::size_t i = from; i < log.size(); ++i) {
        const auto& a = log[i];
        const bool read =
            a.kind == AccessKind::Read8 || a.kind == AccessKind::Read16 || a.kind == AccessKind::ReadBytes;
        if (writes_only && read) continue;
        steps.push_back({a.kind, a.address, a.value});
    }
    return steps;
}

inline bool in_data_flash(std::uint32_t address) {
    return address >= fcu::kDataFlashBase && address - fcu::kDataFlashBase < fcu::kDataFlashBytes;
}

// The writes to data flash addresses: the FCU commands.
inline std::vector<Step> commands(const FcuModel& model, std::size_t from = 0) {
    std::vector<Step> steps;
    for (const auto& s : trace(model, from, true)) {
        if (s.kind != AccessKind::Delay && in_data_flash(s.address)) steps.push_back(s);
    }
    return steps;
}

// No access the driver must never make: the model's violations, and, from its log, no
// command outside data flash P/E mode and no data flash read inside it.
inline void check_bus_contract(const FcuModel& model) {
    STRCMP_EQUAL("", model.violation_report().c_str());
    for (const auto& a : model.log()) {
        if (!in_data_flash(a.address)) continue;
        const bool write = a.kind == AccessKind::Write8 || a.kind == AccessKind::Write16;
        if (write) {
            LONGS_EQUAL(fcu::kFentryrFentryd, a.fentryr);
        } else {
            LONGS_EQUAL(fcu::kFentryrReadMode, a.fentryr);
        }
    }
}

// Polls until the operation ends; the number of Busy answers in busy_polls.
inline hal::FlashStatus poll_to_end(Flash& flash, unsigned& busy_polls) {
    busy_polls = 0;
    for (unsigned i = 0; i < 10000; ++i) {
        const auto status = flash.poll();
        if (status != hal::FlashStatus::Busy) return status;
        ++busy_polls;
    }
    return hal::FlashStatus::Busy;
}

inline hal::FlashStatus poll_to_end(Flash& flash) {
    unsigned busy_polls = 0;
    return poll_to_end(flash, busy_polls);
}

}  // namespace rd::gen5::test

#define CHECK_FLASH_STATUS(expected, actual) STRCMP_EQUAL(rd::hal::to_string(expected), rd::hal::to_string(actual))
