#pragma once
// A replay's (or a simulation's) pause, step and seek, as the view sets them. The loop
// that drives the source asks holding() before each packet and waits while it is true;
// each frame made (a snapshot) is reported with on_frame(), so a step lets exactly one
// frame through and holds again.
#include <optional>

namespace rd::view {

class Playback {
   public:
    explicit Playback(bool paused = false) : paused_(paused) {}

    void pause() {
        paused_ = true;
        steps_ = 0;
    }
    void resume() {
        paused_ = false;
        steps_ = 0;
    }
    // One frame on from a pause (a step while running pauses after the next frame).
    void step() {
        paused_ = true;
        ++steps_;
    }
    void seek(double t_s) { seek_s_ = t_s; }

    [[nodiscard]] bool holding() const { return paused_ && steps_ == 0 && !seek_s_; }
    [[nodiscard]] bool paused() const { return paused_; }
    void on_frame() {
        if (steps_ > 0) --steps_;
    }
    // The place asked for, once.
    [[nodiscard]] std::optional<double> take_seek() {
        const auto s = seek_s_;
        seek_s_.reset();
        return s;
    }

   private:
    bool paused_;
    int steps_ = 0;
    std::optional<double> seek_s_;
};

}  // namespace rd::view
