#include "terminal.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace rd::app {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop.store(true); }

constexpr auto kLiveEvery = std::chrono::milliseconds(500);
constexpr int kBarWidth = 30;

}  // namespace

const std::atomic<bool>& install_stop_signals() {
    struct sigaction action {};
    action.sa_handler = on_stop;
    sigemptyset(&action.sa_mask);
    (void)sigaction(SIGINT, &action, nullptr);
    (void)sigaction(SIGTERM, &action, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
    return g_stop;
}

Terminal::Terminal() : tty_(::isatty(STDOUT_FILENO) == 1) {}

void Terminal::flush_live() {
    if (!pending_.empty()) {
        fmt::print("{}\n", pending_);
        pending_.clear();
    }
}

void Terminal::line(const std::string& text) {
    if (tty_) {
        if (live_shown_) {
            fmt::print("\n");
            live_shown_ = false;
        }
        if (!text.empty()) fmt::print("{}\n", text);
    } else {
        flush_live();
        if (!text.empty()) fmt::print("{}\n", text);
    }
    std::fflush(stdout);
}

void Terminal::live(const std::string& text) {
    if (tty_) {
        fmt::print("\r\033[2K{}", text);
        live_shown_ = true;
    } else {
        const auto now = std::chrono::steady_clock::now();
        pending_ = text;
        if (now - last_live_ >= kLiveEvery) {
            last_live_ = now;
            flush_live();
        }
    }
    std::fflush(stdout);
}

void Terminal::progress(double fraction, const std::string& text) {
    const int filled = static_cast<int>(fraction * kBarWidth + 0.5);
    live(fmt::format("[{}{}] {:3.0f}% {}", std::string(static_cast<std::size_t>(filled), '#'),
                     std::string(static_cast<std::size_t>(kBarWidth - filled), '.'), fraction * 100.0, text));
}

}  // namespace rd::app
