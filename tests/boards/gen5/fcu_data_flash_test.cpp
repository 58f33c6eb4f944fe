// FcuDataFlash against the FCU model: the exact command bytes and addresses, the
// asynchronous erase/program cycle, blank check, the error bits' mapping, abort.
#include <array>
#include <cstdint>
#include <vector>

#include "fcu_test_support.hpp"

using rd::gen5::FcuDataFlashConfig;
using rd::gen5::test::AccessKind;
using rd::gen5::test::check_bus_contract;
using rd::gen5::test::commands;
using rd::gen5::test::describe;
using rd::gen5::test::FcuModel;
using rd::gen5::test::Flash;
using rd::gen5::test::kBlock0;
using rd::gen5::test::kBlock1;
using rd::gen5::test::kTestConfig;
using rd::gen5::test::poll_to_end;
using rd::gen5::test::Step;
using rd::gen5::test::trace;
using rd::hal::FlashStatus;
namespace fcu = rd::gen5::fcu;

namespace {

constexpr auto R8 = AccessKind::Read8;
constexpr auto R16 = AccessKind::Read16;
constexpr auto W8 = AccessKind::Write8;
constexpr auto W16 = AccessKind::Write16;
constexpr auto DELAY = AccessKind::Delay;

constexpr std::array<std::uint8_t, 8> kUnitA{0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08};
constexpr std::array<std::uint8_t, 8> kUnitB{0xA5, 0x5A, 0x00, 0xFF, 0x12, 0x34, 0x56, 0x78};

// P/E entry (FENTRYR cleared, FENTRYD set, FWEPROR enabled, status clear), as writes.
const std::vector<Step> kEnterPe{
    {W16, fcu::kFentryr, 0xAA00}, {W16, fcu::kFentryr, 0xAA80}, {W8, fcu::kFwepror, 0x01}, {W8, kBlock0, 0x50}};
// After a command: status clear, back to read mode, P/E refused.
const std::vector<Step> kFinish{{W8, kBlock0, 0x50}, {W16, fcu::kFentryr, 0xAA00}, {W8, fcu::kFwepror, 0x02}};

std::vector<Step> join(std::vector<Step> a, const std::vector<Step>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// A fixture with an initialised driver over a model whose log starts after init().
struct Ready {
    FcuModel model;
    Flash flash{model, kTestConfig};

    void start() {
        CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
        model.clear_log();
    }
    void erase(std::uint8_t sector) {
        CHECK_FLASH_STATUS(FlashStatus::Ok, flash.start_erase(sector));
        CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(flash));
    }
    void program(std::uint32_t offset, std::span<const std::uint8_t> data) {
        CHECK_FLASH_STATUS(FlashStatus::Ok, flash.start_program(offset, data));
        CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(flash));
    }
    bool blank(std::uint32_t offset, std::uint32_t length) {
        bool is_blank = false;
        CHECK_FLASH_STATUS(FlashStatus::Ok, flash.blank_check(offset, length, is_blank));
        return is_blank;
    }
};

}  // namespace

// --- init ------------------------------------------------------------------------------

TEST_GROUP(FcuInit) {
    FcuModel model;
    void teardown() override { check_bus_contract(model); }
};

TEST(FcuInit, CopiesFirmwareEnablesTheParameterBlocksAndNotifiesTheClock) {
    Flash flash(model, kTestConfig);
    CHECK_FALSE(model.fcu_ram_holds_firmware());
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    CHECK(flash.ready());
    CHECK(model.fcu_ram_holds_firmware());
    CHECK(model.clock_notified());
    LONGS_EQUAL(50, model.notified_clock_MHz());
    LONGS_EQUAL(0x0003, model.read_enabled_blocks());  // blocks 0 and 1, nothing else
    LONGS_EQUAL(0x0003, model.pe_enabled_blocks());
    LONGS_EQUAL(0x0000, model.fentryr());  // back in read mode
    LONGS_EQUAL(fcu::kFweprorDisable, model.fwepror());
    const std::vector<Step> notify{{W8, kBlock0, 0x50},    {W8, kBlock0, 0xE9},    {W8, kBlock0, 0x03},
                                   {W16, kBlock0, 0x0F0F}, {W16, kBlock0, 0x0F0F}, {W16, kBlock0, 0x0F0F},
                                   {W8, kBlock0, 0xD0},    {W8, kBlock0, 0x50}};
    STRCMP_EQUAL(describe(notify).c_str(), describe(commands(model)).c_str());
}

