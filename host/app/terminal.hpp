#pragma once
// Output for the interactive tools (rd bench, rd flash): whole lines, and a live line
// rewritten in place when stdout is a terminal (elsewhere printed as a line at most
// every half second, and the last one before the next whole line). Ctrl-C sets stop().
#include <atomic>
#include <chrono>
#include <string>

#include "rd/bench/bench.hpp"
#include "rd/flash/flasher.hpp"

namespace rd::app {

class Terminal final : public bench::Output, public flash::FlashOutput {
   public:
    Terminal();
    void line(const std::string& text) override;
    void live(const std::string& text) override;
    void progress(double fraction, const std::string& text) override;

   private:
    void flush_live();

    bool tty_;
    bool live_shown_ = false;  // a live line is on the screen without its newline
    std::string pending_;      // not a tty: the newest live line not printed yet
    std::chrono::steady_clock::time_point last_live_{};
};

// Stops the tools cleanly on SIGINT / SIGTERM.
const std::atomic<bool>& install_stop_signals();

}  // namespace rd::app
