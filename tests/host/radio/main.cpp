// Protobuf builds its tables lazily on first use and keeps them: build them before the
// tests, so CppUTest's per-test leak check does not count them (the simulator transports).
#include "grsim_packet.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

#include "proto_warm_up.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
    rd::test::proto_warm_up<rd::proto::grSim_Packet>();
    rd::test::proto_warm_up<rd::proto::RobotControl>();
    rd::test::proto_warm_up<rd::proto::RobotControlResponse>();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
