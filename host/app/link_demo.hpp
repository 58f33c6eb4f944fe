#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace rd::app {

struct LinkDemoOptions {
    int frames = 600;  // command frames, sent at rate_hz
    int robots = 6;
    double rate_hz = 60.0;
    double byte_error_probability = 1e-4;
    double packet_loss_probability = 0.01;
    std::uint32_t seed = 1;
    std::uint32_t baud_rate = 115200;
    // A modem's serial port instead of the simulated pair: a tty (e.g. the pty rd robot
    // printed) or HOST:PORT of rd robot --udp. Then `ids` are the robots commanded.
    std::string tty;
    std::string udp;
    std::vector<int> ids;
    int team = 1;        // the frames' team id: [radio] team_id unless --team is given
    bool check = false;  // exit 1 unless telemetry shows the capacitor charging and the wheels following
};

// Runs the host -> robot command link and the robot -> host telemetry link through
// simulated Futaba modems, and prints what arrived. Returns the process exit code:
// non-zero if a corrupted frame was ever accepted.
int run_link_demo(const LinkDemoOptions& options);

// The same over a real modem's serial port (options.tty or options.udp): command frames
// to every robot (broadcast, at options.rate_hz, each after the modem's final reply to
// the one before), telemetry printed as it comes. The frames ask for: charging from the
// start, 1 m/s forward from 1 s to 3.5 s, 3 rad/s from 3.5 s to 4.5 s, then standing still,
// and one frame at 4.8 s a 3 m/s straight kick.
int run_link_demo_on_port(const LinkDemoOptions& options);

}  // namespace rd::app
