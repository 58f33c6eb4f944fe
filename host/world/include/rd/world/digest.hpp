#pragma once
// A 64-bit fingerprint of a snapshot (FNV-1a over every field the snapshot walk visits,
// see snapshot_walk.hpp), so replays can be compared run against run without storing
// every snapshot.
#include <cstdint>

#include "rd/world/snapshot.hpp"

namespace rd::world {

[[nodiscard]] std::uint64_t digest(const Snapshot& s, std::uint64_t seed = 0xcbf29ce484222325ull);

}  // namespace rd::world
