#pragma once
// proto::GameEvent -> GameEvent.
#include "rd/referee/game_event.hpp"
#include "ssl_gc_game_event.pb.h"

namespace rd::referee::detail {

// nullopt: neither a known oneof case nor a known type (counted by the caller).
[[nodiscard]] std::optional<GameEvent> decode_game_event(const proto::GameEvent& e);
// The inverse, for tests, the simulator and recorded-log tools.
void encode_game_event(const GameEvent& in, proto::GameEvent& out);

}  // namespace rd::referee::detail
