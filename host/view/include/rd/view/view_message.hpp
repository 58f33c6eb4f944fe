#pragma once
// The message a page gets per frame: one line of JSON,
//   {"snapshot": {...}, "decision": {"commands": [...], "debug": {...}} | null, "status": {...},
//    "timeline": {...} | null}
// written by the snapshot walk (world/snapshot_walk.hpp) and its JSON writer, with the
// decision's and the status's field lists beside the snapshot's: every field by its name,
// none missed (a member added to a struct without its name here does not compile).
#include <string>

#include "rd/view/view_frame.hpp"

namespace rd::view {

[[nodiscard]] std::string to_message(const ViewFrame& frame);

}  // namespace rd::view
