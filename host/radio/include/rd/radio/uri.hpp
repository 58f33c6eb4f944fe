#pragma once
// Where the radio is, as every subcommand's --radio option names it:
//
//   tty:PATH[?baud=N]                 the Futaba modem on a serial port (or pty:PATH, the
//                                     pseudo-terminal rd robot prints)
//   usb:VID:PID[:SERIAL][?baud=N&chip=ftdi|cp210x|cdc-acm&detach=1&interface=N]
//                                     the modem through a USB-serial bridge, by libusb
//   udp:HOST:PORT                     rd robot --udp's port
//   sim:ID[,ID...][?team=N&speed=X&seed=N]
//                                     simulated robots in this process (rd robot's desk)
//   grsim:[HOST[:PORT]][?team=yellow|blue&chip-angle=DEG&status-port=N]
//                                     another simulator's robots by grSim's command
//                                     protocol (default 127.0.0.1:20011); its robot
//                                     status is read on UDP status-port (default 30011
//                                     blue, 30012 yellow, as grSim sends it; 0: not read)
//   simctl:[HOST[:PORT]][?team=yellow|blue&chip-angle=DEG]
//                                     ... by the SSL simulation protocol's robot control
//                                     (default 127.0.0.1, port 10301 blue / 10302 yellow)
//
// grsim and simctl: team is the colour the robots play (rd perceive fills in [team]
// color when it is not given); chip-angle is the launch angle a chip is sent at
// (default 63.4 deg, our robots' chip). The options below do not apply to them.
//
// Options every kind takes: baud (the modem's serial speed, 8N1; default 115200),
// cable=1 (the port is wired to one robot's UART, not to a modem: the host plays the
// robot's modem, cable_radio.hpp), address-base=N (robot N's modem address until its telemetry says, default 1),
// reply-ms=N (how long to wait for the modem's final reply, default 1000).
// VID and PID are four hex digits each.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rd/result.hpp"

namespace rd::radio {

enum class UriKind : std::uint8_t { Tty, Usb, Udp, Sim, Grsim, SimControl };

inline constexpr double kDefaultChipAngle_deg = 63.43494882;  // atan(2): 1 m high over 2 m

struct RadioUri {
    UriKind kind = UriKind::Tty;
    std::string text;  // as given
    // tty
    std::string path;
    // usb
    std::uint16_t vid = 0;
    std::uint16_t pid = 0;
    std::optional<std::string> serial;
    std::string chip;  // empty: from the vendor id
    bool detach = false;
    int interface = 0;
    // udp
    std::string host;
    std::uint16_t port = 0;
    // sim
    std::vector<int> sim_ids;
    int sim_team = 0;
    double sim_speed = 1.0;
    std::uint64_t sim_seed = 1;
    // grsim, simctl (host and port above)
    std::optional<bool> yellow;
    double chip_angle_deg = kDefaultChipAngle_deg;
    std::optional<std::uint16_t> status_port;  // grsim; nullopt: grSim's for the team
    // every kind
    std::uint32_t baud = 115200;
    bool cable = false;
    std::uint16_t address_base = 1;
    int reply_ms = 1000;
};

enum class UriError : std::uint8_t { Syntax };

[[nodiscard]] Result<RadioUri, UriError> parse_radio_uri(std::string_view text);

}  // namespace rd::radio
