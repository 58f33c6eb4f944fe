#include "app/wire_types.hpp"

#include <CppUTest/TestHarness.h>

#include <utility>

using rd::fw::from_wire;
using rd::fw::kicker_command;
using rd::fw::to_wire;
namespace codec = rd::codec;
namespace fw = rd::fw;

TEST_GROUP(WireTypes){};

TEST(WireTypes, EveryKickerStateHasItsTelemetryValue) {
    const std::pair<fw::KickerState, codec::KickerState> pairs[] = {
        {fw::KickerState::Idle, codec::KickerState::Idle},
        {fw::KickerState::Charging, codec::KickerState::Charging},
        {fw::KickerState::Ready, codec::KickerState::Ready},
        {fw::KickerState::Armed, codec::KickerState::Armed},
        {fw::KickerState::Kicking, codec::KickerState::Kicking},
        {fw::KickerState::Cooldown, codec::KickerState::Cooldown},
        {fw::KickerState::Discharging, codec::KickerState::Discharging},
        {fw::KickerState::Fault, codec::KickerState::Fault},
    };
    LONGS_EQUAL(fw::kKickerStateCount, sizeof(pairs) / sizeof(pairs[0]));
    for (const auto& [state, wire] : pairs) STRCMP_EQUAL(codec::to_string(wire), codec::to_string(to_wire(state)));
}

TEST(WireTypes, KickKindsAndTheReservedOne) {
    CHECK(from_wire(codec::KickKind::None) == fw::KickKind::None);
    CHECK(from_wire(codec::KickKind::Straight) == fw::KickKind::Straight);
    CHECK(from_wire(codec::KickKind::Chip) == fw::KickKind::Chip);
    CHECK(from_wire(static_cast<codec::KickKind>(3)) == fw::KickKind::None);  // reserved: no kick
    CHECK(from_wire(codec::KickTrigger::Now) == fw::KickTrigger::Now);
    CHECK(from_wire(codec::KickTrigger::WhenBallSensed) == fw::KickTrigger::WhenBallSensed);
}

TEST(WireTypes, ACommandsKickerFieldsCarryOver) {
    codec::RobotCommand wire{};
    wire.vx_mps = 1.0f;
    wire.charge_enable = true;
    wire.discharge = true;
    wire.kick = {codec::KickKind::Chip, 3.5f, codec::KickTrigger::WhenBallSensed, 1.25f};
    const fw::KickerCommand c = kicker_command(wire);
    CHECK(c.charge_enable);
    CHECK(c.discharge);
    CHECK(c.kind == fw::KickKind::Chip);
    CHECK(c.trigger == fw::KickTrigger::WhenBallSensed);
    DOUBLES_EQUAL(3.5, c.speed_mps, 0.0);
    DOUBLES_EQUAL(1.25, c.arm_timeout_s, 0.0);
}