TEST(FcuInit, FcuRamIsOpenedOnlyAroundTheCopyAndPckarIsSetBeforeTheNotification) {
    Flash flash(model, kTestConfig);
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    std::vector<Step> keyed;
    for (const auto& s : trace(model, 0, true)) {
        if (s.address == fcu::kFcurame || s.address == fcu::kPckar || s.address == fcu::kDflre0 ||
            s.address == fcu::kDflre1 || s.address == fcu::kDflwe0 || s.address == fcu::kDflwe1 ||
            (s.address == kBlock0 && s.value == 0xE9)) {
            keyed.push_back(s);
        }
    }
    const std::vector<Step> expected{{W16, fcu::kFcurame, 0xC401}, {W16, fcu::kFcurame, 0xC400},
                                     {W16, fcu::kDflre0, 0x2D03},  {W16, fcu::kDflre1, 0xD200},
                                     {W16, fcu::kDflwe0, 0x1E03},  {W16, fcu::kDflwe1, 0xE100},
                                     {W16, fcu::kPckar, 50},       {W8, kBlock0, 0xE9}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(keyed).c_str());
}

TEST(FcuInit, OtherBlocksAndTheSecondEnableRegister) {
    Flash flash(model, FcuDataFlashConfig{.first_block = 7, .block_count = 3});
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
    LONGS_EQUAL(0x0380, model.read_enabled_blocks());
    LONGS_EQUAL(0x0380, model.pe_enabled_blocks());
    model.clear_log();
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.start_erase(2));
    const std::uint32_t block9 = fcu::kDataFlashBase + 9 * fcu::kBlockBytes;
    const std::uint32_t block7 = fcu::kDataFlashBase + 7 * fcu::kBlockBytes;
    const std::vector<Step> expected{{W8, block7, 0x50}, {W8, block9, 0x20}, {W8, block9, 0xD0}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(commands(model)).c_str());
    CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(flash));
}

TEST(FcuInit, GeometryIsOneSectorPerDataFlashBlock) {
    Flash flash(model, kTestConfig);
    const auto g = flash.geometry();
    LONGS_EQUAL(2048, g.sector_bytes);
    LONGS_EQUAL(2, g.sector_count);
    LONGS_EQUAL(8, g.program_unit);
}

TEST(FcuInit, InvalidConfigurationHasNoSectorsAndNeverTouchesTheBus) {
    Flash flash(model, FcuDataFlashConfig{.first_block = 15, .block_count = 2});
    LONGS_EQUAL(0, flash.geometry().sector_count);
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.init());
    Flash none(model, FcuDataFlashConfig{.first_block = 0, .block_count = 0});
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, none.init());
    LONGS_EQUAL(0, model.log().size());
}

TEST(FcuInit, EverythingIsRefusedBeforeInit) {
    Flash flash(model, kTestConfig);
    std::array<std::uint8_t, 8> buffer{};
    bool blank = false;
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.start_erase(0));
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.start_program(0, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.read(0, buffer));
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.blank_check(0, 8, blank));
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.poll());
    LONGS_EQUAL(0, model.log().size());
}

TEST(FcuInit, FentryrIsReadBackUntilItSettles) {
    model.timing.fentryr_settle_accesses = 3;
    Flash flash(model, kTestConfig);
    CHECK_FLASH_STATUS(FlashStatus::Ok, flash.init());
}

TEST(FcuInit, AnFentryrThatNeverSettlesFailsInit) {
    model.timing.fentryr_settle_accesses = 50;
    Flash flash(model, kTestConfig);
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.init());
    CHECK_FALSE(flash.ready());
}

