#pragma once
// Restarting the robot from the firmware: after an update, into the bootloader. The
// board resets the CPU (gen5 at once; a model board when the tick has ended); the
// bootloader runs first, as after power-on, and the watchdog-reset flag stays clear.
namespace rd::hal {

class SystemReset {
   public:
    virtual void restart() = 0;

   protected:
    ~SystemReset() = default;
};

}  // namespace rd::hal
