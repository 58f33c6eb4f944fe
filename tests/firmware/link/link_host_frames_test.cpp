// The link's handling of bench and parameter frames: addressing, counting, resends,
// the failsafe, and the ParamValue replies through the modem handshake.
#include <CppUTest/TestHarness.h>

#include <cstring>

#include "link/link.hpp"
#include "rd/hal/doubles/fake_uart.hpp"
#include "support/radio.hpp"

using rd::codec::ParamStatus;
using rd::fw::HostRequest;
using rd::fw::HostRequestKind;
using rd::fw::Link;
using rd::fw::LinkConfig;
namespace t = rd::fw::test;

TEST_GROUP(LinkHostFrames) {
    rd::hal::doubles::FakeUart uart;
    LinkConfig config{};
    Link link{uart};
    rd::hal::Micros now = 0;
    std::uint16_t seq = 0;

    void setup() override {
        config.team_id = 3;
        config.robot_id = 5;
        CHECK(link.configure(config));
    }
    void deliver(const std::vector<std::uint8_t>& frame) {
        CHECK(!frame.empty());
        CHECK(uart.receive(t::rbn_wrap(frame)));
        step();
    }
    void step() {
        now += 1000;
        link.step(now);
    }
    void idle_ms(int ms) {
        for (int i = 0; i < ms; ++i) step();
    }
    void modem_ack() {
        const std::uint8_t ok[] = {'P', '0', '\r', '\n'};
        CHECK(uart.receive(ok));
        step();
    }
    std::vector<std::uint8_t> kick(std::uint16_t sequence, float speed = 3.0f, std::uint8_t robot = 5,
                                   std::uint8_t team = 3) {
        rd::codec::BenchKick k{};
        k.team_id = team;
        k.sequence = sequence;
        k.robot_id = robot;
        k.kind = rd::codec::KickKind::Chip;
        k.speed_mps = speed;
        return t::bench_kick_bytes(k);
    }
    std::vector<std::uint8_t> dribble(std::uint16_t sequence, float speed, float duration_s) {
        rd::codec::BenchDribble d{3, sequence, 5, speed, duration_s};
        return t::bench_dribble_bytes(d);
    }
    std::vector<std::uint8_t> read(std::uint16_t sequence, std::uint16_t id, std::uint8_t robot = 5) {
        return t::param_read_bytes({3, sequence, robot, id});
    }
    std::vector<std::uint8_t> write(std::uint16_t sequence, std::uint16_t id, float value, std::uint8_t robot = 5,
                                    std::uint8_t team = 3) {
        return t::param_write_bytes({team, sequence, robot, id, value});
    }
    std::size_t take_all(std::vector<HostRequest> & out) {
        HostRequest r{};
        while (link.take_request(r)) out.push_back(r);
        return out.size();
    }
    const rd::fw::LinkCounters& counters() const { return link.status().counters; }
};

TEST(LinkHostFrames, EachKindIsDecodedCountedAndHandedOverInOrder) {
    deliver(kick(1, 4.5f));
    deliver(dribble(2, 300.0f, 1.5f));
    deliver(read(3, 0x0200));
    deliver(write(4, 0x0201, 250.0f));
    std::vector<HostRequest> got;
    LONGS_EQUAL(4, take_all(got));
    CHECK(got[0].kind == HostRequestKind::BenchKick);
    CHECK(got[0].kick.kind == rd::codec::KickKind::Chip);
    DOUBLES_EQUAL(4.5, got[0].kick.speed_mps, 1e-4);
    CHECK(got[1].kind == HostRequestKind::BenchDribble);
    DOUBLES_EQUAL(300.0, got[1].dribble.roller_speed_radps, 0.0);
    DOUBLES_EQUAL(1.5, got[1].dribble.duration_s, 1e-6);
    CHECK(got[2].kind == HostRequestKind::ParamRead);
    LONGS_EQUAL(0x0200, got[2].parameter_id);
    CHECK(got[3].kind == HostRequestKind::ParamWrite);
    LONGS_EQUAL(0x0201, got[3].parameter_id);
    DOUBLES_EQUAL(250.0, got[3].value, 0.0);
    LONGS_EQUAL(3, got[3].team_id);
    LONGS_EQUAL(5, got[3].robot_id);
    LONGS_EQUAL(4, got[3].sequence);
    LONGS_EQUAL(1, counters().bench_kicks);
    LONGS_EQUAL(1, counters().bench_dribbles);
    LONGS_EQUAL(1, counters().param_reads);
    LONGS_EQUAL(1, counters().param_writes);
    LONGS_EQUAL(0, counters().other_frames);
    LONGS_EQUAL(0, counters().accepted);  // command frames only
}