TEST(FcuInit, AnFcuThatNeverAnswersTimesOutResetsAndStaysRefused) {
    model.stick_frdy();
    Flash flash(model, kTestConfig);
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.init());
    CHECK_FALSE(flash.ready());
    LONGS_EQUAL(1, model.resets());
    CHECK(model.time_us() >= kTestConfig.ready_timeout_us);
    CHECK_FALSE(model.busy());
    LONGS_EQUAL(0x0000, model.fentryr());
    const auto before = model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, flash.start_erase(0));
    LONGS_EQUAL(before, model.log().size());
}

// --- erase and program ----------------------------------------------------------------

TEST_GROUP(FcuErase) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuErase, EraseIsTheBlockCommandAtTheBlockAddressThenPollEndsIt) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(1));
    const auto started = join(kEnterPe, {{W8, kBlock1, 0x20}, {W8, kBlock1, 0xD0}});
    STRCMP_EQUAL(describe(started).c_str(), describe(trace(r.model, 0, true)).c_str());
    CHECK(r.model.busy());

    for (std::uint32_t i = 0; i < r.model.timing.erase_reads; ++i) {
        const auto before = r.model.log().size();
        CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.poll());
        const std::vector<Step> one_read{{R8, fcu::kFstatr0, 0x00}};  // FRDY = 0
        STRCMP_EQUAL(describe(one_read).c_str(), describe(trace(r.model, before)).c_str());
    }
    const auto before = r.model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.poll());
    const std::vector<Step> finished{{R8, fcu::kFstatr0, 0x80},    {R8, fcu::kFstatr1, 0x00},
                                     {W8, kBlock0, 0x50},          {W16, fcu::kFentryr, 0xAA00},
                                     {R16, fcu::kFentryr, 0x0000}, {W8, fcu::kFwepror, 0x02}};
    STRCMP_EQUAL(describe(finished).c_str(), describe(trace(r.model, before)).c_str());

    // Idle: Ok without a bus access.
    const auto idle = r.model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.poll());
    LONGS_EQUAL(idle, r.model.log().size());
}

TEST(FcuErase, EraseBlanksItsBlockOnly) {
    r.program(0, kUnitA);
    r.program(2048, kUnitB);
    r.erase(0);
    CHECK(r.model.is_erased(0, 2048));
    CHECK(r.model.is_programmed(2048, 8));
    CHECK(r.blank(0, 2048));
    CHECK_FALSE(r.blank(2048, 2048));
}

TEST_GROUP(FcuProgram) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuProgram, ProgramIsE8FourBigEndianWordsD0AtTheUnit) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(2048 + 16, kUnitA));
    const std::uint32_t unit = kBlock1 + 16;
    const auto started = join(kEnterPe, {{W8, unit, 0xE8},
                                         {W8, unit, 0x04},
                                         {W16, unit, 0x0102},
                                         {W16, unit, 0x0304},
                                         {W16, unit, 0x0506},
                                         {W16, unit, 0x0708},
                                         {W8, unit, 0xD0}});
    STRCMP_EQUAL(describe(started).c_str(), describe(trace(r.model, 0, true)).c_str());
    unsigned busy_polls = 0;
    const auto before = r.model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(r.flash, busy_polls));
    LONGS_EQUAL(r.model.timing.program_reads, busy_polls);
    STRCMP_EQUAL(describe(kFinish).c_str(), describe(trace(r.model, before, true)).c_str());
    CHECK(r.model.is_programmed(2048 + 16, 8));
    for (std::uint32_t i = 0; i < kUnitA.size(); ++i) LONGS_EQUAL(kUnitA[i], r.model.stored(2048 + 16 + i));
}

TEST(FcuProgram, EraseProgramReadBackRoundTrip) {
    r.erase(0);
    r.erase(1);
    r.program(0, kUnitA);
    r.program(8, kUnitB);
    r.program(2040, kUnitB);  // the last unit of sector 0
    r.program(4088, kUnitA);  // the last unit of the storage
    std::array<std::uint8_t, 16> first{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(0, first));
    for (std::size_t i = 0; i < 8; ++i) {
        LONGS_EQUAL(kUnitA[i], first[i]);
        LONGS_EQUAL(kUnitB[i], first[8 + i]);
    }
    std::array<std::uint8_t, 8> last{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(4088, last));
    for (std::size_t i = 0; i < 8; ++i) LONGS_EQUAL(kUnitA[i], last[i]);
    std::array<std::uint8_t, 8> edge{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(2040, edge));
    for (std::size_t i = 0; i < 8; ++i) LONGS_EQUAL(kUnitB[i], edge[i]);
    CHECK(r.blank(16, 2040 - 16));
    CHECK_FALSE(r.blank(0, 16));
}

