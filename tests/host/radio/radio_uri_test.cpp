#include "rd/radio/uri.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::radio::parse_radio_uri;
using rd::radio::UriKind;

TEST_GROUP(RadioUri){};

TEST(RadioUri, EveryKind) {
    auto t = parse_radio_uri("tty:/dev/ttyUSB0?baud=57600");
    CHECK(t.ok());
    CHECK(t.value().kind == UriKind::Tty);
    STRCMP_EQUAL("/dev/ttyUSB0", t.value().path.c_str());
    LONGS_EQUAL(57600, t.value().baud);
    CHECK(parse_radio_uri("pty:/dev/pts/4").value().kind == UriKind::Tty);
    auto u = parse_radio_uri("usb:0403:6001:A9XYZ?detach=1&chip=ftdi");
    CHECK(u.ok());
    LONGS_EQUAL(0x0403, u.value().vid);
    LONGS_EQUAL(0x6001, u.value().pid);
    STRCMP_EQUAL("A9XYZ", u.value().serial->c_str());
    CHECK(u.value().detach);
    CHECK_FALSE(parse_radio_uri("usb:10c4:ea60").value().serial.has_value());
    auto d = parse_radio_uri("udp:127.0.0.1:10030");
    LONGS_EQUAL(10030, d.value().port);
    STRCMP_EQUAL("127.0.0.1", d.value().host.c_str());
    auto s = parse_radio_uri("sim:3,4,5?team=2&speed=0.5");
    CHECK(s.value().sim_ids == std::vector<int>({3, 4, 5}));
    LONGS_EQUAL(2, s.value().sim_team);
    DOUBLES_EQUAL(0.5, s.value().sim_speed, 0.0);
}

TEST(RadioUri, OtherSimulators) {
    auto g = parse_radio_uri("grsim:");
    CHECK(g.ok());
    CHECK(g.value().kind == UriKind::Grsim);
    STRCMP_EQUAL("127.0.0.1", g.value().host.c_str());
    LONGS_EQUAL(20011, g.value().port);
    CHECK_FALSE(g.value().yellow.has_value());  // rd perceive fills in [team] color
    auto y = parse_radio_uri("grsim:10.0.0.5:20012?team=yellow&chip-angle=45");
    STRCMP_EQUAL("10.0.0.5", y.value().host.c_str());
    LONGS_EQUAL(20012, y.value().port);
    CHECK_TRUE(*y.value().yellow);
    DOUBLES_EQUAL(45.0, y.value().chip_angle_deg, 0.0);
    auto s = parse_radio_uri("simctl:sim-host?team=blue");
    CHECK(s.value().kind == UriKind::SimControl);
    STRCMP_EQUAL("sim-host", s.value().host.c_str());
    LONGS_EQUAL(0, s.value().port);  // 10301 for blue when opened
    CHECK_FALSE(*s.value().yellow);
    DOUBLES_EQUAL(rd::radio::kDefaultChipAngle_deg, s.value().chip_angle_deg, 0.0);
    const auto message = [](const char* text) { return parse_radio_uri(text).message(); };
    CHECK(message("grsim:?team=green").find("yellow or blue") != std::string::npos);
    CHECK(message("grsim:host:0").find("port 1..65535") != std::string::npos);
    CHECK(message("simctl:?chip-angle=90").find("between 0 and 90") != std::string::npos);
    CHECK(message("grsim:?baud=9600").find("unknown option 'baud'") != std::string::npos);
    // Where grSim's robot status is read: its port for the team unless told (0: not read).
    CHECK_FALSE(g.value().status_port.has_value());
    LONGS_EQUAL(40012, *parse_radio_uri("grsim:?team=yellow&status-port=40012").value().status_port);
    LONGS_EQUAL(0, *parse_radio_uri("grsim:?status-port=0").value().status_port);
    CHECK(message("grsim:?status-port=70000").find("status-port is 0..65535") != std::string::npos);
    CHECK(message("simctl:?status-port=1").find("unknown option 'status-port'") != std::string::npos);
}

TEST(RadioUri, MistakesAreNamed) {
    const auto message = [](const char* text) { return parse_radio_uri(text).message(); };
    CHECK(message("/dev/ttyUSB0").find("expected KIND:WHERE") != std::string::npos);
    CHECK(message("serial:/dev/x").find("unknown kind 'serial'") != std::string::npos);
    CHECK(message("usb:403:6001").find("4 hex digits") != std::string::npos);
    CHECK(message("usb:0403:6001:").find("empty serial") != std::string::npos);
    CHECK(message("udp:host").find("udp:HOST:PORT") != std::string::npos);
    CHECK(message("sim:3,3").find("robot 3 twice") != std::string::npos);
    CHECK(message("sim:16").find("0..15") != std::string::npos);
    CHECK(message("tty:/dev/x?baud=fast").find("baud is") != std::string::npos);
    CHECK(message("tty:/dev/x?detach=1").find("unknown option 'detach'") != std::string::npos);
    CHECK(message("tty:").find("no device path") != std::string::npos);
}
