#pragma once
// Record types of our own in SSL log files: what rd sent to its robots and what they
// reported back, recorded beside vision and referee so that a recorded run replays to
// the same commands, byte for byte (host/loop).
//
// The league's types are 0..6 (6: the 2021 index) and grow by one every few years; ours
// start at 1000, far from them. The official tools skip types they do not know, and so
// does our reader's consumer for types it does not use.
//
//   1000  command batch sent. Receive time = when it left the host (host clock). Payload:
//           u8   layout version (1)
//           u8   send status: 0 sent, 1 refused by the transport (the robots did not get it)
//           u64  sequence of the world snapshot the batch answers (big-endian)
//           ...  the command frame exactly as handed to the radio (shared/ codec bytes)
//   1001  telemetry received. Receive time = when it arrived. Payload: the telemetry frame
//         exactly as the radio delivered it (shared/ codec bytes).
//   1002  grSim robot status received (rd on grSim). Receive time = when it arrived.
//         Payload: grSim's Robots_Status exactly as it came.
//   1003  simulation protocol robot feedback received. Receive time = when it arrived.
//         Payload: the RobotControlResponse exactly as it came.
#include "rd/log/log_format.hpp"

namespace rd::log {

inline constexpr MessageType kRdCommandBatch = static_cast<MessageType>(1000);
inline constexpr MessageType kRdTelemetry = static_cast<MessageType>(1001);
inline constexpr MessageType kRdGrsimStatus = static_cast<MessageType>(1002);
inline constexpr MessageType kRdRobotFeedback = static_cast<MessageType>(1003);

}  // namespace rd::log
