// Protobuf builds its tables lazily on first use and keeps them: build them before the
// tests, so CppUTest's per-test leak check does not count them (the simulator transports).
#include "grsim_packet.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/CommandLineTestRunner.h>

namespace {

template <typename Message>
void warm_up() {
    Message m;
    (void)m.ParsePartialFromString(m.SerializePartialAsString());
    (void)m.DebugString();
}

}  // namespace

int main(int argc, char** argv) {
    warm_up<rd::proto::grSim_Packet>();
    warm_up<rd::proto::RobotControl>();
    warm_up<rd::proto::RobotControlResponse>();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