TEST(LinkHostFrames, AnotherRobotsOrTeamsFrameIsNotActedOn) {
    deliver(kick(1, 3.0f, 6));
    deliver(write(2, 0x0200, 170.0f, 4));
    deliver(read(3, 0x0200, 0));
    LONGS_EQUAL(3, counters().not_addressed);
    deliver(kick(4, 3.0f, 5, 2));
    LONGS_EQUAL(1, counters().wrong_team);
    std::vector<HostRequest> got;
    LONGS_EQUAL(0, take_all(got));
    LONGS_EQUAL(0, counters().bench_kicks + counters().param_writes + counters().param_reads);
    CHECK_FALSE(link.ok());  // nothing for us: no link
}

TEST(LinkHostFrames, DamagedAndMalformedFramesAreCounted) {
    auto bad_crc = kick(1);
    bad_crc[7] ^= 0x04;
    deliver(bad_crc);
    LONGS_EQUAL(1, counters().bad_crc);
    auto reserved = kick(2);
    reserved[6] = 3;  // kick kind 3 is reserved
    t::fix_crc(reserved);
    deliver(reserved);
    auto nan = write(3, 0x0200, 170.0f);
    nan[8] = 0x7F;  // value 0x7FC0.... : NaN
    nan[9] = 0xC0;
    t::fix_crc(nan);
    deliver(nan);
    LONGS_EQUAL(2, counters().decode_errors);
    std::vector<HostRequest> got;
    LONGS_EQUAL(0, take_all(got));
}

TEST(LinkHostFrames, RobotToHostFramesAreOtherFrames) {
    rd::codec::ParamValue v{3, 1, 5, 0x0200, ParamStatus::Ok, 170.0f};
    deliver(t::frame_bytes(v, rd::codec::encode_param_value));
    LONGS_EQUAL(1, counters().other_frames);
    std::vector<HostRequest> got;
    LONGS_EQUAL(0, take_all(got));
}

TEST(LinkHostFrames, BenchTrafficRefreshesTheFailsafeButDoesNotCommandTheWheels) {
    deliver(read(1, 0x0001));
    CHECK(link.ok());
    CHECK_FALSE(link.commanded());
    for (std::uint16_t i = 2; i < 12; ++i) {  // one every 100 ms for a second
        idle_ms(99);
        deliver(read(i, 0x0001));
        CHECK(link.ok());
    }
    idle_ms(249);
    CHECK(link.ok());
    idle_ms(1);
    CHECK_FALSE(link.ok());
}

TEST(LinkHostFrames, CommandFreshnessIsItsOwnTimeout) {
    rd::codec::RobotCommand c{};
    c.robot_id = 5;
    deliver(t::command_bytes(t::one_robot_frame(3, 100, c)));
    CHECK(link.commanded());
    for (std::uint16_t i = 1; i < 5; ++i) {
        idle_ms(99);
        deliver(read(i, 0x0001));
    }
    // 400 ms after the command: the link is up (bench traffic), the wheels' failsafe is not.
    CHECK(link.ok());
    CHECK_FALSE(link.commanded());
    // And a command with an older sequence (a restarted host) is accepted again.
    deliver(t::command_bytes(t::one_robot_frame(3, 7, c)));
    CHECK(link.commanded());
    LONGS_EQUAL(0, counters().stale);
}

