#include "params/param_journal.hpp"

#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <vector>

#include "rd/codec/crc16.hpp"
#include "rd/hal/doubles/fake_param_flash.hpp"

using rd::fw::JournalConfig;
using rd::fw::JournalError;
using rd::fw::JournalLoad;
using rd::fw::ParamJournal;
using rd::hal::FlashGeometry;
using rd::hal::FlashStatus;
using rd::hal::doubles::FakeParamFlash;
using CutDamage = FakeParamFlash::CutDamage;

namespace {

constexpr std::uint32_t kPayload = 40;  // record 50 B, padded to 56 B
constexpr FlashGeometry kSmallSectors{512, 4, 8};

std::vector<std::uint8_t> payload(std::uint32_t version) {
    std::vector<std::uint8_t> p(kPayload);
    for (std::uint32_t i = 0; i < kPayload; ++i) p[i] = static_cast<std::uint8_t>(version * 31u + i * 7u + 1u);
    return p;
}

JournalConfig config(std::uint8_t first_sector = 0) {
    JournalConfig c{};
    c.first_sector = first_sector;
    c.max_payload_bytes = kPayload;
    return c;
}

// One journal over a flash, stepped at 1 kHz like the robot's loop.
struct Session {
    explicit Session(FakeParamFlash& f, std::uint8_t first_sector = 0) : flash(f), journal(f) {
        CHECK(journal.configure(config(first_sector)));
    }
    JournalLoad load(std::vector<std::uint8_t>& out) {
        out.assign(kPayload, 0);
        std::size_t size = 0;
        const JournalLoad result = journal.load(out, size);
        out.resize(size);
        return result;
    }
    JournalError store(const std::vector<std::uint8_t>& p, std::uint32_t max_steps = 10000) {
        const JournalError started = journal.begin_store(p, now_us);
        if (started != JournalError::None) return started;
        for (std::uint32_t i = 0; i < max_steps && journal.status().busy; ++i) {
            now_us += 1000;
            journal.step(now_us);
        }
        CHECK_FALSE(journal.status().busy);
        return journal.status().last_error;
    }

    FakeParamFlash& flash;
    ParamJournal journal;
    rd::hal::Micros now_us = 0;
};

// The block a freshly started robot would load from this flash.
JournalLoad reboot_load(FakeParamFlash& flash, std::vector<std::uint8_t>& out, std::uint8_t first_sector = 0) {
    flash.power_on();
    Session s(flash, first_sector);
    return s.load(out);
}

}  // namespace

TEST_GROUP(ParamJournal){};

TEST(ParamJournal, ErasedFlashIsEmptyEvenThoughItReadsAsNoise) {
    FakeParamFlash flash(kSmallSectors);
    std::vector<std::uint8_t> raw(64, 0xFF);
    CHECK(flash.read(0, raw) == FlashStatus::Ok);
    bool all_ff = true;
    for (const auto b : raw) all_ff = all_ff && b == 0xFF;
    CHECK_FALSE(all_ff);  // a journal that trusted 0xFF would misread this flash

    const std::uint32_t reads_before = flash.reads();
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    LONGS_EQUAL(0, s.journal.status().counters.damaged_slots_seen);
    LONGS_EQUAL(reads_before, flash.reads());  // blank slots are never read
}

TEST(ParamJournal, StoredBlockSurvivesARestart) {
    FakeParamFlash flash(kSmallSectors);
    {
        Session s(flash);
        std::vector<std::uint8_t> out;
        CHECK(s.load(out) == JournalLoad::Empty);
        CHECK(s.store(payload(1)) == JournalError::None);
        CHECK(s.store(payload(2)) == JournalError::None);
        LONGS_EQUAL(2, s.journal.status().sequence);
    }
    std::vector<std::uint8_t> out;
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(2));
}

TEST(ParamJournal, NewestRecordWinsAcrossTheSectorSwitch) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    const std::uint32_t slots = s.journal.slots_per_sector();
    LONGS_EQUAL(9, slots);  // 512 / 56
    for (std::uint32_t v = 1; v <= slots + 3; ++v) CHECK(s.store(payload(v)) == JournalError::None);
    // Sector 0 full of older records, sector 1 with the three newest.
    LONGS_EQUAL(1, flash.erase_count(0));
    LONGS_EQUAL(1, flash.erase_count(1));
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(slots + 3));
}

