// The gen5 ROM driver (fcu_rom_flash.hpp) against the FCU's ROM P/E model: what it
// writes, that it never reads the ROM in P/E mode and feeds the watchdog while waiting,
// that it keeps to its area (the bootloader's blocks out of reach), its errors; and the
// bootloader installing an update through it.
#include <array>
#include <vector>

#include "boot/boot_loader.hpp"
#include "fcu_rom_flash.hpp"
#include "fcu_rom_model.hpp"
#include "rd/codec/crc32.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::gen5::FcuRomFlash;
using rd::gen5::RomArea;
using rd::gen5::test::FcuRomModel;
using rd::hal::FlashStatus;

namespace {

static_assert(rd::gen5::FcuRomBus<FcuRomModel>);
constexpr RomArea kRunning{RD_GEN5_RUN_AREA_ORIGIN, {8192, 8192, 8192, 8192, 8192, 8192, 65536}};
constexpr RomArea kUpdate{RD_GEN5_UPDATE_AREA_ORIGIN, {131072}};

std::array<std::uint8_t, 256> unit_of(std::uint8_t seed) {
    std::array<std::uint8_t, 256> u{};
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<std::uint8_t>(seed + i * 7);
    return u;
}

}  // namespace

TEST_GROUP(FcuRom) {
    FcuRomModel rom;
    FcuRomFlash<FcuRomModel> update{rom, kUpdate};
    FcuRomFlash<FcuRomModel> running{rom, kRunning};

    void no_violations() {
        CHECK_TEXT(rom.violations().empty(), rom.violations().empty() ? "" : rom.violations()[0].c_str());
    }
};

TEST(FcuRom, EraseAndProgramInRomPeModeThenBackToReadMode) {
    CHECK(update.start_erase(0) == FlashStatus::Ok);
    CHECK(update.poll() == FlashStatus::Ok);
    const auto u = unit_of(3);
    CHECK(update.start_program(256, u) == FlashStatus::Ok);
    CHECK(update.poll() == FlashStatus::Ok);
    std::array<std::uint8_t, 256> back{};
    CHECK(update.read(256, back) == FlashStatus::Ok);
    CHECK(back == u);
    LONGS_EQUAL(u[5], rom.cell(RD_GEN5_UPDATE_AREA_ORIGIN + 256 + 5));
    LONGS_EQUAL(rd::gen5::fcu::kFentryrReadMode, rom.fentryr());
    LONGS_EQUAL(rd::gen5::fcu::kFweprorDisable, rom.fwepror());
    CHECK(rom.keep_alives() >= rom.erase_reads - 1);  // the watchdog fed while the erase ran
    bool blank = false;
    CHECK(update.blank_check(512, 1024, blank) == FlashStatus::Ok && blank);
    CHECK(update.blank_check(256, 256, blank) == FlashStatus::Ok && !blank);
    no_violations();
}

TEST(FcuRom, TheAreaIsAllItReaches) {
    const auto before = rom.writes();
    CHECK(update.start_erase(131072) == FlashStatus::OutOfRange);  // past the area's end
    CHECK(running.start_erase(4096) == FlashStatus::Misaligned);   // not a block's start
    CHECK(update.start_program(131072 - 255, unit_of(1)) == FlashStatus::OutOfRange);
    CHECK(update.start_program(100, unit_of(1)) == FlashStatus::Misaligned);
    std::array<std::uint8_t, 8> out{};
    CHECK(running.read(RD_GEN5_RUN_AREA_LENGTH - 4, out) == FlashStatus::OutOfRange);
    LONGS_EQUAL(before, rom.writes());  // refused before the FCU saw anything
    // The bootloader's blocks lie before both areas: no offset of either reaches them.
    CHECK(kRunning.origin >= RD_GEN5_BOOT_ORIGIN + RD_GEN5_BOOT_LENGTH);
    LONGS_EQUAL(0, running.block_at(0).offset);
    LONGS_EQUAL(8192, running.block_at(0).bytes);
    LONGS_EQUAL(65536, running.block_at(RD_GEN5_RUN_AREA_LENGTH - 1).bytes);
    LONGS_EQUAL(0, running.block_at(RD_GEN5_RUN_AREA_LENGTH).bytes);
    no_violations();
}

