#pragma once
// Steering a running match from outside it (rd sim's web view): held, one vision frame at
// a time, its pace, the ball or a robot put somewhere by hand, stopped. The match asks it
// before each simulated millisecond and tells it of each vision frame it delivers. Only
// the pace and the placements touch the match; a match nobody steers is the same match as
// one without a control (a function of its seed), at whatever pace.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rd/sim/field_config.hpp"
#include "rd/vision/types.hpp"

namespace rd::sim {

// The ball, or a robot, put at rest somewhere (the field frame: SSL-Vision's).
struct Placement {
    std::optional<vision::TeamColor> robot_team;  // nullopt: the ball
    std::uint8_t robot_id = 0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    std::optional<double> theta_rad;  // a robot's heading; nullopt: kept
};

class MatchControl {
   public:
    // speed: x real time (0: as fast as possible). while_held is how the match waits while
    // held: it should return within a fraction of a second (rd sim waits for the page's
    // next setting there and applies it).
    MatchControl(const FieldConfig& field, double speed, std::function<void()> while_held);

    void pause();
    void resume();
    // One vision frame on from a pause: the match runs until its next frame has been
    // delivered, then holds (a step while running pauses after the next frame).
    void step();
    void set_speed(double speed);
    // Why not, or "" when taken: a robot the field does not have, a place beyond its walls.
    // The match puts it there before its next millisecond (held: frames go on until one
    // captured after it has arrived, so that the page sees it there).
    [[nodiscard]] std::string place(const Placement& p);
    // The match ends at its next millisecond (Ctrl-C), with the result so far.
    void stop() { stopped_ = true; }

    // The match's side.
    [[nodiscard]] bool holding() const { return paused_ && steps_ == 0 && !stopped_; }
    [[nodiscard]] bool paused() const { return paused_; }
    [[nodiscard]] bool stopped() const { return stopped_; }
    [[nodiscard]] double speed() const { return speed_; }
    void wait_while_held() const { while_held_(); }
    // A vision frame is being delivered (before the teams read it).
    void on_frame() {
        if (steps_ > 0) --steps_;
    }
    [[nodiscard]] std::vector<Placement> take_placements();

   private:
    FieldConfig field_;
    double speed_;
    std::function<void()> while_held_;
    bool paused_ = false;
    bool stopped_ = false;
    int steps_ = 0;
    std::vector<Placement> placements_;
};

}  // namespace rd::sim