TEST(ParamJournal, WearIsSpreadOverBothSectorsAndBounded) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    constexpr std::uint32_t kStores = 900;
    for (std::uint32_t v = 1; v <= kStores; ++v) CHECK(s.store(payload(v)) == JournalError::None);
    // One erase per 9 records, alternating sectors: 100 erases, 50 each.
    LONGS_EQUAL(100, s.journal.status().counters.erases);
    LONGS_EQUAL(50, flash.erase_count(0));
    LONGS_EQUAL(50, flash.erase_count(1));
    LONGS_EQUAL(0, flash.erase_count(2));
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(kStores));
}

TEST(ParamJournal, StoringIsSteppedAndRefusesOverlap) {
    FakeParamFlash flash(kSmallSectors);
    flash.set_busy_polls(20, 2);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    CHECK(s.journal.begin_store(payload(1), 0) == JournalError::None);
    CHECK(s.journal.status().busy);
    LONGS_EQUAL(0, flash.programs());  // erase first: nothing programmed on the first call
    CHECK(s.journal.begin_store(payload(2), 0) == JournalError::Busy);
    std::vector<std::uint8_t> buffer(kPayload);
    std::size_t size = 0;
    CHECK(s.journal.load(buffer, size) == JournalLoad::Busy);
    std::uint32_t steps = 0;
    rd::hal::Micros now = 0;
    while (s.journal.status().busy && steps < 1000) {
        const std::uint32_t before = flash.programs();
        now += 1000;
        s.journal.step(now);
        CHECK(flash.programs() - before <= 1);  // at most one flash operation per tick
        ++steps;
    }
    // 20 erase polls, then 7 units × 2 polls.
    LONGS_EQUAL(20 + 7 * 2, steps);
    LONGS_EQUAL(7, flash.programs());
    CHECK(s.journal.status().last_error == JournalError::None);
}

TEST(ParamJournal, StoreNeedsLoadAndTheConfiguredSize) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    CHECK(s.journal.begin_store(payload(1), 0) == JournalError::NotLoaded);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    std::vector<std::uint8_t> long_payload(kPayload + 1, 0);
    CHECK(s.journal.begin_store(long_payload, 0) == JournalError::WrongSize);
    CHECK(s.journal.begin_store({}, 0) == JournalError::WrongSize);
    std::vector<std::uint8_t> tiny(kPayload - 1, 0);
    std::size_t size = 0;
    CHECK(s.journal.load(tiny, size) == JournalLoad::TooSmall);
    ParamJournal unconfigured(flash);
    CHECK(unconfigured.load(tiny, size) == JournalLoad::NotConfigured);
    CHECK(unconfigured.begin_store(payload(1), 0) == JournalError::NotConfigured);
}

TEST(ParamJournal, ConfigurationsThatCannotWorkAreRefused) {
    FakeParamFlash flash(kSmallSectors);
    ParamJournal j(flash);
    JournalConfig c = config(3);  // needs sectors 3 and 4 of 0..3
    CHECK_FALSE(j.configure(c));
    c = config(2);
    CHECK(j.configure(c));
    c.max_payload_bytes = 0;
    CHECK_FALSE(j.configure(c));
    c.max_payload_bytes = 375;  // record 392 B: above the journal's 384 B buffer
    CHECK_FALSE(j.configure(c));
    c.max_payload_bytes = 374;  // record 384 B: one slot per 512 B sector still works
    CHECK(j.configure(c));
    LONGS_EQUAL(1, j.slots_per_sector());
    FakeParamFlash tiny_sectors(FlashGeometry{256, 4, 8});
    ParamJournal t(tiny_sectors);
    CHECK_FALSE(t.configure(c));  // a record larger than a sector
    FakeParamFlash odd(FlashGeometry{500, 4, 8});
    ParamJournal k(odd);
    CHECK_FALSE(k.configure(config()));
}

TEST(ParamJournal, OnlyItsOwnTwoSectorsAreTouched) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash, 1);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    for (std::uint32_t v = 1; v <= 40; ++v) CHECK(s.store(payload(v)) == JournalError::None);
    LONGS_EQUAL(0, flash.erase_count(0));
    LONGS_EQUAL(0, flash.erase_count(3));
    for (std::uint32_t off = 0; off < 512; off += 8) CHECK(flash.unit_blank(off));
    for (std::uint32_t off = 3 * 512; off < 4 * 512; off += 8) CHECK(flash.unit_blank(off));
    CHECK(reboot_load(flash, out, 1) == JournalLoad::Ok);
    CHECK(out == payload(40));
}

