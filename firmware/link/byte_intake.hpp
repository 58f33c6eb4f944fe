#pragma once
// The link's byte intake: reads what the UART has (a bounded amount per step, far
// above the modem's rate) into the Futaba modem receiver, which hands whole packets
// and responses to its sink, and ends a partial packet once the line has been idle
// for the modem's idle time (shared codec, futaba_modem.hpp).
#include "rd/codec/futaba_modem.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/uart.hpp"

namespace rd::fw {

class ByteIntake {
   public:
    explicit ByteIntake(hal::Uart& uart) : uart_(uart), receiver_(codec::ModemConfig{}) {}

    // A new receiver for these modem settings (any partial packet is dropped).
    void configure(const codec::ModemConfig& modem) { receiver_ = codec::ModemReceiver(modem); }
    // `modem`: the settings configure() was given.
    void step(hal::Micros now_us, const codec::ModemConfig& modem, codec::ModemSink& sink);

   private:
    hal::Uart& uart_;
    codec::ModemReceiver receiver_;
    hal::Micros last_byte_us_ = 0;
};

}  // namespace rd::fw
