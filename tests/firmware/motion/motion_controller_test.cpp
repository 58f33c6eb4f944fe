#include "motion/motion_controller.hpp"

#include <CppUTest/TestHarness.h>

#include <cmath>

#include "rd/hal/doubles/fake_motors.hpp"
#include "support/wheel_plant.hpp"

using rd::fw::MotionConfig;
using rd::fw::MotionController;

TEST_GROUP(MotionController) {
    rd::hal::doubles::FakeWheelMotors motors;
    std::array<rd::fw::test::MotorPlant, 4> plants{};
    MotionConfig config{};
    MotionController motion{motors};
    rd::hal::Micros now = 0;

    void setup() override { CHECK(motion.configure(config)); }
    void run_ms(int ms) {
        for (int i = 0; i < ms; ++i) {
            now += 1000;
            for (std::size_t w = 0; w < 4; ++w) motors.counts_[w] = plants[w].advance(motors.duty_[w], 0.001f);
            motion.step(now);
        }
    }
};

TEST(MotionController, AccelerationIsLimited) {
    motion.set_target({2.0f, 0.0f, 0.0f});
    run_ms(100);
    DOUBLES_EQUAL(0.3, motion.status().setpoint.vx_mps, 0.005);  // 3 m/s² × 0.1 s
    run_ms(700);
    DOUBLES_EQUAL(2.0, motion.status().setpoint.vx_mps, 1e-4);
}

TEST(MotionController, ClosedLoopTracksTheSetpoint) {
    motion.set_target({1.0f, 0.5f, 2.0f});
    run_ms(1500);
    const auto m = motion.status().measured;
    DOUBLES_EQUAL(1.0, m.vx_mps, 0.02);
    DOUBLES_EQUAL(0.5, m.vy_mps, 0.02);
    DOUBLES_EQUAL(2.0, m.omega_radps, 0.05);
}

// The host asks for 1 m/s over the floor along x while the robot spins at 6 rad/s: every
// 16 ms it writes that velocity in the body's frame at the middle of the coming period.
// The body's motion over the floor, from its measured wheels, must keep that direction.
TEST(MotionController, DrivingWhileSpinningKeepsTheDirectionOverTheFloor) {
    const double omega = 6.0;
    const double period_s = 0.016;
    double heading = 0.0;
    double sum_x = 0.0, sum_y = 0.0;
    for (int ms = 0; ms < 1500; ++ms) {
        if (ms % 16 == 0) {
            const double mid = heading + 0.5 * omega * period_s;
            motion.set_target(
                {static_cast<float>(std::cos(mid)), static_cast<float>(-std::sin(mid)), static_cast<float>(omega)});
        }
        run_ms(1);
        const auto m = motion.status().measured;
        heading += m.omega_radps * 0.001;
        if (ms >= 1000) {
            sum_x += std::cos(heading) * m.vx_mps - std::sin(heading) * m.vy_mps;
            sum_y += std::sin(heading) * m.vx_mps + std::cos(heading) * m.vy_mps;
        }
    }
    // 1.11 rad before the setpoint turned with the body; what is left (0.13) is the wheel
    // loops' lag, turned by the spin.
    DOUBLES_EQUAL(0.0, std::atan2(sum_y, sum_x), 0.15);
    DOUBLES_EQUAL(1.0, std::hypot(sum_x, sum_y) / 500.0, 0.1);
}

TEST(MotionController, SaturationScalesTheWholeCommandAndKeepsDirection) {
    motion.set_target({4.0f, 4.0f, 0.0f});  // far beyond what the motors can do
    run_ms(3000);
    const auto& s = motion.status();
    CHECK(s.saturated);
    DOUBLES_EQUAL(1.0, s.setpoint.vy_mps / s.setpoint.vx_mps, 1e-3);
    DOUBLES_EQUAL(0.0, s.setpoint.omega_radps, 1e-4);
    float worst = 0.0f;
    for (float d : s.duty) worst = std::max(worst, std::fabs(d));
    CHECK(worst <= 1.0f + 1e-6f);
    CHECK(worst > 0.95f);
    // The robot really moves diagonally.
    DOUBLES_EQUAL(1.0, s.measured.vy_mps / s.measured.vx_mps, 0.03);
}

TEST(MotionController, EncoderWrapGivesTheRightSpeed) {
    for (auto& p : plants) p.angle_counts = 65000.0;  // start just below the wrap
    motors.counts_.fill(65000);
    motion.step(now);
    motion.set_target({0.0f, 0.0f, 3.0f});
    run_ms(1000);  // thousands of counts: the counters wrap several times
    DOUBLES_EQUAL(3.0, motion.status().measured.omega_radps, 0.05);
}

TEST(MotionController, BrakeStopsAtTheBoundedDeceleration) {
    motion.set_target({2.0f, 0.0f, 0.0f});
    run_ms(1000);
    motion.brake();
    run_ms(250);
    DOUBLES_EQUAL(1.0, motion.status().setpoint.vx_mps, 0.01);  // 4 m/s² × 0.25 s off 2 m/s
    run_ms(252);  // (+2 ticks: 500 float steps of 4 mm/s leave a few µm/s)
    DOUBLES_EQUAL(0.0, motion.status().setpoint.vx_mps, 0.0);
    CHECK(motion.status().braking);
}

TEST(MotionController, StalledWheelIsReportedAndNotDriven) {
    plants[2].stuck = true;
    motion.set_target({0.0f, 0.0f, 10.0f});
    run_ms(400);
    CHECK_FALSE(motion.status().wheel_fault);
    run_ms(1000);
    CHECK(motion.status().wheel_fault);
    LONGS_EQUAL(0x4, motion.status().stalled_wheels);
    DOUBLES_EQUAL(0.0, motors.duty_[2], 0.0);
    motion.set_target({});
    run_ms(1500);
    CHECK_FALSE(motion.status().wheel_fault);
}

TEST(MotionController, TargetIsClampedToTheSpeedLimits) {
    motion.set_target({100.0f, -100.0f, 100.0f});
    DOUBLES_EQUAL(4.0, motion.status().target.vx_mps, 0.0);
    DOUBLES_EQUAL(-4.0, motion.status().target.vy_mps, 0.0);
    DOUBLES_EQUAL(20.0, motion.status().target.omega_radps, 0.0);
}

TEST(MotionController, BadConfigurationIsRefused) {
    MotionConfig bad{};
    bad.gear_motor_per_wheel = 0.0f;
    CHECK_FALSE(motion.configure(bad));
}