TEST(ParamJournal, PayloadsOfAnyLengthUpToTheSlot) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    const std::vector<std::uint8_t> small(6, 0xA5);
    CHECK(s.store(small) == JournalError::None);
    LONGS_EQUAL(2, flash.programs());  // 10 + 6 bytes: two units, the rest of the slot stays blank
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == small);
    CHECK(s.store(payload(2)) == JournalError::None);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(2));
    const std::vector<std::uint8_t> one{0x42};
    CHECK(s.store(one) == JournalError::None);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == one);
}

// A record whose last unit was never programmed is refused even when the erased
// cells happen to read back as exactly the missing bytes.
TEST(ParamJournal, UnfinishedRecordIsRefusedWhateverItsBlankCellsRead) {
    // Find a payload whose record ends in CRC 0xFFFF, alone in the last unit (bytes 48..55).
    std::vector<std::uint8_t> crafted = payload(2);
    bool found = false;
    for (std::uint32_t k = 0; k < (1u << 24) && !found; ++k) {
        crafted[0] = static_cast<std::uint8_t>(k);
        crafted[1] = static_cast<std::uint8_t>(k >> 8);
        crafted[2] = static_cast<std::uint8_t>(k >> 16);
        std::vector<std::uint8_t> head{0x50, 0x4A, 0, 0, 0, 2, 0, kPayload};  // sequence 2
        head.insert(head.end(), crafted.begin(), crafted.end());
        found = rd::codec::crc16_ccitt_false(head) == 0xFFFF;
    }
    CHECK(found);
    FakeParamFlash flash(kSmallSectors);
    flash.set_erased_fill(0xFF);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    CHECK(s.store(payload(1)) == JournalError::None);
    flash.cut_power_at_operation(7, CutDamage::NotStarted);  // the record's 7th and last unit
    (void)s.store(crafted);
    CHECK(flash.dead());
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(1));
}

TEST(ParamJournal, ProgramFailureKeepsTheOldBlockAndSkipsTheSlot) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    CHECK(s.store(payload(1)) == JournalError::None);
    flash.fail_next_program();
    CHECK(s.store(payload(2)) == JournalError::FlashError);
    CHECK(s.journal.status().last_flash == FlashStatus::ProgramFailed);
    LONGS_EQUAL(1, s.journal.status().sequence);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(1));
    CHECK(s.store(payload(3)) == JournalError::None);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(3));
}

TEST(ParamJournal, ReadBackCatchesASilentlyWrongBit) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    CHECK(s.store(payload(1)) == JournalError::None);
    flash.corrupt_next_program();
    CHECK(s.store(payload(2)) == JournalError::VerifyFailed);
    LONGS_EQUAL(1, s.journal.status().counters.stores_failed);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(1));
}

TEST(ParamJournal, FailedEraseIsRetriedByTheNextStore) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    flash.fail_next_erase();
    CHECK(s.store(payload(1)) == JournalError::FlashError);
    CHECK(s.journal.status().last_flash == FlashStatus::EraseFailed);
    CHECK(s.store(payload(2)) == JournalError::None);
    LONGS_EQUAL(2, flash.erase_count(0));
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(2));
}

TEST(ParamJournal, HungFlashTimesOutIsAbortedAndRecovers) {
    FakeParamFlash flash(kSmallSectors);
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    CHECK(s.store(payload(1)) == JournalError::None);
    flash.hang_next_operation();
    const rd::hal::Micros before = s.now_us;
    CHECK(s.store(payload(2)) == JournalError::Timeout);
    LONGS_EQUAL(1, flash.aborts());
    LONGS_EQUAL(config().program_timeout_ms * 1000u, s.now_us - before);
    CHECK(s.store(payload(3)) == JournalError::None);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(3));
}

TEST(ParamJournal, FlashOfUnknownHistoryIsEmptyThenUsable) {
    FakeParamFlash flash(kSmallSectors);
    flash.scribble();
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Empty);
    LONGS_EQUAL(2 * s.journal.slots_per_sector(), s.journal.status().counters.damaged_slots_seen);
    CHECK(s.store(payload(1)) == JournalError::None);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(1));
}

