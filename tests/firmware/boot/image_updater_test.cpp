// The application's half of an update: what it refuses before erasing, how it stores
// chunks, that it verifies before it commits, and that a power cut or a lost link at
// any flash operation of a transfer leaves the previous image running and lets a second
// transfer complete.
#include <CppUTest/TestHarness.h>

#include <algorithm>

#include "boot/boot_loader.hpp"
#include "boot/image_fixture.hpp"
#include "boot/image_updater.hpp"

using rd::codec::FlashFault;
using rd::codec::FlashState;
using rd::codec::FrameType;
using rd::fw::BootAction;
using rd::hal::doubles::FakeImageFlash;
namespace t = rd::fw::test;

namespace {

constexpr std::uint8_t kChunk = 200;

FakeImageFlash running_area() { return FakeImageFlash({2048, 2048, 2048, 8192}, 128, 21); }
FakeImageFlash inactive_area() { return FakeImageFlash({4096, 4096, 8192}, 128, 23); }

// Drives an updater as the robot does: frames in, one step per millisecond.
struct Host {
    rd::fw::ImageUpdater& updater;
    std::uint16_t session = 1;
    rd::hal::Micros now = 0;

    void steps(int n) {
        for (int i = 0; i < n; ++i) {
            now += 1000;
            updater.step(now);
        }
    }
    void begin(const rd::codec::ImageHeader& image, bool driven = false) {
        updater.begin({1, 0, 1, session, kChunk, image}, driven, now);
    }
    void chunk(const t::TestImage& image, std::uint32_t offset) {
        const auto n = std::min<std::size_t>(kChunk, image.payload.size() - offset);
        updater.data({1, 0, session, offset, std::span(image.payload).subspan(offset, n)});
    }
    void control(FrameType type) { updater.control({type, 1, 0, 1, session}, now); }
    // The whole transfer, every chunk once, a step between chunks (none lost).
    void send_all(const t::TestImage& image) {
        begin(image.header);
        steps(200);
        for (std::uint32_t at = 0; at < image.payload.size(); at += kChunk) {
            chunk(image, at);
            steps(8);
        }
        steps(20);
        control(FrameType::FlashCommit);
        steps(400);
    }
};

rd::fw::BootResult boot(FakeImageFlash& running, FakeImageFlash& inactive) {
    t::CountingIdle idle;
    return rd::fw::run_bootloader(running, inactive, {t::kSimBoard}, idle);
}

}  // namespace

TEST_GROUP(ImageUpdater) {
    FakeImageFlash running = running_area();
    FakeImageFlash inactive = inactive_area();
    rd::fw::ImageUpdater updater{inactive};
    Host host{updater};
    t::TestImage old_image = t::make_image(6000, 0x010000, t::kSimBoard, 1);
    t::TestImage new_image = t::make_image(9100, 0x010100, t::kSimBoard, 2);

    void setup() override {
        CHECK(updater.configure({t::kSimBoard}));
        CHECK(t::write_image(running, old_image, false));
    }
};

TEST(ImageUpdater, ATransferIsVerifiedCommittedAndThenInstalled) {
    host.send_all(new_image);
    const auto& s = updater.status();
    CHECK(s.state == FlashState::Committed);
    LONGS_EQUAL(new_image.payload.size(), s.received);
    LONGS_EQUAL(1, s.counters.commits);
    // Nothing touched the running area; the bootloader installs at the restart.
    CHECK(boot(running, inactive).action == BootAction::Installed);
    CHECK(boot(running, inactive).image == new_image.header);
}

TEST(ImageUpdater, AFlashBusyWithAnotherDriverIsWaitedFor) {
    // The gen5 FCU is shared with the parameter store: while it is in the data flash's P/E
    // mode the ROM driver says Busy, and the update goes on a tick later.
    host.begin(new_image.header);
    inactive.refuse_next_starts(3);
    host.steps(200);
    CHECK(updater.status().state == FlashState::Receiving);
    for (std::uint32_t at = 0; at < new_image.payload.size(); at += kChunk) {
        if (at == 2000) inactive.refuse_next_starts(5);
        host.chunk(new_image, at);
        host.steps(12);
    }
    host.steps(20);
    host.control(FrameType::FlashCommit);
    inactive.refuse_next_starts(2);  // the commit mark too
    host.steps(400);
    CHECK(updater.status().state == FlashState::Committed);
    CHECK(boot(running, inactive).image == new_image.header);
}

TEST(ImageUpdater, RefusesBeforeErasingAnything) {
    const auto other_board = t::make_image(1000, 0x020000, 1);
    host.begin(other_board.header);
    CHECK(updater.status().state == FlashState::Failed);
    CHECK(updater.status().fault == FlashFault::WrongBoard);
    const auto too_large = t::make_image(16384, 0x020000);
    host.begin(too_large.header);
    CHECK(updater.status().fault == FlashFault::TooLarge);
    host.begin(new_image.header, true);  // the robot is being driven
    CHECK(updater.status().fault == FlashFault::Busy);
    host.steps(100);
    LONGS_EQUAL(0, inactive.erases());
    LONGS_EQUAL(3, updater.status().counters.refused);
}

