// The firmware's parameter journal over the gen5 driver over the FCU model: the same
// code the robot runs, down to the FCU command bytes, with the model's rules (erased
// cells read as anything, no command outside P/E mode, programming only erased units).
#include <vector>

#include "fcu_test_support.hpp"
#include "params/param_journal.hpp"

using rd::fw::JournalConfig;
using rd::fw::JournalError;
using rd::fw::JournalLoad;
using rd::fw::ParamJournal;
using rd::gen5::test::Flash;
using rd::gen5::test::kTestConfig;
using rd::hal::FlashStatus;

namespace {

constexpr std::uint32_t kPayload = 192;  // the robot's parameter block

std::vector<std::uint8_t> payload(std::uint32_t version) {
    std::vector<std::uint8_t> p(kPayload);
    for (std::uint32_t i = 0; i < kPayload; ++i) p[i] = static_cast<std::uint8_t>(version * 13u + i * 5u);
    return p;
}

// A robot start-up over the model: a new driver (init) and a new journal (load).
struct Boot {
    explicit Boot(rd::gen5::test::FcuModel& model) : flash(model, kTestConfig), journal(flash) {
        CHECK(flash.init() == FlashStatus::Ok);
        JournalConfig c{};
        c.max_payload_bytes = kPayload;
        CHECK(journal.configure(c));
        out.assign(kPayload, 0);
        std::size_t size = 0;
        loaded = journal.load(out, size);
        out.resize(size);
    }
    // Stepped like the robot's 1 kHz loop: one poll per tick.
    JournalError store(const std::vector<std::uint8_t>& p) {
        rd::hal::Micros now = 0;
        CHECK(journal.begin_store(p, now) == JournalError::None);
        for (int i = 0; i < 100000 && journal.status().busy; ++i) journal.step(now += 1000);
        return journal.status().last_error;
    }

    Flash flash;
    ParamJournal journal;
    JournalLoad loaded = JournalLoad::FlashError;
    std::vector<std::uint8_t> out;
};

}  // namespace

TEST_GROUP(FcuJournal) {
    rd::gen5::test::FcuModel model;
    void teardown() override { rd::gen5::test::check_bus_contract(model); }
};

TEST(FcuJournal, RecordsSurviveRestartsAcrossSectorSwitches) {
    {
        Boot first(model);
        CHECK(first.loaded == JournalLoad::Empty);
        LONGS_EQUAL(9, first.journal.slots_per_sector());  // 2 KiB blocks, 208-byte slots
    }
    for (std::uint32_t v = 1; v <= 25; ++v) {  // two sector switches
        {
            Boot b(model);
            CHECK(b.store(payload(v)) == JournalError::None);
        }
        Boot restarted(model);
        CHECK(restarted.loaded == JournalLoad::Ok);
        CHECK(restarted.out == payload(v));
        LONGS_EQUAL(0, restarted.journal.status().counters.damaged_slots_seen);
    }
}

TEST(FcuJournal, AFailedProgramKeepsTheOldRecord) {
    {
        Boot b(model);
        CHECK(b.store(payload(1)) == JournalError::None);
        model.fail_next_program();
        CHECK(b.store(payload(2)) == JournalError::FlashError);
        CHECK(b.journal.status().last_flash == FlashStatus::ProgramFailed);
    }
    Boot restarted(model);
    CHECK(restarted.loaded == JournalLoad::Ok);
    CHECK(restarted.out == payload(1));
    CHECK(restarted.store(payload(3)) == JournalError::None);
    Boot again(model);
    CHECK(again.out == payload(3));
}

TEST(FcuJournal, AStuckEraseTimesOutResetsTheFcuAndTheNextStoreWorks) {
    {
        Boot b(model);
        model.stick_frdy();
        CHECK(b.store(payload(1)) == JournalError::Timeout);
        CHECK(b.store(payload(2)) == JournalError::None);
    }
    Boot restarted(model);
    CHECK(restarted.out == payload(2));
}