TEST(FcuRom, FailuresAreReported) {
    rom.fail_next_erase();
    CHECK(update.start_erase(0) == FlashStatus::Ok);
    CHECK(update.poll() == FlashStatus::EraseFailed);
    CHECK(update.start_erase(0) == FlashStatus::Ok);  // the status was cleared: the next one works
    CHECK(update.poll() == FlashStatus::Ok);
    CHECK(update.start_program(0, unit_of(2)) == FlashStatus::Ok && update.poll() == FlashStatus::Ok);
    CHECK(update.start_program(0, unit_of(2)) == FlashStatus::Ok);
    CHECK(update.poll() == FlashStatus::ProgramFailed);  // not erased
    rom.stick_frdy();
    FcuRomFlash<FcuRomModel> quick{rom, {RD_GEN5_UPDATE_AREA_ORIGIN, {131072}, 500}};
    CHECK(quick.start_erase(0) == FlashStatus::Ok);
    CHECK(quick.poll() == FlashStatus::DeviceError);
    LONGS_EQUAL(rd::gen5::fcu::kFentryrReadMode, rom.fentryr());  // reset and back in read mode
    no_violations();
}

TEST(FcuRom, WaitsWhileTheDataFlashIsInPeMode) {
    rom.enter_data_flash_pe();
    const auto before = rom.writes();
    CHECK(update.start_erase(0) == FlashStatus::Busy);
    std::array<std::uint8_t, 4> out{};
    CHECK(update.read(0, out) == FlashStatus::Busy);
    LONGS_EQUAL(before, rom.writes());
    no_violations();
}

TEST(FcuRom, TheBootloaderInstallsAnUpdateThroughIt) {
    std::vector<std::uint8_t> payload(20000);
    for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 13 + 1);
    const rd::codec::ImageHeader h{static_cast<std::uint8_t>(rd::codec::BoardId::Gen5), 0x010200,
                                   static_cast<std::uint32_t>(payload.size()), rd::codec::crc32(payload), 0};
    std::vector<std::uint8_t> bytes(rd::codec::kImageHeaderBytes);
    CHECK(rd::codec::encode_image_header(h, bytes));
    bytes.insert(bytes.end(), payload.begin(), payload.end());
    bytes.resize((bytes.size() + 255) / 256 * 256, 0xFF);
    CHECK(update.start_erase(0) == FlashStatus::Ok && update.poll() == FlashStatus::Ok);
    for (std::size_t at = 0; at < bytes.size(); at += 256) {
        CHECK(update.start_program(static_cast<std::uint32_t>(at), std::span(bytes).subspan(at, 256)) ==
              FlashStatus::Ok);
        CHECK(update.poll() == FlashStatus::Ok);
    }
    std::array<std::uint8_t, 256> mark{};
    rd::fw::make_mark(rd::fw::SlotMark::Commit, rd::fw::header_crc(h), mark);
    CHECK(update.start_program(131072 - 512, mark) == FlashStatus::Ok && update.poll() == FlashStatus::Ok);
    struct Idle final : rd::fw::FlashIdle {
        void wait() override {}
    } idle;
    const auto r = rd::fw::run_bootloader(running, update, {static_cast<std::uint8_t>(rd::codec::BoardId::Gen5)}, idle);
    CHECK(r.action == rd::fw::BootAction::Installed);
    CHECK(r.image == h);
    LONGS_EQUAL(payload[0], rom.cell(RD_GEN5_FLASH_ORIGIN));  // the application starts after its header
    LONGS_EQUAL(3, rom.erases() - 1);                         // the running area's three 8 KiB blocks under 20 KiB
    no_violations();
}
