// Standard headers first: CppUTest's leak-detecting operator new macro would break them.
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <CppUTest/TestHarness.h>

#include "params/param_table.hpp"

using rd::fw::find_param;
using rd::fw::param_table;
using rd::fw::param_value_valid;
using rd::fw::ParamDef;
using rd::fw::ParamFlag;
using rd::fw::ParamReadings;
using rd::fw::RobotConfig;

namespace {

float get(const ParamDef& p, const RobotConfig& c) { return p.get(c, ParamReadings{}); }

// A value inside the entry's range other than its default (whole for Integer entries).
float other_value(const ParamDef& p, const RobotConfig& c) {
    const float def = get(p, c);
    float v = p.min + 0.37f * (p.max - p.min);
    if (p.has(ParamFlag::Integer)) v = std::floor(v);
    if (v == def) v = p.has(ParamFlag::Integer) ? v + 1.0f : p.min + 0.61f * (p.max - p.min);
    return v;
}

const ParamDef& entry(std::uint16_t id) {
    const ParamDef* p = find_param(id);
    CHECK(p != nullptr);
    return *p;
}

}  // namespace

TEST_GROUP(ParamTable){};

TEST(ParamTable, IdsAndNamesAreUniqueAndRangesOrdered) {
    std::set<std::uint16_t> ids;
    std::set<std::string> names;
    for (const ParamDef& p : param_table()) {
        CHECK_TEXT(ids.insert(p.id).second, "duplicate id");
        CHECK(p.name != nullptr && std::strlen(p.name) > 0 && std::strlen(p.name) <= 32);
        CHECK_TEXT(names.insert(p.name).second, p.name);
        CHECK(p.unit != nullptr);
        CHECK_TEXT(p.min < p.max, p.name);
        CHECK(p.get != nullptr);
    }
    CHECK(param_table().size() >= 35);
}

TEST(ParamTable, ReadOnlyEntriesHaveNoSetterAndAreNotPersisted) {
    std::size_t persisted = 0;
    for (const ParamDef& p : param_table()) {
        const bool ro = p.has(ParamFlag::ReadOnly);
        CHECK_TEXT(ro == (p.set == nullptr), p.name);
        CHECK_TEXT(!(ro && p.has(ParamFlag::Persisted)), p.name);
        CHECK_TEXT(ro == (p.module == rd::fw::ParamModule::None), p.name);
        if (p.has(ParamFlag::Persisted)) ++persisted;
    }
    LONGS_EQUAL(rd::fw::kPersistedParamCount, persisted);
}

TEST(ParamTable, DefaultsLieWithinTheirRange) {
    const RobotConfig c{};
    for (const ParamDef& p : param_table()) {
        if (p.has(ParamFlag::ReadOnly)) continue;
        CHECK_TEXT(param_value_valid(p, get(p, c)), p.name);
    }
}

TEST(ParamTable, GetSetRoundTripTouchesOnlyItsOwnField) {
    for (const ParamDef& p : param_table()) {
        if (p.has(ParamFlag::ReadOnly)) continue;
        for (const float v : {p.min, p.max, other_value(p, RobotConfig{})}) {
            RobotConfig c{};
            p.set(c, v);
            CHECK_EQUAL_TEXT(v, get(p, c), p.name);
            // Every other entry still reads its default: get and set agree on one field.
            const RobotConfig d{};
            for (const ParamDef& q : param_table()) {
                if (&q == &p || q.has(ParamFlag::ReadOnly)) continue;
                CHECK_EQUAL_TEXT(get(q, d), get(q, c), q.name);
            }
        }
    }
}

TEST(ParamTable, EntriesNameTheFieldsTheySay) {
    RobotConfig c{};
    entry(0x0100).set(c, 9.0f);
    entry(0x0101).set(c, 7.0f);
    entry(0x0200).set(c, 180.0f);
    entry(0x0211).set(c, 0.42f);
    entry(0x0222).set(c, 0.07f);
    entry(0x0310).set(c, 0.001f);
    entry(0x0402).set(c, 0.25f);
    entry(0x0501).set(c, 5.0f);
    entry(0x0102).set(c, 400.0f);
    entry(0x0103).set(c, 20.0f);
    LONGS_EQUAL(9, c.link.team_id);
    LONGS_EQUAL(7, c.link.robot_id);
    DOUBLES_EQUAL(180.0, c.kicker.target_V, 0.0);
    DOUBLES_EQUAL(0.42, c.kicker.straight.c1_ms_per_mps, 1e-7);
    DOUBLES_EQUAL(0.07, c.kicker.chip.c2_ms_per_mps2, 1e-7);
    DOUBLES_EQUAL(0.001, c.motion.wheel_pid.kp, 1e-9);
    DOUBLES_EQUAL(0.25, c.dribbler.pid.ki, 1e-7);
    LONGS_EQUAL(5, c.ballsense.debounce_samples);
    LONGS_EQUAL(400, c.link.failsafe_timeout_ms);
    LONGS_EQUAL(20, c.telemetry_period_ms);
    STRCMP_EQUAL("kicker.target", entry(0x0200).name);
    STRCMP_EQUAL("V", entry(0x0200).unit);
    DOUBLES_EQUAL(15.0, entry(0x0101).max, 0.0);
}

