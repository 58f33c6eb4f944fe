// Valid messages for the simulator's control-port fuzzers to start from, built by field
// number (tests/host/support/wire.hpp): grSim commands and replacement, and (behind the
// fuzzer's selector byte) RobotControl and SimulatorCommand; and what the simulators send
// back about a team's robots (grSim's Robots_Status, RobotControlResponse, behind the
// feedback fuzzer's selector byte).
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "wire.hpp"

namespace {

using rd::testkit::Wire;

bool write(const std::string& path, const std::vector<std::uint8_t>& bytes, int selector = -1) {
    std::ofstream f(path, std::ios::binary);
    if (selector >= 0) f.put(static_cast<char>(selector));
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(f);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s GRSIM_CORPUS SIM_PROTOCOL_CORPUS SIMULATOR_FEEDBACK_CORPUS\n", argv[0]);
        return 2;
    }
    const std::string grsim = argv[1];
    const std::string sim = argv[2];
    const std::string feedback = argv[3];
    Wire robot;
    robot.varint(1, 3).f32(2, 2.0f).f32(3, 1.0f).f32(4, 1.0f).f32(5, -0.5f).f32(6, 2.0f).boolean(7, true).boolean(8,
                                                                                                                  true);
    robot.f32(9, 1.0f).f32(10, 2.0f).f32(11, 3.0f).f32(12, 4.0f);
    Wire commands;
    commands.f64(1, 1.5).boolean(2, true).message(3, robot);
    Wire ball;
    ball.f64(1, 1.0).f64(2, -1.0).f64(3, 0.5).f64(4, 0.0);
    Wire placed;
    placed.f64(1, 0.5).f64(2, 0.5).f64(3, 90.0).varint(4, 2).boolean(5, false).boolean(6, true);
    Wire replacement;
    replacement.message(1, ball).message(2, placed);
    bool ok = write(grsim + "/seed_commands.bin", Wire().message(1, commands).bytes());
    ok = write(grsim + "/seed_replacement.bin", Wire().message(2, replacement).bytes()) && ok;

    Wire local;
    local.f32(1, 1.0f).f32(2, 0.5f).f32(3, -1.0f);
    Wire wheels;
    wheels.f32(1, 0.1f).f32(2, 0.2f).f32(3, 0.3f).f32(4, 0.4f);
    Wire global;
    global.f32(1, 1.0f).f32(2, 2.0f).f32(3, 0.5f);
    Wire a;
    a.varint(1, 1).message(2, Wire().message(2, local)).f32(3, 3.0f).f32(4, 45.0f).f32(5, 1000.0f);
    Wire b;
    b.varint(1, 2).message(2, Wire().message(1, wheels));
    Wire c;
    c.varint(1, 4).message(2, Wire().message(3, global));
    ok = write(sim + "/seed_robot_control.bin", Wire().message(1, a).message(1, b).message(1, c).bytes(), 0) && ok;
    Wire id;
    id.varint(1, 3).varint(2, 2);
    Wire teleport;
    teleport.message(1, id).f32(2, 1.0f).f32(3, -1.0f).f32(4, 0.5f).f32(5, 0.1f).boolean(8, true);
    Wire to;
    to.f32(1, 0.0f).f32(2, 1.0f).f32(3, 0.1f).f32(4, 1.0f).boolean(7, true).boolean(8, true).boolean(9, true);
    Wire control;
    control.message(1, to).message(2, teleport).f32(3, 2.0f);
    Wire config;
    config.varint(4, 10020).message(3, Wire());
    ok = write(sim + "/seed_simulator_command.bin", Wire().message(1, control).message(2, config).bytes(), 2) && ok;

    const auto status = [](std::uint64_t id, bool infrared, bool flat, bool chip) {
        return Wire().varint(1, id).boolean(2, infrared).boolean(3, flat).boolean(4, chip);
    };
    ok = write(feedback + "/seed_robots_status.bin",
               Wire().message(1, status(2, true, false, false)).message(1, status(5, false, false, true)).bytes(), 0) &&
         ok;
    Wire response;
    response.message(1, Wire().string(1, "UNKNOWN_ROBOT").string(2, "robot 9"))
        .message(2, Wire().varint(1, 1).boolean(2, true))
        .message(2, Wire().varint(1, 4));
    ok = write(feedback + "/seed_robot_control_response.bin", response.bytes(), 1) && ok;
    return ok ? 0 : 1;
}