// A power cut during every single flash operation of a long store history, with
// each kind of damage: after the restart the block is the last committed one or
// the one being stored, never anything else, and the journal goes on working.
TEST(ParamJournal, PowerCutAtAnyOperationLosesNothing) {
    constexpr std::uint32_t kStores = 30;  // more than three sector switches
    std::uint32_t runs = 0, old_kept = 0, new_landed = 0;
    for (const CutDamage damage : {CutDamage::NotStarted, CutDamage::Undefined, CutDamage::Completed}) {
        for (std::uint32_t cut_at = 1;; ++cut_at) {
            FakeParamFlash flash(kSmallSectors, cut_at);
            std::uint32_t committed = 0;
            {
                Session s(flash);
                std::vector<std::uint8_t> out;
                CHECK(s.load(out) == JournalLoad::Empty);
                flash.cut_power_at_operation(cut_at, damage);
                for (std::uint32_t v = 1; v <= kStores; ++v) {
                    const JournalError e = s.store(payload(v));
                    if (flash.dead()) break;
                    CHECK(e == JournalError::None);
                    committed = v;
                }
            }
            if (committed == kStores) break;  // the cut came after the whole history
            ++runs;
            std::vector<std::uint8_t> out;
            const JournalLoad loaded = reboot_load(flash, out);
            if (committed == 0 && loaded == JournalLoad::Empty) {
                ++old_kept;
            } else {
                CHECK(loaded == JournalLoad::Ok);
                const bool old_block = out == payload(committed);
                const bool new_block = out == payload(committed + 1);
                CHECK(old_block || new_block);
                old_kept += old_block ? 1 : 0;
                new_landed += new_block ? 1 : 0;
            }
            // The restarted journal stores on top, across a sector switch.
            Session after(flash);
            CHECK(after.load(out) != JournalLoad::FlashError);
            for (std::uint32_t v = 100; v < 100 + after.journal.slots_per_sector() + 1; ++v) {
                CHECK(after.store(payload(v)) == JournalError::None);
                std::vector<std::uint8_t> again;
                CHECK(reboot_load(flash, again) == JournalLoad::Ok);
                CHECK(again == payload(v));
            }
        }
    }
    // 30 stores × 7 units + 4 erases = 214 operations, under each of the 3 damages.
    LONGS_EQUAL(3 * 214, runs);
    CHECK(new_landed > 0);  // a record whose last unit landed is kept, unverified
    CHECK(old_kept > new_landed);
}

namespace {

// Programs a record by hand (as a damaged or foreign flash might hold one).
void program_record(FakeParamFlash& flash, std::uint32_t offset, std::uint32_t sequence,
                    const std::vector<std::uint8_t>& body) {
    std::vector<std::uint8_t> r{0x50,
                                0x4A,
                                static_cast<std::uint8_t>(sequence >> 24),
                                static_cast<std::uint8_t>(sequence >> 16),
                                static_cast<std::uint8_t>(sequence >> 8),
                                static_cast<std::uint8_t>(sequence),
                                0,
                                static_cast<std::uint8_t>(body.size())};
    r.insert(r.end(), body.begin(), body.end());
    const std::uint16_t crc = rd::codec::crc16_ccitt_false(r);
    r.push_back(static_cast<std::uint8_t>(crc >> 8));
    r.push_back(static_cast<std::uint8_t>(crc));
    r.resize((r.size() + 7) / 8 * 8, 0xFF);
    for (std::size_t at = 0; at < r.size(); at += 8) {
        CHECK(flash.start_program(offset + static_cast<std::uint32_t>(at),
                                  std::span<const std::uint8_t>(r).subspan(at, 8)) == FlashStatus::Ok);
        FlashStatus st = FlashStatus::Busy;
        while (st == FlashStatus::Busy) st = flash.poll();
        CHECK(st == FlashStatus::Ok);
    }
}

}  // namespace

TEST(ParamJournal, SequencesZeroAndAllOnesAreDamagedNotNewest) {
    FakeParamFlash flash(kSmallSectors);
    program_record(flash, 0, 7, payload(7));
    program_record(flash, 56, 0xFFFFFFFFu, payload(99));
    program_record(flash, 112, 0, payload(98));
    std::vector<std::uint8_t> out;
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(7));
    Session s(flash);
    CHECK(s.load(out) == JournalLoad::Ok);
    LONGS_EQUAL(2, s.journal.status().counters.damaged_slots_seen);
    CHECK(s.store(payload(8)) == JournalError::None);
    LONGS_EQUAL(8, s.journal.status().sequence);
}

TEST(ParamJournal, TheLastSequenceNumberEndsTheJournalWithoutLosingTheBlock) {
    FakeParamFlash flash(kSmallSectors);
    program_record(flash, 0, rd::fw::kJournalLastSequence - 1, payload(1));
    Session s(flash);
    std::vector<std::uint8_t> out;
    CHECK(s.load(out) == JournalLoad::Ok);
    CHECK(s.store(payload(2)) == JournalError::None);
    CHECK(s.journal.begin_store(payload(3), 0) == JournalError::Exhausted);
    CHECK(reboot_load(flash, out) == JournalLoad::Ok);
    CHECK(out == payload(2));
}
