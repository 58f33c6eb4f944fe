#pragma once
// A snapshot as one line of JSON, through the snapshot walk (every field, by its name):
// objects for structs, [x, y] for vectors, null for an absent optional, enums by name.
// For the view and for people reading a replay (`rd replay --json`).
#include <string>

#include "rd/world/snapshot.hpp"

namespace rd::world {

[[nodiscard]] std::string to_json(const Snapshot& snapshot);

}  // namespace rd::world
