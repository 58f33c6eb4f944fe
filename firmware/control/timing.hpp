#pragma once
// The two timing rules every module uses, written once: "has `timeout_ms` passed since
// `since_us`" and "has this condition held, without a break, for `hold_ms`". Both are
// correct across the clock's wrap (hal::elapsed_us).
#include <cstdint>

#include "rd/hal/clock.hpp"

namespace rd::fw {

// True once at least timeout_us has passed since since_us (so a timeout of 0 has
// always passed).
[[nodiscard]] constexpr bool timed_out_us(hal::Micros now_us, hal::Micros since_us, std::uint32_t timeout_us) {
    return hal::elapsed_us(now_us, since_us) >= timeout_us;
}
[[nodiscard]] constexpr bool timed_out(hal::Micros now_us, hal::Micros since_us, std::uint32_t timeout_ms) {
    return timed_out_us(now_us, since_us, timeout_ms * 1000u);
}

// A condition sampled every step, and since when it has held: a stall, a receiver at
// its rail, an emitter gone dark. A step where it does not hold starts it over.
class HeldFor {
   public:
    // This step's sample; true when the condition holds now and has held for at least
    // hold_ms (since the first step of the current run).
    [[nodiscard]] constexpr bool update(bool holds, hal::Micros now_us, std::uint32_t hold_ms) {
        if (!holds) {  // the common case first: nothing to time
            holding_ = false;
            return false;
        }
        if (!holding_) {
            holding_ = true;
            since_us_ = now_us;
        }
        return timed_out(now_us, since_us_, hold_ms);
    }
    [[nodiscard]] constexpr bool holding() const { return holding_; }

   private:
    hal::Micros since_us_ = 0;
    bool holding_ = false;
};

}  // namespace rd::fw
