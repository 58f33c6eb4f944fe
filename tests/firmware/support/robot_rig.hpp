#pragma once
// Every HAL double behind one Robot, with motor plants so the wheels really turn.
#include <array>

#include "app/main_loop.hpp"
#include "app/robot.hpp"
#include "rd/hal/doubles/fake_analog.hpp"
#include "rd/hal/doubles/fake_image_flash.hpp"
#include "rd/hal/doubles/fake_ir_pairs.hpp"
#include "rd/hal/doubles/fake_kicker_io.hpp"
#include "rd/hal/doubles/fake_motors.hpp"
#include "rd/hal/doubles/fake_param_flash.hpp"
#include "rd/hal/doubles/fake_system.hpp"
#include "rd/hal/doubles/fake_uart.hpp"
#include "support/radio.hpp"
#include "support/wheel_plant.hpp"

namespace rd::fw::test {

// The image a rig's robot runs: board sim, version 1.0.0.
inline constexpr RunningImage kRigImage{3, 0x010000};

struct RobotRig {
    hal::doubles::FakeWheelMotors wheels;
    hal::doubles::FakeDribblerMotor dribbler;
    hal::doubles::FakeIrPairs ir;
    hal::doubles::FakeAnalogInputs analog;
    hal::doubles::FakeBooster booster;
    hal::doubles::FakeSolenoids solenoids;
    hal::doubles::FakeUart uart;
    hal::doubles::FakeClock clock;
    hal::doubles::FakeWatchdog watchdog;
    std::array<MotorPlant, 4> plants{};
    hal::doubles::FakeParamFlash own_flash;
    hal::doubles::FakeParamFlash& param_flash;  // own_flash, or one shared with an earlier rig (a restart)
    // The inactive image area: four 4 KiB blocks, 64-byte program units.
    hal::doubles::FakeImageFlash image_flash{{4096, 4096, 4096, 4096}, 64};
    hal::doubles::FakeSystemReset reset;
    Robot robot{RobotHal{wheels, dribbler, ir, analog, booster, solenoids, uart, param_flash, image_flash, reset}};
    std::uint16_t sequence = 0;
    // What start-up made of the parameter flash (over a default configuration).
    bool storage_configured = false;
    ParamBoot boot = ParamBoot::FlashError;
    RobotConfig loaded{};

    RobotRig() : RobotRig(own_flash) {}
    explicit RobotRig(hal::doubles::FakeParamFlash& flash) : param_flash(flash) {
        robot.set_running_image(kRigImage);
        storage_configured = robot.configure_storage({});
        boot = robot.load_params(loaded);
    }

    // Advances the plants by one tick, then runs one main-loop pass.
    bool tick() {
        for (std::size_t w = 0; w < 4; ++w) wheels.counts_[w] = plants[w].advance(wheels.duty_[w], 0.001f);
        return run_one_tick(robot, clock, watchdog);
    }
    void send(const codec::RobotCommand& c, std::uint8_t team) {
        (void)uart.receive(rbn_wrap(command_bytes(one_robot_frame(team, ++sequence, c))));
    }
    // Any frame's bytes, as the modem hands them over.
    void send_frame(const std::vector<std::uint8_t>& frame) { (void)uart.receive(rbn_wrap(frame)); }
    // The modem's "P0": the last packet was accepted (lets the next one go out).
    void modem_ack() {
        const std::uint8_t ok[] = {'P', '0', '\r', '\n'};
        (void)uart.receive(ok);
    }
};

}  // namespace rd::fw::test