TEST(ImageUpdater, KeepsOnlyTheContinuationAndResumesFromWhereItIs) {
    host.begin(new_image.header);
    host.steps(200);
    CHECK(updater.status().state == FlashState::Receiving);
    host.chunk(new_image, 0);
    host.chunk(new_image, 400);  // a gap: chunk 200 was lost
    host.chunk(new_image, 0);    // a duplicate
    host.steps(8);
    LONGS_EQUAL(kChunk, updater.status().received);
    LONGS_EQUAL(2, updater.status().counters.chunks_ignored);
    // An overlapping resend from 100 continues at 200.
    host.updater.data({1, 0, host.session, 100, std::span(new_image.payload).subspan(100, kChunk)});
    LONGS_EQUAL(300, updater.status().received);
    // Another session's chunk is not ours.
    host.updater.data({1, 0, 99, 300, std::span(new_image.payload).subspan(300, kChunk)});
    LONGS_EQUAL(300, updater.status().received);
    // A commit before the end says so and changes nothing.
    host.control(FrameType::FlashCommit);
    CHECK(updater.status().fault == FlashFault::Incomplete);
    CHECK(updater.status().state == FlashState::Receiving);
    for (std::uint32_t at = 300; at < new_image.payload.size(); at += kChunk) {
        host.chunk(new_image, at);
        host.steps(8);
    }
    host.steps(20);
    host.control(FrameType::FlashCommit);
    host.steps(400);
    CHECK(updater.status().state == FlashState::Committed);
}

TEST(ImageUpdater, ABadlyStoredByteIsFoundBeforeTheCommit) {
    host.begin(new_image.header);
    host.steps(200);
    inactive.corrupt_next_program();
    for (std::uint32_t at = 0; at < new_image.payload.size(); at += kChunk) {
        host.chunk(new_image, at);
        host.steps(8);
    }
    host.steps(20);
    host.control(FrameType::FlashCommit);
    host.steps(400);
    CHECK(updater.status().state == FlashState::Failed);
    CHECK(updater.status().fault == FlashFault::VerifyFailed);
    const auto r = boot(running, inactive);
    CHECK(r.action == BootAction::Run);
    CHECK(r.image == old_image.header);
}

TEST(ImageUpdater, RestartComesOnlyAfterACommit) {
    host.begin(new_image.header);
    host.steps(200);
    host.control(FrameType::FlashRestart);
    CHECK(updater.status().fault == FlashFault::NotCommitted);
    CHECK_FALSE(updater.restart_due(host.now + 100000));
    host.session = 2;
    host.send_all(new_image);
    host.control(FrameType::FlashRestart);
    CHECK(updater.status().state == FlashState::Restarting);
    CHECK_FALSE(updater.restart_due(host.now + 10000));  // what is queued goes out first
    CHECK(updater.restart_due(host.now + 50000));
    CHECK_FALSE(updater.restart_due(host.now + 60000));  // once
}

TEST(ImageUpdater, AbortForgetsTheTransfer) {
    host.begin(new_image.header);
    host.steps(200);
    host.chunk(new_image, 0);
    host.control(FrameType::FlashAbort);
    CHECK(updater.status().state == FlashState::Idle);
    host.chunk(new_image, 200);
    LONGS_EQUAL(0, updater.status().received);
}

TEST(ImageUpdater, APowerCutOrLinkLossAtAnyOperationKeepsTheOldImageAndASecondTransferCompletes) {
    // The flash operations of one clean transfer, counted.
    std::uint32_t transfer_ops = 0;
    {
        FakeImageFlash r = running_area();
        FakeImageFlash i = inactive_area();
        rd::fw::ImageUpdater u{i};
        CHECK(u.configure({t::kSimBoard}));
        Host h{u};
        h.send_all(new_image);
        CHECK(u.status().state == FlashState::Committed);
        transfer_ops = i.operations();
    }
    CHECK(transfer_ops > 50);  // 3 erases, 72 units and the commit mark
    int trials = 0;
    for (const auto damage : {FakeImageFlash::CutDamage::NotStarted, FakeImageFlash::CutDamage::Undefined,
                              FakeImageFlash::CutDamage::Completed}) {
        for (std::uint32_t cut = 1; cut <= transfer_ops + 1; ++cut) {
            FakeImageFlash r = running_area();
            FakeImageFlash i = inactive_area();
            CHECK(t::write_image(r, old_image, false));
            rd::fw::ImageUpdater u{i};
            CHECK(u.configure({t::kSimBoard}));
            Host h{u};
            // cut == transfer_ops + 1: no power cut, the link is lost before the commit.
            if (cut <= transfer_ops) i.cut_power_at_operation(cut, damage);
            h.begin(new_image.header);
            h.steps(200);
            for (std::uint32_t at = 0; at < new_image.payload.size() && (cut <= transfer_ops || at < 4000);
                 at += kChunk) {
                h.chunk(new_image, at);
                h.steps(8);
            }
            h.steps(20);
            if (cut <= transfer_ops) h.control(FrameType::FlashCommit);
            h.steps(400);
            // Power back: the bootloader decides. Only a cut after the commit mark was
            // complete may install the new image; every other cut runs the old one.
            i.power_on();
            const auto after_cut = boot(r, i);
            const bool committed = cut == transfer_ops && damage == FakeImageFlash::CutDamage::Completed;
            CHECK_TEXT(after_cut.action == (committed ? BootAction::Installed : BootAction::Run), "bootable");
            CHECK_TEXT(after_cut.image == (committed ? new_image.header : old_image.header), "the right image");
            // A second transfer (a new robot start: a fresh updater) completes.
            rd::fw::ImageUpdater again{i};
            CHECK(again.configure({t::kSimBoard}));
            Host h2{again};
            h2.session = 2;
            h2.send_all(new_image);
            CHECK_TEXT(again.status().state == FlashState::Committed, "the second transfer commits");
            const auto installed = boot(r, i);
            CHECK(installed.image == new_image.header);
            ++trials;
        }
    }
    LONGS_EQUAL(3 * (transfer_ops + 1), trials);
}
