#pragma once
// rd robot: simulated robots on the desk (boards/sim, the real firmware on a physical
// model), behind one simulated host modem whose serial port is a HostPort, run in real
// time (or scaled) until stopped. It reports what a bench user wants to see: each robot's
// modem and parameters at start, kicks, changes of the faults the robot reports, and
// optionally a status line per robot every few seconds.
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "faults.hpp"
#include "rd/robot/host_port.hpp"
#include "sim_fleet.hpp"

namespace rd::robot {

struct DeskOptions {
    std::vector<int> ids;  // robot ids, each once
    int team = 0;
    std::uint32_t baud = 115200;
    std::uint16_t host_address = 0;
    std::uint16_t address_base = 1;  // robot N's modem has address base + N
    int retransmissions = 0;
    std::string flash_dir;    // empty: parameters in RAM only
    double speed = 1.0;       // model seconds per wall second; 0: as fast as possible
    double duration_s = 0.0;  // model time; 0: until stopped
    std::uint64_t seed = 1;
    double floor_friction = 0.8;  // wheel rollers on the floor (robot_constants.hpp)
    double battery_V = 15.0;      // open-circuit voltage of the battery
    double loss = 0.0;
    double byte_error = 0.0;
    std::vector<simboard::FaultSpec> faults;
    bool ball_in_mouth = false;   // every robot holds a ball; a kicked one comes back after 1 s
    double status_every_s = 0.0;  // 0: no status lines
    bool quiet = false;           // only the port's line and errors
    bool cable = false;           // one robot, its UART wired to the port (no modem between)
};

// The flash file of one robot in `dir`, and the stem of its image areas' files.
[[nodiscard]] std::string flash_path(const std::string& dir, int team, int id);
[[nodiscard]] std::string image_path(const std::string& dir, int team, int id);

// The robots and the host's modem of a desk, built from the options (faults applied).
class DeskWorld {
   public:
    explicit DeskWorld(const DeskOptions& options);
    DeskWorld(const DeskWorld&) = delete;
    DeskWorld& operator=(const DeskWorld&) = delete;

    void power_on() { fleet_.power_on(); }
    void step_ms(std::uint32_t ms) { fleet_.step_ms(ms); }
    [[nodiscard]] simboard::SimFleet& fleet() { return fleet_; }
    [[nodiscard]] simboard::FutabaModemModel& host_modem() { return *modem_; }
    // What the host's port is wired to: the host's modem, or (cable) the robot's UART.
    [[nodiscard]] simboard::DtePort& host_port() { return *port_; }
    [[nodiscard]] const std::vector<simboard::SimRobot*>& robots() const { return robots_; }
    // The robot with this id, or null.
    [[nodiscard]] simboard::SimRobot* robot(int id) const;

   private:
    simboard::SimFleet fleet_;
    simboard::FutabaModemModel* modem_ = nullptr;
    simboard::DtePort* port_ = nullptr;
    std::vector<simboard::SimRobot*> robots_;
};

// Runs until `stop` is set or the duration has passed; returns the exit code.
int run_desk(const DeskOptions& options, HostPort& port, const std::atomic<bool>& stop, std::FILE* out);

}  // namespace rd::robot