TEST(ParamTable, IntegerFieldsAreFlagged) {
    CHECK(entry(0x0100).has(ParamFlag::Integer));  // u8
    CHECK(entry(0x0101).has(ParamFlag::Integer));
    CHECK(entry(0x0201).has(ParamFlag::Integer));  // u32 ms
    CHECK(entry(0x0501).has(ParamFlag::Integer));
    CHECK_FALSE(entry(0x0200).has(ParamFlag::Integer));  // float
    CHECK_FALSE(entry(0x0310).has(ParamFlag::Integer));
}

TEST(ParamTable, ValueValidityChecksFinitenessRangeAndWholeNumbers) {
    const ParamDef& target = entry(0x0200);  // 150..200 V
    CHECK(param_value_valid(target, 150.0f));
    CHECK(param_value_valid(target, 200.0f));
    CHECK(param_value_valid(target, 175.5f));
    CHECK_FALSE(param_value_valid(target, 149.99f));
    CHECK_FALSE(param_value_valid(target, 200.01f));
    CHECK_FALSE(param_value_valid(target, std::numeric_limits<float>::quiet_NaN()));
    CHECK_FALSE(param_value_valid(target, std::numeric_limits<float>::infinity()));
    CHECK_FALSE(param_value_valid(target, -std::numeric_limits<float>::infinity()));
    const ParamDef& robot = entry(0x0101);  // 0..15, whole
    CHECK(param_value_valid(robot, 0.0f));
    CHECK(param_value_valid(robot, 15.0f));
    CHECK_FALSE(param_value_valid(robot, 2.5f));
    CHECK_FALSE(param_value_valid(robot, 16.0f));
    CHECK_FALSE(param_value_valid(robot, -1.0f));
}

TEST(ParamTable, FindAndNames) {
    CHECK(find_param(0x0000) == nullptr);
    CHECK(find_param(0xFFFF) == nullptr);
    CHECK(find_param(0x0299) == nullptr);
    LONGS_EQUAL(0x0213, entry(0x0213).id);
    STRCMP_EQUAL("read-only", rd::codec::to_string(ParamFlag::ReadOnly));
    STRCMP_EQUAL("persisted", rd::codec::to_string(ParamFlag::Persisted));
    STRCMP_EQUAL("kicker", rd::fw::to_string(rd::fw::ParamModule::Kicker));
}

TEST(ParamTable, ReadOnlyValuesComeFromTheReadings) {
    ParamReadings r{};
    r.uptime_ms = 1500;
    r.frames_accepted = 42;
    r.kicks = 3;
    r.firmware_version = 0x010203;
    r.board_id = 3;
    const RobotConfig c{};
    DOUBLES_EQUAL(2.0, entry(0x0001).get(c, r), 0.0);  // table version
    DOUBLES_EQUAL(1.0, entry(0x0002).get(c, r), 0.0);  // protocol version
    DOUBLES_EQUAL(1.5, entry(0x0003).get(c, r), 1e-6);
    DOUBLES_EQUAL(42.0, entry(0x0004).get(c, r), 0.0);
    DOUBLES_EQUAL(3.0, entry(0x0006).get(c, r), 0.0);
    DOUBLES_EQUAL(66051.0, entry(0x0008).get(c, r), 0.0);  // 1.2.3, exact in a float
    DOUBLES_EQUAL(3.0, entry(0x0009).get(c, r), 0.0);
}

TEST(ParamTable, EveryEntryIsTheSharedOne) {
    // The host reads rd/codec/param_specs.hpp; the robot must mean the same by each id.
    LONGS_EQUAL(rd::codec::kParamSpecCount, rd::fw::param_table().size());
    for (const ParamDef& p : rd::fw::param_table()) {
        const rd::codec::ParamSpec* s = rd::codec::find_param_spec(p.id);
        CHECK_TEXT(s != nullptr, p.name);
        STRCMP_EQUAL(s->name, p.name);
        STRCMP_EQUAL(s->unit, p.unit);
        CHECK_EQUAL(s->min, p.min);
        CHECK_EQUAL(s->max, p.max);
        LONGS_EQUAL(s->flags, p.flags);
        CHECK(rd::codec::find_param_spec(std::string_view(p.name)) == s);
    }
}
