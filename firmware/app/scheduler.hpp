#pragma once
// A fixed table of periodic tasks on the 1 kHz tick. It answers two questions: is
// a task due now, and has every task run recently enough (the condition for feeding
// the watchdog). A late tick, one that comes after a task has missed its slot, makes
// the second answer false.
#include <array>
#include <cstddef>
#include <cstdint>

#include "rd/hal/clock.hpp"

namespace rd::fw {

template <std::size_t N>
class Scheduler {
   public:
    // A task is due once its period, less half a tick of jitter, has passed. It is on
    // time while it has waited no longer than its period plus its slack.
    void configure(const std::array<std::uint32_t, N>& periods_us, const std::array<std::uint32_t, N>& slack_us,
                   std::uint32_t tick_us, hal::Micros now_us) {
        periods_us_ = periods_us;
        slack_us_ = slack_us;
        tick_us_ = tick_us;
        for (auto& t : last_run_us_) t = now_us;
        for (auto& r : has_run_) r = false;
    }

    // A new period for one task while running (a parameter write): the task is due at
    // once and counts as on time, as after configure.
    void set_period(std::size_t task, std::uint32_t period_us, std::uint32_t slack_us, hal::Micros now_us) {
        periods_us_[task] = period_us;
        slack_us_[task] = slack_us;
        last_run_us_[task] = now_us;
        has_run_[task] = false;
    }

    [[nodiscard]] bool due(std::size_t task, hal::Micros now_us) const {
        return !has_run_[task] || hal::elapsed_us(now_us, last_run_us_[task]) + tick_us_ / 2 >= periods_us_[task];
    }
    void ran(std::size_t task, hal::Micros now_us) {
        last_run_us_[task] = now_us;
        has_run_[task] = true;
    }
    // Asked before a tick's tasks run: true when no task has waited longer than its
    // period plus its slack (since its last run, or since configure).
    [[nodiscard]] bool all_on_time(hal::Micros now_us) const {
        for (std::size_t i = 0; i < N; ++i) {
            if (hal::elapsed_us(now_us, last_run_us_[i]) > periods_us_[i] + slack_us_[i]) return false;
        }
        return true;
    }

   private:
    std::array<std::uint32_t, N> periods_us_{};
    std::array<std::uint32_t, N> slack_us_{};
    std::array<hal::Micros, N> last_run_us_{};
    std::array<bool, N> has_run_{};
    std::uint32_t tick_us_ = 1000;
};

}  // namespace rd::fw
