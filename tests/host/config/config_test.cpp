// The host configuration file: the documented default file holds the built-in values,
// files load back what was written, every bad key or value is reported at once with its
// position and what was expected, and the schema reaches every member of its structs.
#include <algorithm>
#include <cmath>

#include "rd/config/apply.hpp"
#include "rd/config/load.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/CommandLineTestRunner.h>
#include <CppUTest/TestHarness.h>

using namespace rd;
using config::HostConfig;

namespace {

std::size_t key_count() {
    std::size_t n = 0;
    for (const auto& s : config::host_sections()) n += s.keys.size();
    return n;
}

// A valid value for the key that differs from `now`.
config::Value other_value(const config::Key<HostConfig>& k, const config::Value& now) {
    switch (k.kind) {
        case config::Kind::Real: {
            const double x = std::get<double>(now);
            for (const double c : {x + 0.001, x - 0.001, x * 0.5, k.range.hi}) {
                if (k.range.contains(c) && c != x) return c;
            }
            break;
        }
        case config::Kind::Integer: {
            const auto i = std::get<std::int64_t>(now);
            for (const std::int64_t c : {i + 1, i - 1}) {
                if (k.range.contains(static_cast<double>(c))) return c;
            }
            break;
        }
        case config::Kind::Flag: return !std::get<bool>(now);
        case config::Kind::Text:
            for (const char* c : {"239.1.2.3", "10.1.2.3", ""}) {
                if ((k.check == nullptr || !k.check(c)) && std::get<std::string>(now) != c) return std::string(c);
            }
            break;
        case config::Kind::Choice:
            for (const auto c : k.choices) {
                if (std::get<std::string>(now) != c) return std::string(c);
            }
            break;
    }
    FAIL(("no other value for " + std::string(k.name)).c_str());
    return now;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

}  // namespace

TEST_GROUP(ConfigFile){};

TEST(ConfigFile, TheDocumentedDefaultFileHoldsTheBuiltInValuesForEveryKey) {
    const auto loaded = config::load_host_config_file(RD_DEFAULT_CONFIG);
    STRCMP_EQUAL("", joined(loaded.errors).c_str());
    CHECK(config::same_values(loaded.config, HostConfig{}));
    LONGS_EQUAL(key_count(), loaded.keys_set.size());  // every key is in the file, once
    CHECK(key_count() > 40);
}

TEST(ConfigFile, AWrittenConfigLoadsBackToTheSameValues) {
    HostConfig changed;
    for (const auto& s : config::host_sections()) {
        for (const auto& k : s.keys) k.set(changed, other_value(k, k.get(changed)));
    }
    CHECK_FALSE(config::same_values(changed, HostConfig{}));
    const std::string text = config::format_host_config(changed);
    const auto loaded = config::load_host_config(text, "written.toml");
    STRCMP_EQUAL("", joined(loaded.errors).c_str());
    CHECK(config::same_values(loaded.config, changed));
    // Exact: 1/60 and 0.1 + 0.001 print and read back to the same bits.
    CHECK(loaded.config.loop.tick_period_s == changed.loop.tick_period_s);
}

TEST(ConfigFile, KeysLeftOutKeepTheirDefaults) {
    const auto loaded = config::load_host_config(
        "# a few changes\n[team]\ncolor = \"blue\"\n[tracker.ball]\nrolling_decel_mps2 = 0.7\n"
        "[tracker.latency]\ncommand_latency_s = 0  # an integer where a number goes\n",
        "few.toml");
    STRCMP_EQUAL("", joined(loaded.errors).c_str());
    CHECK(loaded.config.team.color == vision::TeamColor::Blue);
    DOUBLES_EQUAL(0.7, loaded.config.tracker.ball.rolling_decel_mps2, 0.0);
    DOUBLES_EQUAL(0.0, loaded.config.tracker.latency.command_latency_s, 0.0);
    HostConfig expected;
    expected.team.color = vision::TeamColor::Blue;
    expected.tracker.ball.rolling_decel_mps2 = 0.7;
    expected.tracker.latency.command_latency_s = 0.0;
    CHECK(config::same_values(loaded.config, expected));
    LONGS_EQUAL(3, loaded.keys_set.size());
}

TEST(ConfigFile, TheSoccerModulesSectionsSitBesideItsOwnKeys) {
    const auto loaded = config::load_host_config(
        "[soccer]\nplay = \"defend\"\n[soccer.skills]\nmark_method = \"paper\"\nd1_m = 0.1\n"
        "[soccer.rules]\nstop_speed_mps = 1.0\n[soccer.selection]\nswitch_frames = 3\n",
        "soccer.toml");
    STRCMP_EQUAL("", joined(loaded.errors).c_str());
    STRCMP_EQUAL("defend", loaded.config.soccer.play.c_str());
    CHECK(loaded.config.soccer_tuning.skills.mark_method == motion::Method::Paper);
    DOUBLES_EQUAL(0.1, loaded.config.soccer_tuning.skills.d1_m, 0.0);
    DOUBLES_EQUAL(1.0, loaded.config.soccer_tuning.rules.stop_speed_mps, 0.0);
    LONGS_EQUAL(3, loaded.config.soccer_tuning.selection.switch_frames);
    LONGS_EQUAL(5, loaded.keys_set.size());
}

TEST_GROUP(ConfigErrors){};

TEST(ConfigErrors, EveryErrorAtOnceWithItsPositionAndWhatWasExpected) {
    const char* text =
        "[team]\n"
        "colour = \"blue\"\n"
        "our_goal_on_positive_x = \"yes\"\n"
        "\n"
        "[network]\n"
        "vision_port = 70000\n"
        "vision_group = \"10.0.0.1\"\n"
        "\n"
        "[tracker.ball]\n"
        "rolling_decel_mps2 = -0.2\n"
        "confirm_updates = 2.5\n"
        "meas_sigma_m = [0.003]\n"
        "\n"
        "[trackr.robot]\n"
        "gate_m = 0.3\n"
        "\n"
        "[robot]\n"
        "v_max_mps = 0\n"
        "kick_max_mps = nan\n"
        "color = \"blue\"\n";
    const auto loaded = config::load_host_config(text, "bad.toml");
    STRCMP_EQUAL(
        "bad.toml:2:1: unknown key 'colour' in [team]; did you mean 'color'? expected one of: color, "
        "our_goal_on_positive_x\n"
        "bad.toml:3:26: team.our_goal_on_positive_x: expected true or false, got \"yes\" (a string)\n"
        "bad.toml:6:15: network.vision_port: expected an integer from 0 to 65535, got 70000 (an integer)\n"
        "bad.toml:7:16: network.vision_group: expected an IPv4 multicast group (224.0.0.0 to 239.255.255.255), or "
        "\"\" for unicast, got \"10.0.0.1\" (a string)\n"
        "bad.toml:10:22: tracker.ball.rolling_decel_mps2: expected a number from 0 to 5 (m/s^2), got -0.2 (a float)\n"
        "bad.toml:11:19: tracker.ball.confirm_updates: expected an integer from 1 to 100 (updates), got 2.5 (a "
        "float)\n"
        "bad.toml:12:16: tracker.ball.meas_sigma_m: expected a number greater than 0 (m), got an array\n"
        "bad.toml:14:2: unknown section [trackr]; did you mean 'tracker'? expected one of: team, network, radio, "
        "loop, tracker, robot, soccer\n"
        "bad.toml:18:13: robot.v_max_mps: expected a number greater than 0 and at most 4 (m/s), got 0 (an integer)\n"
        "bad.toml:19:16: robot.kick_max_mps: expected a number from 0 to 12.7 (m/s), got nan (a float)\n"
        "bad.toml:20:1: unknown key 'color' in [robot]; expected one of: v_max_mps, accel_mps2, decel_mps2, "
        "omega_max_radps, alpha_radps2, kick_max_mps, chip_max_mps, dribbler_max_radps\n",
        joined(loaded.errors).c_str());
    CHECK_FALSE(loaded.ok());
    // What was wrong kept its default; nothing half-set.
    CHECK(config::same_values(loaded.config, HostConfig{}));
}

TEST(ConfigErrors, ASoccerValueOutsideTheRulesIsRefusedWithItsPlace) {
    const auto loaded = config::load_host_config(
        "[soccer.rules]\nstop_speed_mps = 1.6\n[soccer.skills]\nmark_method = \"papr\"\n", "rules.toml");
    STRCMP_EQUAL(
        "rules.toml:2:18: soccer.rules.stop_speed_mps: expected a number greater than 0 and at most 1.5 (m/s), got "
        "1.6 (a float)\n"
        "rules.toml:4:15: soccer.skills.mark_method: expected one of \"best\", \"paper\", got \"papr\" (a string)\n",
        joined(loaded.errors).c_str());
    CHECK(config::same_values(loaded.config, HostConfig{}));
}

TEST(ConfigErrors, SyntaxErrorsAndUnreadableFilesSayWhere) {
    const auto syntax = config::load_host_config("[team]\ncolor = blue\n", "syntax.toml");
    LONGS_EQUAL(1, syntax.errors.size());
    STRCMP_CONTAINS("syntax.toml:2:9: TOML syntax: ", syntax.errors[0].c_str());
    const auto twice = config::load_host_config("[radio]\nteam_id = 1\nteam_id = 2\n", "twice.toml");
    LONGS_EQUAL(1, twice.errors.size());
    STRCMP_CONTAINS("twice.toml:3:", twice.errors[0].c_str());
    // toml++ 3.3.0 debug builds assert on this header (found by fuzz_config); released, it says where.
    const auto header = config::load_host_config(std::string_view("[\x02", 2), "header.toml");
    LONGS_EQUAL(1, header.errors.size());
    STRCMP_CONTAINS("header.toml:1:2: TOML syntax: ", header.errors[0].c_str());
    const auto missing = config::load_host_config_file("/nonexistent/rd.toml");
    LONGS_EQUAL(1, missing.errors.size());
    STRCMP_EQUAL("/nonexistent/rd.toml: cannot open the configuration file", missing.errors[0].c_str());
}

TEST(ConfigErrors, TablesAndKeysInTheWrongPlace) {
    const auto loaded = config::load_host_config(
        "team_id = 3\nteam = 5\n[tracker]\nx = 1\n[tracker.latency.deep]\ny = 2\n[tracker.latency]\nnope = 1\n",
        "place.toml");
    STRCMP_EQUAL(
        "place.toml:1:1: 'team_id' is outside every section; expected one of: team, network, radio, loop, tracker, "
        "robot, soccer\n"
        "place.toml:2:1: [team] must be a table, got an integer\n"
        "place.toml:4:1: unknown key 'x' in [tracker]; expected one of: tracker.ball, tracker.robot, "
        "tracker.latency\n"
        "place.toml:5:18: unknown key 'deep' in [tracker.latency]; expected one of: network_latency_s, "
        "command_latency_s, command_step_s, max_horizon_s\n"
        "place.toml:8:1: unknown key 'nope' in [tracker.latency]; expected one of: network_latency_s, "
        "command_latency_s, command_step_s, max_horizon_s\n",
        joined(loaded.errors).c_str());
}

TEST_GROUP(ConfigSchema){};

TEST(ConfigSchema, EverySectionHasOneKeyPerMemberOfItsStruct) {
    for (const auto& s : config::host_sections()) {
        if (s.members != s.keys.size()) FAIL(("[" + std::string(s.name) + "] misses a member").c_str());
        for (const auto& k : s.keys) {
            CHECK(std::count_if(s.keys.begin(), s.keys.end(), [&](const auto& o) { return o.name == k.name; }) == 1);
            CHECK(!k.help.empty());
        }
    }
}

TEST(ConfigSchema, EachKeyReachesAFieldOfItsOwn) {
    for (const auto& s : config::host_sections()) {
        for (const auto& k : s.keys) {
            HostConfig c;
            k.set(c, other_value(k, k.get(c)));
            HostConfig defaults;
            for (const auto& s2 : config::host_sections()) {
                for (const auto& k2 : s2.keys) {
                    const bool moved = k2.get(c) != k2.get(defaults);
                    if (moved != (&k2 == &k)) {
                        FAIL((std::string(s.name) + "." + std::string(k.name) + " also sets " + std::string(s2.name) +
                              "." + std::string(k2.name))
                                 .c_str());
                    }
                }
            }
        }
    }
}

// The schema is built on first use and kept: build it before CppUTest's leak check starts.
int main(int argc, char** argv) {
    (void)config::host_sections();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
