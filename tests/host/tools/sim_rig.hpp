#pragma once
// rd bench's and rd flash's logic against simulated robots in this process, stepped in
// model time: the desk's robots (the real firmware on the physical model, behind the
// simulated modems and air) on a SteppedSimPort, the host's ModemRadio on top, and a
// Station whose clock is model time. Fast and deterministic.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "rd/bench/bench.hpp"
#include "rd/flash/flasher.hpp"
#include "rd/radio/cable_radio.hpp"
#include "rd/radio/modem_radio.hpp"
#include "rd/robot/sim_port.hpp"

namespace rd::test {

class CaptureOutput final : public bench::Output, public flash::FlashOutput {
   public:
    void line(const std::string& text) override { lines.push_back(text); }
    void live(const std::string& text) override { lives.push_back(text); }
    void progress(double fraction, const std::string& text) override {
        fractions.push_back(fraction);
        lives.push_back(text);
    }
    [[nodiscard]] bool said(const std::string& part) const {
        for (const auto& l : lines)
            if (l.find(part) != std::string::npos) return true;
        return false;
    }
    [[nodiscard]] std::string all() const {
        std::string s;
        for (const auto& l : lines) s += l + "\n";
        return s;
    }
    std::vector<std::string> lines;
    std::vector<std::string> lives;
    std::vector<double> fractions;
};

struct SimRig {
    explicit SimRig(const robot::DeskOptions& options) {
        auto p = std::make_unique<robot::SteppedSimPort>(options);
        port = p.get();
        if (options.cable) {
            radio = std::make_unique<radio::CableRadio>(std::move(p), options.baud);
        } else {
            radio = std::make_unique<radio::ModemRadio>(std::move(p), radio::ModemRadioConfig{});
        }
        station = std::make_unique<radio::Station>(*radio, static_cast<std::uint8_t>(options.team),
                                                   [this] { return port->now_ns(); });
    }
    [[nodiscard]] simboard::SimRobot& robot(int id) const { return *port->world().robot(id); }

    robot::SteppedSimPort* port = nullptr;
    std::unique_ptr<radio::Radio> radio;
    std::unique_ptr<radio::Station> station;
    CaptureOutput out;
    std::atomic<bool> stop{false};
};

inline robot::DeskOptions desk(std::vector<int> ids, int team = 0) {
    robot::DeskOptions o;
    o.ids = std::move(ids);
    o.team = team;
    return o;
}

}  // namespace rd::test