TEST(FcuProgram, ProgrammingOverDataIsRefusedWithProgramFailed) {
    r.program(24, kUnitA);
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(24, kUnitB));
    CHECK_FLASH_STATUS(FlashStatus::ProgramFailed, poll_to_end(r.flash));
    CHECK_FALSE(r.model.command_locked());
    LONGS_EQUAL(fcu::kFstatr0Frdy, r.model.fstatr0());  // PRGERR cleared by the status clear
    LONGS_EQUAL(0x0000, r.model.fentryr());
    CHECK_FALSE(r.blank(24, 8));
    r.program(32, kUnitB);  // the next unit still programs
    r.erase(0);
    r.program(24, kUnitB);
}

// --- read and blank check -----------------------------------------------------------------

TEST_GROUP(FcuRead) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuRead, ErasedCellsReadAsAnythingSoOnlyBlankCheckTells) {
    r.erase(0);
    std::array<std::uint8_t, 32> first{};
    std::array<std::uint8_t, 32> second{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(64, first));
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(64, second));
    CHECK(first != second);
    CHECK(r.blank(64, 32));
}

TEST(FcuRead, ReadIsOneBlockReadInReadModeAndAnFastatCheck) {
    std::array<std::uint8_t, 24> out{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(2048 + 8, out));
    const std::vector<Step> expected{{AccessKind::ReadBytes, kBlock1 + 8, 24}, {R8, fcu::kFastat, 0}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(trace(r.model)).c_str());
}

TEST(FcuRead, EmptyReadTouchesNothing) {
    std::array<std::uint8_t, 1> none{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(4096, std::span<std::uint8_t>(none).first(0)));
    LONGS_EQUAL(0, r.model.log().size());
}

TEST_GROUP(FcuBlankCheck) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuBlankCheck, AWholeBlockIsOneCheckInRegisterReadMode) {
    CHECK(r.blank(2048, 2048));
    const auto expected = join(join(kEnterPe, {{W8, fcu::kFmodr, 0x10},
                                               {W16, fcu::kDflbccnt, 0x0001},
                                               {W8, kBlock1, 0x71},
                                               {W8, kBlock1, 0xD0},
                                               {DELAY, 0, 1},  // FRDY polled, 1 us apart
                                               {W8, fcu::kFmodr, 0x00}}),
                               kFinish);
    STRCMP_EQUAL(describe(expected).c_str(), describe(trace(r.model, 0, true)).c_str());
}

TEST(FcuBlankCheck, PartOfABlockIsOneEightByteCheckPerUnit) {
    CHECK(r.blank(2032, 24));  // two units at the end of block 0, one at the start of block 1
    std::vector<Step> checks;
    for (const auto& s : trace(r.model, 0, true)) {
        if (s.address == fcu::kDflbccnt || (s.value == 0x71 && s.kind == W8)) checks.push_back(s);
    }
    const std::vector<Step> expected{{W16, fcu::kDflbccnt, 0x07F0}, {W8, kBlock0, 0x71},
                                     {W16, fcu::kDflbccnt, 0x07F8}, {W8, kBlock0, 0x71},
                                     {W16, fcu::kDflbccnt, 0x0000}, {W8, kBlock1, 0x71}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(checks).c_str());
}

TEST(FcuBlankCheck, BlankBeforeAndNotAfterProgramming) {
    CHECK(r.blank(0, 4096));
    r.program(40, kUnitA);
    CHECK(r.blank(0, 40));
    CHECK_FALSE(r.blank(40, 8));
    CHECK_FALSE(r.blank(32, 24));
    CHECK(r.blank(48, 2048 - 48));
    CHECK_FALSE(r.blank(0, 2048));
    CHECK(r.blank(2048, 2048));
    CHECK_FALSE(r.blank(0, 4096));
}

