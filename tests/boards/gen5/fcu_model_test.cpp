// The FCU model itself: it must refuse what the chip refuses, or the driver tests prove
// nothing. Raw bus accesses here, the driver only to reach a state quickly.
#include <array>
#include <cstdint>

#include "fcu_test_support.hpp"

using rd::gen5::test::FcuModel;
using rd::gen5::test::Flash;
using rd::gen5::test::kBlock0;
using rd::gen5::test::kBlock1;
using rd::gen5::test::kTestConfig;
using rd::gen5::test::poll_to_end;
using rd::hal::FlashStatus;
namespace fcu = rd::gen5::fcu;

namespace {

void enter_pe(FcuModel& m) {
    m.write16(fcu::kFentryr, 0xAA00);
    (void)m.read16(fcu::kFentryr);
    m.write16(fcu::kFentryr, 0xAA80);
    (void)m.read16(fcu::kFentryr);
    m.write8(fcu::kFwepror, 0x01);
}

void erase_block0(FcuModel& m) {
    m.write8(kBlock0, 0x20);
    m.write8(kBlock0, 0xD0);
}

}  // namespace

TEST_GROUP(FcuModel) {
    FcuModel model;
    Flash flash{model, kTestConfig};
};

TEST(FcuModel, ACommandBeforeTheFirmwareCopyIsAnFcuError) {
    enter_pe(model);
    model.write8(kBlock0, 0x50);
    CHECK(model.fcu_error());
    LONGS_EQUAL(fcu::kFstatr1Fcuerr, model.read8(fcu::kFstatr1));
    LONGS_EQUAL(1, model.violations());
}

TEST(FcuModel, ACommandInReadModeIsAnAccessErrorAndLocks) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    erase_block0(model);
    CHECK(model.command_locked());
    CHECK_FALSE(model.busy());
    LONGS_EQUAL(fcu::kFastatDflae | fcu::kFastatCmdlk, model.read8(fcu::kFastat));
    CHECK(model.violations() >= 1);
}

TEST(FcuModel, AWrongSequenceLocksUntilStatusClear) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    enter_pe(model);
    model.write8(kBlock0, 0x20);
    model.write8(kBlock0, 0x99);
    CHECK(model.command_locked());
    LONGS_EQUAL(fcu::kFstatr0Frdy | fcu::kFstatr0Ilglerr, model.fstatr0());
    erase_block0(model);  // ignored while locked
    CHECK_FALSE(model.busy());
    model.write8(kBlock0, 0x50);
    CHECK_FALSE(model.command_locked());
    LONGS_EQUAL(fcu::kFstatr0Frdy, model.fstatr0());
    erase_block0(model);
    CHECK(model.busy());
}

TEST(FcuModel, StatusClearNeedsTheAccessErrorFlagsClearedFirst) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    model.revoke_read_enable(0x0001);
    std::array<std::uint8_t, 4> out{};
    model.read_bytes(kBlock0, out);
    CHECK(model.command_locked());
    enter_pe(model);
    model.write8(kBlock0, 0x50);
    CHECK(model.command_locked());
    model.write8(fcu::kFastat, 0x10);
    model.write8(kBlock0, 0x50);
    CHECK_FALSE(model.command_locked());
}

TEST(FcuModel, BusyLastsTheGivenNumberOfFstatr0ReadsAndRefusesCommands) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    enter_pe(model);
    erase_block0(model);
    for (std::uint32_t i = 0; i < model.timing.erase_reads; ++i) LONGS_EQUAL(0x00, model.read8(fcu::kFstatr0));
    model.write8(kBlock1, 0x50);  // a command while busy
    LONGS_EQUAL(fcu::kFstatr0Frdy | fcu::kFstatr0Ilglerr, model.read8(fcu::kFstatr0));
}

TEST(FcuModel, EraseOrProgramBeforeTheClockNotificationIsIllegal) {
    model.write16(fcu::kFcurame, 0xC401);
    for (std::uint32_t at = 0; at < fcu::kFcuRamBytes; at += 2) {
        model.write16(fcu::kFcuRamBase + at, model.read16(fcu::kFirmwareBase + at));
    }
    CHECK(model.fcu_ram_holds_firmware());
    model.write16(fcu::kDflwe0, 0x1E01);
    enter_pe(model);
    erase_block0(model);
    CHECK(model.command_locked());
    CHECK_FALSE(model.busy());
}

TEST(FcuModel, ErasedCellsReadDifferentlyEachTime) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    std::array<std::uint8_t, 16> a{};
    std::array<std::uint8_t, 16> b{};
    model.read_bytes(kBlock0, a);
    model.read_bytes(kBlock0, b);
    CHECK(a != b);
    CHECK(model.is_erased(0, 16));
}

TEST(FcuModel, FentryrMustBeClearedBeforeEnteringPeModeAndNeedsItsKey) {
    model.write16(fcu::kFentryr, 0xAA80);
    (void)model.read16(fcu::kFentryr);
    model.write16(fcu::kFentryr, 0xAA01);  // ROM P/E, never from data flash P/E
    model.write16(fcu::kFentryr, 0x5500);  // no key
    LONGS_EQUAL(0x0080, model.read16(fcu::kFentryr));
    LONGS_EQUAL(2, model.violations());
}

TEST(FcuModel, AResetHeldTooShortIsCaught) {
    model.write16(fcu::kFresetr, 0xCC01);
    model.delay_us(10);
    model.write16(fcu::kFresetr, 0xCC00);
    LONGS_EQUAL(1, model.violations());
}

TEST(FcuModel, ProgrammingWritesExactlyOneUnit) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    const std::array<std::uint8_t, 8> data{1, 2, 3, 4, 5, 6, 7, 8};
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.start_program(16, data));
    CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(flash));
    CHECK(model.is_erased(0, 16));
    CHECK(model.is_programmed(16, 8));
    CHECK(model.is_erased(24, 2048 - 24));
}
