#pragma once
// Clock and watchdog doubles (the parameter flash: fake_param_flash.hpp).
#include "rd/hal/clock.hpp"
#include "rd/hal/watchdog.hpp"

namespace rd::hal::doubles {

// Time moves only when the test (or wait_tick) advances it.
class FakeClock final : public Clock {
   public:
    Micros now_us() override { return now_; }
    Micros wait_tick() override {
        now_ = static_cast<Micros>(now_ + tick_us_);
        return now_;
    }

    Micros now_ = 0;
    Micros tick_us_ = 1000;
};

class FakeWatchdog final : public Watchdog {
   public:
    void feed() override { ++feeds_; }
    bool caused_last_reset() override { return watchdog_reset_; }

    unsigned feeds_ = 0;
    bool watchdog_reset_ = false;
};

}  // namespace rd::hal::doubles
