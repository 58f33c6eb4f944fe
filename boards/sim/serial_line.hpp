#pragma once
// One direction of a serial line (8N1 at a baud rate): bytes handed to the sender go
// out one after the other, each taking 10 bit times, and can be read at the far end
// once their stop bit has arrived. The sender's buffer is fixed (allocated once): it
// holds the bytes that have not arrived yet, and refuses what does not fit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rd::simboard {

using Nanos = std::uint64_t;

class SerialLine {
   public:
    SerialLine(std::uint32_t baud, std::size_t capacity);

    // Bytes the sender writes at `now` (after whatever is still on the line); returns
    // how many were taken.
    std::size_t send(std::span<const std::uint8_t> bytes, Nanos now);
    // Bytes that have arrived by `now`, oldest first; returns how many.
    std::size_t receive(std::span<std::uint8_t> out, Nanos now);

    [[nodiscard]] std::size_t free_space() const { return capacity_ - count_; }
    [[nodiscard]] std::size_t in_flight() const { return count_; }
    [[nodiscard]] Nanos byte_ns() const { return byte_ns_; }
    // When the last byte written so far arrives.
    [[nodiscard]] Nanos idle_at() const { return line_free_ns_; }

   private:
    struct Slot {
        Nanos arrives_ns;
        std::uint8_t byte;
    };
    std::vector<Slot> slots_;  // a power of two, at least the capacity
    std::size_t mask_;
    std::size_t capacity_;
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    Nanos byte_ns_;
    Nanos line_free_ns_ = 0;
};

// The far end of a DTE's serial port (a robot's UART, the host's tty): a modem, or a
// cable to another DTE.
class DtePort {
   public:
    virtual std::size_t dte_write(std::span<const std::uint8_t> bytes, Nanos now) = 0;
    virtual std::size_t dte_read(std::span<std::uint8_t> out, Nanos now) = 0;

   protected:
    ~DtePort() = default;
};

// A serial cable between two DTEs (a robot's UART wired to the host, no modem between):
// what one end writes the other reads, each byte taking its time at the baud rate.
class SerialCable {
   public:
    SerialCable(std::uint32_t baud, std::size_t capacity) : to_b_(baud, capacity), to_a_(baud, capacity) {}
    [[nodiscard]] DtePort& end_a() { return a_; }
    [[nodiscard]] DtePort& end_b() { return b_; }

   private:
    class End final : public DtePort {
       public:
        End(SerialLine& out, SerialLine& in) : out_(out), in_(in) {}
        std::size_t dte_write(std::span<const std::uint8_t> bytes, Nanos now) override { return out_.send(bytes, now); }
        std::size_t dte_read(std::span<std::uint8_t> out, Nanos now) override { return in_.receive(out, now); }

       private:
        SerialLine& out_;
        SerialLine& in_;
    };
    SerialLine to_b_;
    SerialLine to_a_;
    End a_{to_b_, to_a_};
    End b_{to_a_, to_b_};
};

}  // namespace rd::simboard
