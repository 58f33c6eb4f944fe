#pragma once
// The host's clock, driven by whoever runs the loop: the wall clock live, the log's
// receive times in replay, simulated time in the simulator. Nanoseconds; live and in
// SSL logs they count from the Unix epoch.
#include <cstdint>

namespace rd::loop {

class Clock {
   public:
    virtual ~Clock() = default;
    [[nodiscard]] virtual std::int64_t now_ns() const = 0;
};

class WallClock final : public Clock {
   public:
    [[nodiscard]] std::int64_t now_ns() const override;
};

// Moves only when told: replay sets it to each record's time, the simulator to its own.
class ManualClock final : public Clock {
   public:
    explicit ManualClock(std::int64_t start_ns = 0) : now_ns_(start_ns) {}
    [[nodiscard]] std::int64_t now_ns() const override { return now_ns_; }
    void set(std::int64_t ns) { now_ns_ = ns; }
    void advance(std::int64_t ns) { now_ns_ += ns; }

   private:
    std::int64_t now_ns_;
};

}  // namespace rd::loop