TEST(LinkHostFrames, AResentKickOrDribbleIsNotActedOnTwice) {
    deliver(kick(10));
    deliver(kick(10));  // the host's resend
    deliver(dribble(11, 200.0f, 1.0f));
    deliver(dribble(11, 200.0f, 1.0f));
    std::vector<HostRequest> got;
    LONGS_EQUAL(2, take_all(got));
    LONGS_EQUAL(2, counters().duplicates);
    LONGS_EQUAL(1, counters().bench_kicks);
    LONGS_EQUAL(1, counters().bench_dribbles);
    CHECK(link.ok());  // a resend is still the host talking to us
    // The same sequence with other content is another frame; so is a new sequence.
    deliver(kick(10, 5.0f));
    deliver(kick(12));
    LONGS_EQUAL(2, take_all(got) - 2);
    // After the window, the same frame again is a new request (a new host session).
    idle_ms(1000);
    deliver(kick(12));
    LONGS_EQUAL(1, take_all(got) - 4);
    LONGS_EQUAL(2, counters().duplicates);
}

TEST(LinkHostFrames, ParamValueReplyIsATbnPacketTheCodecDecodes) {
    deliver(read(77, 0x0200));
    HostRequest r{};
    CHECK(link.take_request(r));
    CHECK(link.send_param_value(r, ParamStatus::Ok, 180.0f, now));
    const auto tx = uart.transmitted();
    LONGS_EQUAL(rd::codec::kTbnOverheadBytes + rd::codec::kParamValueFrameBytes, tx.size());
    CHECK(std::memcmp(tx.data(), "@TBN000015", 10) == 0);
    rd::codec::ParamValue v{};
    CHECK(rd::codec::decode_param_value(tx.subspan(10, rd::codec::kParamValueFrameBytes), v) ==
          rd::codec::DecodeError::Ok);
    LONGS_EQUAL(3, v.team_id);
    LONGS_EQUAL(5, v.robot_id);
    LONGS_EQUAL(77, v.sequence);  // the request's: the host matches the answer to it
    LONGS_EQUAL(0x0200, v.parameter_id);
    CHECK(v.status == ParamStatus::Ok);
    DOUBLES_EQUAL(180.0, v.value, 0.0);
    LONGS_EQUAL(1, counters().replies_sent);
}

TEST(LinkHostFrames, AReplyWaitsForTheModemAndOneMoreIsDropped) {
    CHECK(link.send_telemetry({}, now));  // the modem is busy with telemetry now
    const std::size_t after_telemetry = uart.transmitted().size();
    deliver(read(1, 0x0200));
    deliver(read(2, 0x0201));
    deliver(read(3, 0x0202));
    std::vector<HostRequest> got;
    LONGS_EQUAL(3, take_all(got));
    CHECK(link.send_param_value(got[0], ParamStatus::Ok, 1.0f, now));  // held
    CHECK_FALSE(link.send_param_value(got[1], ParamStatus::Ok, 2.0f, now));
    CHECK_FALSE(link.send_param_value(got[2], ParamStatus::UnknownParameter, 0.0f, now));
    LONGS_EQUAL(after_telemetry, uart.transmitted().size());  // nothing sent while busy
    LONGS_EQUAL(2, counters().replies_dropped);
    modem_ack();  // 'P' for the telemetry: the held reply goes out in the same step
    auto values = t::param_values(uart.transmitted());
    LONGS_EQUAL(1, values.size());
    LONGS_EQUAL(1, values[0].sequence);
    DOUBLES_EQUAL(1.0, values[0].value, 0.0);
    LONGS_EQUAL(1, counters().replies_sent);
    CHECK_FALSE(link.send_telemetry({}, now));  // and the modem is busy with the reply
    LONGS_EQUAL(1, counters().telemetry_skipped);
}

