// The robot's parameters across a restart: a write over the radio is stored by the
// keeper from the loop, and a robot restarted over the same flash comes up with it.
#include <CppUTest/TestHarness.h>

#include <vector>

#include "params/param_journal.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/robot_faults.hpp"
#include "support/robot_rig.hpp"

using rd::codec::ParamStatus;
using rd::codec::RobotFault;
using rd::fw::ParamBoot;
using rd::fw::RobotConfig;
namespace t = rd::fw::test;

namespace {

constexpr std::uint16_t kKickerTarget = 0x0200;
constexpr std::uint16_t kStraightC1 = 0x0211;

bool store_failed_fault(const rd::fw::Robot& robot) {
    return (robot.faults() & rd::codec::fault_bit(RobotFault::ParameterStoreFailed)) != 0;
}

void tick_ms(t::RobotRig& rig, int ms) {
    for (int i = 0; i < ms; ++i) CHECK(rig.tick());
}

}  // namespace

TEST_GROUP(RobotParamStore) {
    t::RobotRig rig;
    RobotConfig config{};

    void setup() override {
        CHECK(rig.storage_configured);
        CHECK(rig.boot == ParamBoot::Defaults);  // a new robot: nothing stored yet
        config.link.team_id = 2;
        config.link.robot_id = 1;
        CHECK(rig.robot.configure(config, rig.clock.now_us()));
    }
    const rd::fw::JournalStatus& journal() { return rig.robot.param_keeper().journal(); }
};

TEST(RobotParamStore, ARadioWriteSurvivesARestart) {
    rd::codec::ParamWrite write{2, 7, 1, kKickerTarget, 180.0f};
    std::vector<std::uint8_t> frame(rd::codec::kParamWriteFrameBytes);
    CHECK(rd::codec::encode_param_write(write, frame).error == rd::codec::EncodeError::Ok);
    rig.send_frame(frame);
    tick_ms(rig, 500);
    LONGS_EQUAL(1, journal().counters.stores_committed);
    CHECK_FALSE(rig.robot.params_dirty());

    t::RobotRig restarted(rig.param_flash);
    CHECK(restarted.boot == ParamBoot::Loaded);
    DOUBLES_EQUAL(180.0, restarted.loaded.kicker.target_V, 0.0);
    LONGS_EQUAL(2, restarted.loaded.link.team_id);
    LONGS_EQUAL(1, restarted.loaded.link.robot_id);
    CHECK(restarted.robot.configure(restarted.loaded, 0));
    DOUBLES_EQUAL(180.0, restarted.robot.read_param(kKickerTarget).value, 0.0);
}

TEST(RobotParamStore, ABurstOfWritesSettlesIntoOneRecord) {
    for (int i = 0; i < 10; ++i) {
        CHECK(rig.robot.write_param(kStraightC1, 0.30f + 0.01f * static_cast<float>(i)).status == ParamStatus::Ok);
        tick_ms(rig, 20);  // a tuning session: a write every 20 ms
    }
    tick_ms(rig, 170);                               // 190 ms since the last write
    LONGS_EQUAL(0, rig.param_flash.erase_count(0));  // not settled yet: nothing started
    tick_ms(rig, 300);
    LONGS_EQUAL(1, journal().counters.stores_committed);
    LONGS_EQUAL(1, rig.param_flash.erase_count(0));
    LONGS_EQUAL(26, rig.param_flash.programs());  // one record of 10 + 192 bytes in 8-byte units
    t::RobotRig restarted(rig.param_flash);
    DOUBLES_EQUAL(0.39, restarted.loaded.kicker.straight.c1_ms_per_mps, 1e-6);
}

