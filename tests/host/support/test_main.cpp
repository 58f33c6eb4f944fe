// Runner for the host perception suites. Protobuf builds its descriptor tables lazily
// on first use and keeps them for the process lifetime; CppUTest's per-test leak check
// would report that as a leak in whichever test parsed first. So: build them here.
#include "grsim_packet.pb.h"
#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_legacy.pb.h"

#include "proto_warm_up.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/CommandLineTestRunner.h>

int main(int argc, char** argv) {
    rd::test::proto_warm_up<rd::proto::SSL_WrapperPacket>();
    rd::test::proto_warm_up<rd::proto::legacy::SSL_WrapperPacket>();
    rd::test::proto_warm_up<rd::proto::Referee>();
    // The simulator's control ports (grSim, the SSL simulation protocol).
    rd::test::proto_warm_up<rd::proto::grSim_Packet>();
    rd::test::proto_warm_up<rd::proto::RobotControl>();
    rd::test::proto_warm_up<rd::proto::RobotControlResponse>();
    rd::test::proto_warm_up<rd::proto::SimulatorCommand>();
    rd::test::proto_warm_up<rd::proto::SimulatorResponse>();
    // The game-event decoder reads every event message through reflection, whose
    // tables are lazy too: touch each one (and the Vector2 inside) once.
    const auto* oneof = rd::proto::GameEvent::descriptor()->FindOneofByName("event");
    for (int i = 0; i < oneof->field_count(); ++i) {
        rd::proto::GameEvent e;
        auto* body = e.GetReflection()->MutableMessage(&e, oneof->field(i));
        for (int k = 0; k < body->GetDescriptor()->field_count(); ++k) {
            const auto* f = body->GetDescriptor()->field(k);
            (void)body->GetDescriptor()->FindFieldByName(f->name());
            if (f->type() == google::protobuf::FieldDescriptor::TYPE_MESSAGE && !f->is_repeated()) {
                (void)body->GetReflection()->MutableMessage(body, f);
            }
        }
        (void)e.DebugString();
    }
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
