// The bootloader's decision at reset: what runs, what is installed, and that a power cut
// at any operation of an install never leaves the robot without a bootable image.
#include <CppUTest/TestHarness.h>

#include "boot/boot_loader.hpp"
#include "boot/image_fixture.hpp"

using rd::fw::BootAction;
using rd::hal::doubles::FakeImageFlash;
namespace t = rd::fw::test;

namespace {

// The running area: small blocks then a large one (as gen5's); the inactive one block.
FakeImageFlash running_area() { return FakeImageFlash({2048, 2048, 2048, 8192}, 128, 11); }
FakeImageFlash inactive_area() { return FakeImageFlash({16384}, 128, 13); }

rd::fw::BootResult boot(FakeImageFlash& running, FakeImageFlash& inactive) {
    t::CountingIdle idle;
    return rd::fw::run_bootloader(running, inactive, {t::kSimBoard}, idle);
}

}  // namespace

TEST_GROUP(BootLoader) {
    FakeImageFlash running = running_area();
    FakeImageFlash inactive = inactive_area();
    t::TestImage old_image = t::make_image(5000, 0x010000, t::kSimBoard, 1);
    t::TestImage new_image = t::make_image(9000, 0x010100, t::kSimBoard, 2);
};

TEST(BootLoader, BlankFlashHasNothingToRun) {
    const auto r = boot(running, inactive);
    CHECK(r.action == BootAction::NoImage);
}

TEST(BootLoader, RunsAnIntactImageAndNothingElse) {
    CHECK(t::write_image(running, old_image, false));
    CHECK(t::write_image(inactive, new_image, false));  // stored but never committed
    const auto ops = running.operations() + inactive.operations();
    const auto r = boot(running, inactive);
    CHECK(r.action == BootAction::Run);
    CHECK(r.image == old_image.header);
    CHECK_FALSE(r.inactive_committed);
    LONGS_EQUAL(ops, running.operations() + inactive.operations());  // nothing written
}

TEST(BootLoader, InstallsACommittedImageOnce) {
    CHECK(t::write_image(running, old_image, false));
    CHECK(t::write_image(inactive, new_image, true));
    const auto first = boot(running, inactive);
    CHECK(first.action == BootAction::Installed);
    CHECK(first.image == new_image.header);
    const auto ops = running.operations() + inactive.operations();
    const auto second = boot(running, inactive);
    CHECK(second.action == BootAction::Run);
    CHECK(second.image == new_image.header);
    LONGS_EQUAL(ops, running.operations() + inactive.operations());  // the installed mark spares the copy
}

TEST(BootLoader, RefusesDamagedOrForeignImages) {
    CHECK(t::write_image(running, old_image, false));
    // A committed image whose payload no longer matches its CRC (one bit).
    inactive.corrupt_next_program();  // the first unit: header and the payload's start
    CHECK(t::write_image(inactive, new_image, true));
    auto r = boot(running, inactive);
    CHECK(r.action == BootAction::Run);
    CHECK(r.image == old_image.header);
    // A committed image for another board.
    FakeImageFlash other = inactive_area();
    CHECK(t::write_image(other, t::make_image(4000, 0x020000, 1), true));
    r = boot(running, other);
    CHECK(r.action == BootAction::Run);
    CHECK(r.image == old_image.header);
}

TEST(BootLoader, ReinstallsWhenTheRunningImageIsDamaged) {
    CHECK(t::write_image(inactive, new_image, true));
    CHECK(boot(running, inactive).action == BootAction::Installed);
    // The running area loses its image (erased); the inactive copy is still committed.
    CHECK(running.start_erase(0) == rd::hal::FlashStatus::Ok && t::settle(running) == rd::hal::FlashStatus::Ok);
    const auto r = boot(running, inactive);
    CHECK(r.action == BootAction::Installed);
    CHECK(r.image == new_image.header);
}

TEST(BootLoader, APowerCutAtAnyInstallOperationLeavesABootableRobot) {
    // Count the operations of one clean install in each area, then cut the power at each
    // in turn, with each kind of damage, and restart.
    std::uint32_t running_ops = 0;
    std::uint32_t inactive_ops = 0;
    {
        FakeImageFlash r = running_area();
        FakeImageFlash i = inactive_area();
        CHECK(t::write_image(r, old_image, false));
        CHECK(t::write_image(i, new_image, true));
        const auto r0 = r.operations();
        const auto i0 = i.operations();
        CHECK(boot(r, i).action == BootAction::Installed);
        running_ops = r.operations() - r0;
        inactive_ops = i.operations() - i0;
    }
    LONGS_EQUAL(1, inactive_ops);  // the installed mark
    CHECK(running_ops > 10);       // 4 erases and the image's units
    int trials = 0;
    for (const auto damage : {FakeImageFlash::CutDamage::NotStarted, FakeImageFlash::CutDamage::Undefined,
                              FakeImageFlash::CutDamage::Completed}) {
        for (std::uint32_t cut = 1; cut <= running_ops + inactive_ops; ++cut) {
            FakeImageFlash r = running_area();
            FakeImageFlash i = inactive_area();
            CHECK(t::write_image(r, old_image, false));
            CHECK(t::write_image(i, new_image, true));
            if (cut <= running_ops) {
                r.cut_power_at_operation(cut, damage);
            } else {
                i.cut_power_at_operation(cut - running_ops, damage);
            }
            (void)boot(r, i);  // cut short (the areas stop answering)
            r.power_on();
            i.power_on();
            const auto again = boot(r, i);
            CHECK_TEXT(again.action == BootAction::Run || again.action == BootAction::Installed, "bootable");
            CHECK_TEXT(again.image == new_image.header, "the committed image ends up running");
            const auto third = boot(r, i);  // and stays, whether or not the mark made it
            CHECK(third.image == new_image.header);
            ++trials;
        }
    }
    LONGS_EQUAL(3 * (running_ops + inactive_ops), trials);
}