TEST(RobotParamStore, NoStoreStartsInATickThatDecodedAFrame) {
    CHECK(rig.robot.write_param(kKickerTarget, 170.0f).status == ParamStatus::Ok);
    rd::codec::RobotCommand c{};
    c.robot_id = 1;
    for (int i = 0; i < 600; ++i) {
        rig.send(c, 2);  // a command frame decoded in every tick
        rig.modem_ack();
        CHECK(rig.tick());
    }
    LONGS_EQUAL(0, rig.param_flash.erase_count(0));
    tick_ms(rig, 200);
    LONGS_EQUAL(1, journal().counters.stores_committed);
}

TEST(RobotParamStore, AFailedStoreIsReportedRetriedAndCleared) {
    rig.param_flash.fail_next_erase();
    CHECK(rig.robot.write_param(kKickerTarget, 190.0f).status == ParamStatus::Ok);
    tick_ms(rig, 300);
    LONGS_EQUAL(1, journal().counters.stores_failed);
    CHECK(store_failed_fault(rig.robot));
    CHECK(rig.robot.params_dirty());
    tick_ms(rig, 1200);  // retried after a second
    LONGS_EQUAL(1, journal().counters.stores_committed);
    CHECK_FALSE(store_failed_fault(rig.robot));
    CHECK_FALSE(rig.robot.params_dirty());
}

TEST(RobotParamStore, ADeadFlashIsTriedFourTimesThenLeftAloneButReported) {
    CHECK(rig.robot.write_param(kKickerTarget, 190.0f).status == ParamStatus::Ok);
    rig.param_flash.power_off();
    tick_ms(rig, 10000);
    LONGS_EQUAL(4, journal().counters.stores_failed);  // the first attempt and three retries
    CHECK(store_failed_fault(rig.robot));
    DOUBLES_EQUAL(190.0, rig.robot.config().kicker.target_V, 0.0);  // still in effect until a restart
}

TEST(RobotParamStore, AnUnreadableFlashAtStartUpAnswersStorageError) {
    rd::hal::doubles::FakeParamFlash dead;
    dead.power_off();
    t::RobotRig r(dead);
    CHECK(r.boot == ParamBoot::FlashError);
    CHECK(r.robot.configure(config, 0));
    const auto a = r.robot.write_param(kKickerTarget, 175.0f);
    CHECK(a.status == ParamStatus::StorageError);
    DOUBLES_EQUAL(175.0, r.robot.config().kicker.target_V, 0.0);  // applied, not kept
    const auto volatile_param = r.robot.write_param(0x0001, 1.0f);
    CHECK(volatile_param.status == ParamStatus::ReadOnly);
}

TEST(RobotParamStore, AStoredBlockThatFailsItsChecksBootsOnDefaults) {
    rd::hal::doubles::FakeParamFlash flash;
    {
        // A journal record that checks, holding a parameter block that does not.
        rd::fw::ParamJournal journal(flash);
        rd::fw::JournalConfig jc{};
        jc.max_payload_bytes = static_cast<std::uint32_t>(rd::fw::kMaxParamBlockBytes);
        CHECK(journal.configure(jc));
        std::vector<std::uint8_t> out(rd::fw::kMaxParamBlockBytes);
        std::size_t size = 0;
        CHECK(journal.load(out, size) == rd::fw::JournalLoad::Empty);
        const std::vector<std::uint8_t> not_a_block{'R', 'D', 2, 1, 0x02, 0x00, 0, 0, 0, 0, 0xBA, 0xD0};
        CHECK(journal.begin_store(not_a_block, 0) == rd::fw::JournalError::None);
        for (rd::hal::Micros now = 1000; journal.status().busy; now += 1000) journal.step(now);
        LONGS_EQUAL(1, journal.status().counters.stores_committed);
    }
    t::RobotRig r(flash);
    CHECK(r.boot == ParamBoot::Corrupt);
    CHECK(r.robot.param_keeper().status().block == rd::fw::ParamLoad::BadCrc);
    DOUBLES_EQUAL(RobotConfig{}.kicker.target_V, r.loaded.kicker.target_V, 0.0);
}