TEST(LinkHostFrames, AHeldReplyGoesOutAfterTheResponseTimeout) {
    CHECK(link.send_telemetry({}, now));
    deliver(read(1, 0x0200));
    HostRequest r{};
    CHECK(link.take_request(r));
    CHECK(link.send_param_value(r, ParamStatus::Ok, 5.0f, now));
    idle_ms(48);
    LONGS_EQUAL(0, t::param_values(uart.transmitted()).size());
    idle_ms(2);  // 50 ms without the modem's P/N
    LONGS_EQUAL(1, t::param_values(uart.transmitted()).size());
}

TEST(LinkHostFrames, AResentWriteIsAnsweredAgainNotReapplied) {
    deliver(write(20, 0x0200, 170.0f));
    HostRequest r{};
    CHECK(link.take_request(r));
    CHECK(link.send_param_value(r, ParamStatus::Ok, 170.0f, now));
    modem_ack();
    deliver(write(20, 0x0200, 170.0f));  // the host did not hear the answer
    CHECK_FALSE(link.take_request(r));
    LONGS_EQUAL(1, counters().duplicates);
    LONGS_EQUAL(1, counters().param_writes);
    const auto tx = uart.transmitted();
    const auto values = t::param_values(tx);
    LONGS_EQUAL(2, values.size());
    CHECK(std::memcmp(tx.data(), tx.data() + tx.size() / 2, tx.size() / 2) == 0);  // the same packet again
}

TEST(LinkHostFrames, AResentWriteThatChangedOurIdIsAnsweredFromTheOldIdentity) {
    deliver(write(30, 0x0101, 7.0f));
    HostRequest r{};
    CHECK(link.take_request(r));
    LinkConfig renamed = config;
    renamed.robot_id = 7;
    CHECK(link.reconfigure(renamed));  // what the robot does for this write
    CHECK(link.send_param_value(r, ParamStatus::Ok, 7.0f, now));
    modem_ack();
    deliver(write(30, 0x0101, 7.0f));  // resent to robot 5, which is now 7
    const auto values = t::param_values(uart.transmitted());
    LONGS_EQUAL(2, values.size());
    LONGS_EQUAL(5, values[1].robot_id);
    LONGS_EQUAL(0x0101, values[1].parameter_id);
    // Anything else for robot 5 is not ours any more; robot 7's is.
    deliver(read(31, 0x0001, 5));
    LONGS_EQUAL(1, counters().not_addressed);
    deliver(read(32, 0x0001, 7));
    CHECK(link.take_request(r));
    LONGS_EQUAL(7, r.robot_id);
}

TEST(LinkHostFrames, AFullRequestQueueDropsAndTheResendIsActedOn) {
    std::vector<std::uint8_t> burst;
    for (std::uint16_t i = 1; i <= 5; ++i) {
        const auto p = t::rbn_wrap(kick(i));
        burst.insert(burst.end(), p.begin(), p.end());
    }
    CHECK(uart.receive(burst));
    step();
    LONGS_EQUAL(1, counters().requests_dropped);
    std::vector<HostRequest> got;
    LONGS_EQUAL(4, take_all(got));
    deliver(kick(5));  // the dropped one, resent: not a duplicate
    LONGS_EQUAL(5, take_all(got));
    LONGS_EQUAL(0, counters().duplicates);
}

TEST(LinkHostFrames, ReconfigureChecksLikeConfigureAndKeepsTheLinkUp) {
    deliver(read(1, 0x0001));
    LinkConfig c = config;
    c.failsafe_timeout_ms = 0;
    CHECK_FALSE(link.reconfigure(c));
    c.failsafe_timeout_ms = 500;
    CHECK(link.reconfigure(c));
    CHECK(link.ok());
    idle_ms(499);
    CHECK(link.ok());
    idle_ms(1);
    CHECK_FALSE(link.ok());
}
