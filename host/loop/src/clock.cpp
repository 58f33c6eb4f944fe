#include "rd/loop/clock.hpp"

#include <chrono>

namespace rd::loop {

std::int64_t WallClock::now_ns() const {
    using namespace std::chrono;
    return duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace rd::loop
