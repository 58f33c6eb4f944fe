#include "kicker/kicker_table.hpp"

#include <CppUTest/TestHarness.h>

using rd::fw::condition_bit;
using rd::fw::find_transition;
using rd::fw::KickerCondition;
using rd::fw::KickerConditions;
using rd::fw::KickerState;

namespace {

KickerConditions when(std::initializer_list<KickerCondition> conditions) {
    KickerConditions c = 0;
    for (auto k : conditions) c = static_cast<KickerConditions>(c | condition_bit(k));
    return c;
}

}  // namespace

TEST_GROUP(KickerTable){};

TEST(KickerTable, NothingHoldsNothingChanges) {
    for (std::uint8_t s = 0; s < rd::fw::kKickerStateCount; ++s) {
        const auto state = static_cast<KickerState>(s);
        CHECK(find_transition(state, 0) == state);
    }
}

TEST(KickerTable, FaultWinsFromEveryOtherState) {
    const auto all = static_cast<KickerConditions>(0xFFFF & ~condition_bit(KickerCondition::FaultCleared));
    for (std::uint8_t s = 0; s < rd::fw::kKickerStateCount; ++s) {
        CHECK(find_transition(static_cast<KickerState>(s), all) == KickerState::Fault);
    }
}

TEST(KickerTable, FaultLeavesOnlyWhenCleared) {
    CHECK(find_transition(KickerState::Fault, when({KickerCondition::ChargeEnabled, KickerCondition::KickNow})) ==
          KickerState::Fault);
    CHECK(find_transition(KickerState::Fault, when({KickerCondition::FaultCleared})) == KickerState::Idle);
}

TEST(KickerTable, APulseIsNeverInterruptedByDischarge) {
    CHECK(find_transition(KickerState::Kicking, when({KickerCondition::DischargeWanted})) == KickerState::Kicking);
    CHECK(find_transition(KickerState::Kicking, when({KickerCondition::DischargeWanted, KickerCondition::PulseDone})) ==
          KickerState::Cooldown);
}

TEST(KickerTable, DischargeBeatsKickAndCharge) {
    const auto c = when({KickerCondition::DischargeWanted, KickerCondition::KickNow, KickerCondition::ChargeEnabled});
    CHECK(find_transition(KickerState::Ready, c) == KickerState::Discharging);
    CHECK(find_transition(KickerState::Armed, c) == KickerState::Discharging);
    CHECK(find_transition(KickerState::Discharging, c) == KickerState::Discharging);
    CHECK(find_transition(KickerState::Discharging, when({KickerCondition::Discharged})) == KickerState::Idle);
}

TEST(KickerTable, ChargingCycle) {
    CHECK(find_transition(KickerState::Idle, when({KickerCondition::ChargeEnabled})) == KickerState::Charging);
    CHECK(find_transition(KickerState::Charging, when({KickerCondition::ChargeEnabled, KickerCondition::AtTarget})) ==
          KickerState::Ready);
    CHECK(find_transition(KickerState::Ready, when({KickerCondition::ChargeEnabled})) == KickerState::Ready);
    CHECK(find_transition(KickerState::Ready, when({KickerCondition::BelowHysteresis})) == KickerState::Charging);
    CHECK(find_transition(KickerState::Ready, when({KickerCondition::ChargeDisabled})) == KickerState::Idle);
}

TEST(KickerTable, KickAndArm) {
    CHECK(find_transition(KickerState::Ready, when({KickerCondition::KickNow})) == KickerState::Kicking);
    CHECK(find_transition(KickerState::Cooldown, when({KickerCondition::KickNow})) == KickerState::Cooldown);
    CHECK(find_transition(KickerState::Ready, when({KickerCondition::ArmRequested})) == KickerState::Armed);
    CHECK(find_transition(KickerState::Armed, when({KickerCondition::BallSensedAndCharged})) == KickerState::Kicking);
    CHECK(find_transition(KickerState::Armed, when({KickerCondition::ArmExpired})) == KickerState::Idle);
    CHECK(find_transition(KickerState::Cooldown, when({KickerCondition::CooldownDone})) == KickerState::Idle);
}