TEST(FcuBlankCheck, StopsAtTheFirstUnitNotBlank) {
    r.program(8, kUnitA);
    r.model.clear_log();
    CHECK_FALSE(r.blank(0, 64));
    std::size_t checks = 0;
    for (const auto& s : commands(r.model)) checks += s.value == 0x71 ? 1 : 0;
    LONGS_EQUAL(2, checks);
}

TEST(FcuBlankCheck, ZeroLengthIsBlankWithoutTouchingTheBus) {
    bool blank = false;
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.blank_check(4096, 0, blank));
    CHECK(blank);
    LONGS_EQUAL(0, r.model.log().size());
}

// --- busy, arguments -------------------------------------------------------------------------

TEST_GROUP(FcuBusy) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuBusy, EverythingButPollIsRefusedWhileAnOperationRuns) {
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(0));
    const auto before = r.model.log().size();
    std::array<std::uint8_t, 8> out{};
    bool blank = false;
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.start_erase(1));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.start_program(2048, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.read(2048, out));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.blank_check(2048, 8, blank));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.init());
    LONGS_EQUAL(before, r.model.log().size());
    unsigned busy_polls = 0;
    CHECK_FLASH_STATUS(FlashStatus::Ok, poll_to_end(r.flash, busy_polls));
    LONGS_EQUAL(r.model.timing.erase_reads, busy_polls);
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(2048, out));
}

TEST(FcuBusy, FinishedButNotYetPolledIsStillBusy) {
    r.model.timing.program_reads = 0;  // done at the first FSTATR0 read
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(0, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.start_program(8, kUnitB));
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.poll());
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(8, kUnitB));
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.poll());
}

TEST_GROUP(FcuArguments) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override {
        LONGS_EQUAL(0, r.model.log().size());  // refused without a bus access
        check_bus_contract(r.model);
    }
};

TEST(FcuArguments, EraseOutsideTheSectors) {
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.start_erase(2));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.start_erase(255));
}

TEST(FcuArguments, ProgramMustBeOneAlignedUnitInside) {
    const std::array<std::uint8_t, 9> nine{};
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.start_program(4, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.start_program(0, std::span(nine).first(7)));
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.start_program(0, nine));
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.start_program(0, std::span(nine).first(0)));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.start_program(4096, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.start_program(4092, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.start_program(0xFFFFFFF8u, kUnitA));
}

TEST(FcuArguments, ReadInside) {
    std::array<std::uint8_t, 8> out{};
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.read(4090, out));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.read(0xFFFFFFFFu, std::span(out).first(2)));
}

TEST(FcuArguments, BlankCheckOnUnits) {
    bool blank = false;
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.blank_check(3, 8, blank));
    CHECK_FLASH_STATUS(FlashStatus::Misaligned, r.flash.blank_check(0, 12, blank));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.blank_check(4096, 8, blank));
    CHECK_FLASH_STATUS(FlashStatus::OutOfRange, r.flash.blank_check(0xFFFFFFF8u, 16, blank));
}

// --- errors and abort -------------------------------------------------------------------------

TEST_GROUP(FcuErrors) {
    Ready r;
    void setup() override { r.start(); }
};

TEST(FcuErrors, AnEraseErrorIsEraseFailed) {
    r.model.fail_next_erase();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(1));
    CHECK_FLASH_STATUS(FlashStatus::EraseFailed, poll_to_end(r.flash));
    CHECK_FALSE(r.blank(2048, 2048));
    r.erase(1);
    CHECK(r.blank(2048, 2048));
    check_bus_contract(r.model);
}

TEST(FcuErrors, AProgramErrorIsProgramFailed) {
    r.model.fail_next_program();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(64, kUnitA));
    CHECK_FLASH_STATUS(FlashStatus::ProgramFailed, poll_to_end(r.flash));
    CHECK_FALSE(r.model.command_locked());
    r.program(72, kUnitA);
    check_bus_contract(r.model);
}

