// The sim board's start-up: the bootloader over its image areas (the factory image on a
// new robot, what it reports), and the start-up policy every board follows (a watchdog
// reset reported, the stored parameters kept across it).
#include "rd/codec/robot_faults.hpp"
#include "sim_robot.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::codec::fault_bit;
using rd::codec::RobotFault;
using rd::simboard::Nanos;
using rd::simboard::SimRobot;

TEST_GROUP(SimBoot){};

TEST(SimBoot, ANewRobotRunsTheFactoryImage) {
    SimRobot robot({});
    const auto& boot = robot.power_on(0);
    CHECK(boot.configured);
    CHECK(boot.boot == rd::fw::BootAction::Run);
    LONGS_EQUAL(rd::simboard::kFactoryImageVersion, boot.image.version);
    LONGS_EQUAL(static_cast<int>(rd::codec::BoardId::Sim), boot.image.board);
    LONGS_EQUAL(rd::simboard::kFactoryImageVersion, robot.firmware().running_image().version);
    DOUBLES_EQUAL(static_cast<double>(rd::simboard::kFactoryImageVersion), robot.firmware().read_param(0x0008).value,
                  0.0);
    LONGS_EQUAL(0, robot.flash_operations());  // the factory's programming is not counted
}

TEST(SimBoot, AWatchdogResetIsReportedAfterTheRestart) {
    SimRobot robot({});
    (void)robot.power_on(0);
    Nanos now = 0;
    for (int ms = 0; ms < 50; ++ms) robot.tick(now += rd::simboard::kTickNs);
    CHECK((robot.firmware().faults() & fault_bit(RobotFault::WatchdogReset)) == 0);
    // Ticks 20 ms apart: every module misses its slot, the watchdog is never fed.
    for (int i = 0; i < 10; ++i) robot.tick(now += 20 * rd::simboard::kTickNs);
    LONGS_EQUAL(1, robot.watchdog_resets());
    CHECK((robot.boot().faults & fault_bit(RobotFault::WatchdogReset)) != 0);
    CHECK((robot.firmware().faults() & fault_bit(RobotFault::WatchdogReset)) != 0);
    CHECK(robot.boot().boot == rd::fw::BootAction::Run);  // through the bootloader, as at power-on
}
