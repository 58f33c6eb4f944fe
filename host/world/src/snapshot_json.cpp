#include "rd/world/snapshot_json.hpp"

#include "rd/world/json_writer.hpp"
#include "rd/world/snapshot_walk.hpp"

namespace rd::world {

std::string to_json(const Snapshot& snapshot) {
    JsonWriter v(8192);  // a busy 2 x 11 match is about 7 kB
    walk(v, snapshot);
    return v.take();
}

}  // namespace rd::world