TEST(FcuErrors, AnIllegalCommandIsDeviceErrorAndTheLockIsCleared) {
    r.model.revoke_pe_enable(0x0002);  // block 1: the FCU refuses its erase (DFLWPE, ILGLERR)
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(1));
    const auto before = r.model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, r.flash.poll());
    const std::vector<Step> cleared{{R8, fcu::kFstatr0, 0xC0},    {R8, fcu::kFstatr1, 0x00},
                                    {R8, fcu::kFastat, 0x11},     {W8, fcu::kFastat, 0x10},
                                    {W8, kBlock0, 0x50},          {W16, fcu::kFentryr, 0xAA00},
                                    {R16, fcu::kFentryr, 0x0000}, {W8, fcu::kFwepror, 0x02}};
    STRCMP_EQUAL(describe(cleared).c_str(), describe(trace(r.model, before)).c_str());
    CHECK_FALSE(r.model.command_locked());
    LONGS_EQUAL(1, r.model.violations());  // the refused erase, and nothing else
    r.erase(0);
}

TEST(FcuErrors, AReadOfAProtectedBlockIsDeviceErrorAndTheNextCommandStillWorks) {
    r.model.revoke_read_enable(0x0001);
    std::array<std::uint8_t, 8> out{};
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, r.flash.read(0, out));
    CHECK(r.model.command_locked());
    r.erase(1);  // P/E entry clears FASTAT and the lock first
    LONGS_EQUAL(1, r.model.violations());
}

TEST(FcuErrors, AnFcuInternalErrorIsDeviceErrorAndResetsTheFcu) {
    r.model.fail_next_with_fcu_error();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(0));
    const auto before = r.model.log().size();
    CHECK_FLASH_STATUS(FlashStatus::DeviceError, poll_to_end(r.flash));
    std::vector<Step> reset;
    for (const auto& s : trace(r.model, before, true)) {
        if (s.address == fcu::kFresetr || s.kind == DELAY) reset.push_back(s);
    }
    const std::vector<Step> expected{
        {W16, fcu::kFresetr, 0xCC01}, {DELAY, 0, fcu::kResetHold_us}, {W16, fcu::kFresetr, 0xCC00}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(reset).c_str());
    LONGS_EQUAL(1, r.model.resets());
    CHECK_FALSE(r.model.fcu_error());
    r.erase(0);
    CHECK(r.blank(0, 2048));
    check_bus_contract(r.model);
}

TEST_GROUP(FcuAbort) {
    Ready r;
    void setup() override { r.start(); }
    void teardown() override { check_bus_contract(r.model); }
};

TEST(FcuAbort, AStuckEraseIsResetAndTheFlashRecovers) {
    r.program(2048, kUnitB);
    r.model.stick_frdy();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_erase(0));
    for (int i = 0; i < 200; ++i) CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.poll());
    const auto before = r.model.log().size();
    r.flash.abort();
    const std::vector<Step> expected{{W16, fcu::kFresetr, 0xCC01}, {DELAY, 0, fcu::kResetHold_us},
                                     {W16, fcu::kFresetr, 0xCC00}, {W16, fcu::kFentryr, 0xAA00},
                                     {R16, fcu::kFentryr, 0x0000}, {W8, fcu::kFwepror, 0x02}};
    STRCMP_EQUAL(describe(expected).c_str(), describe(trace(r.model, before)).c_str());
    CHECK_FALSE(r.model.busy());
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.poll());  // idle
    CHECK_FALSE(r.blank(0, 2048));                        // the aborted range is undefined
    CHECK(r.model.is_programmed(2048, 8));                // the other sector is untouched
    r.erase(0);
    CHECK(r.blank(0, 2048));
}

TEST(FcuAbort, AnAbortedProgramLeavesOnlyItsUnitUndefined) {
    r.program(0, kUnitA);
    r.model.stick_frdy();
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.start_program(8, kUnitB));
    CHECK_FLASH_STATUS(FlashStatus::Busy, r.flash.poll());
    r.flash.abort();
    CHECK_FALSE(r.blank(8, 8));
    CHECK(r.blank(16, 2048 - 16));
    std::array<std::uint8_t, 8> out{};
    CHECK_FLASH_STATUS(FlashStatus::Ok, r.flash.read(0, out));
    for (std::size_t i = 0; i < 8; ++i) LONGS_EQUAL(kUnitA[i], out[i]);
}

TEST(FcuAbort, AbortWhileIdleIsHarmless) {
    r.flash.abort();
    r.erase(1);
    r.program(2048, kUnitA);
}
