#pragma once
// A radio run by a thread of its own, for the live host loop: the loop hands each batch's
// command frame over (the newest waiting one wins, as on the modem), and the frames the
// robots send come out through a callback, stamped with the caller's clock (the loop's
// clock, so telemetry and vision share one time). Transport errors and notices (a USB
// modem unplugged, back) are kept for the caller to print. Stops when destroyed.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "rd/radio/radio.hpp"

namespace rd::radio {

class RadioThread {
   public:
    using OnFrame = std::function<void(const ReceivedFrame&)>;
    using NowNs = std::function<std::int64_t()>;

    RadioThread(std::unique_ptr<Radio> radio, NowNs now, OnFrame on_frame);
    ~RadioThread();
    RadioThread(const RadioThread&) = delete;
    RadioThread& operator=(const RadioThread&) = delete;

    // Thread-safe; returns at once.
    void send_command(std::span<const std::uint8_t> frame);
    // The radio's, with the commands replaced here before the radio saw them in `replaced`.
    [[nodiscard]] RadioStats stats() const;
    [[nodiscard]] std::vector<std::string> take_notices();
    // False while the transport fails (the last poll's error), e.g. a USB modem unplugged.
    [[nodiscard]] bool transport_up() const;
    [[nodiscard]] std::string describe() const { return describe_; }

   private:
    void run();

    std::unique_ptr<Radio> radio_;
    NowNs now_;
    OnFrame on_frame_;
    std::string describe_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<std::vector<std::uint8_t>> command_;  // waiting for the radio thread
    std::uint64_t overwritten_ = 0;                     // commands a newer one replaced before the thread took them
    std::vector<std::string> notices_;
    std::string last_error_;
    RadioStats stats_{};
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

}  // namespace rd::radio
