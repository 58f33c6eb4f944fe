#pragma once
// The air between Futaba modems on one channel: one transmission at a time (the
// others wait their turn, first come first served), each taking its airtime. A unicast
// packet is acknowledged by the destination (a short ack on the air) and the sender
// hears P0; lost or unanswered it is sent again up to the sender's retransmission
// count, then the sender hears N1. A broadcast (255) goes out retransmissions + 1
// times, each receiver keeps the first copy it gets, and the sender hears P0 at the
// end. A destination whose port buffer is full answers so: the sender hears N3.
//
// Channel faults (seeded): a copy is lost with loss_probability (per receiver); a
// delivered byte is flipped in one bit with byte_error_probability. The FRH's own
// error check is unknown, so corrupted bytes are delivered; the frame CRC catches them.
//
// ASSUMED (no figure reached): airtime = overhead + 8 bits per byte at air_bps; the ack
// takes ack_ns. Two teams use two RadioAirs (their own channels).
#include <cstdint>
#include <vector>

#include "modem_model.hpp"
#include "rng.hpp"

namespace rd::simboard {

struct AirParams {
    std::uint32_t air_bps = 115200;
    Nanos packet_overhead_ns = 500'000;
    Nanos ack_ns = 500'000;
    float loss_probability = 0.0f;
    float byte_error_probability = 0.0f;
    std::uint64_t seed = 1;
};

struct AirStats {
    std::uint64_t transmissions = 0;  // data packets on the air, repeats included
    std::uint64_t copies_lost = 0;
    std::uint64_t bytes_corrupted = 0;
    Nanos busy_ns = 0;  // air time used
};

class RadioAir {
   public:
    explicit RadioAir(const AirParams& params = {});

    // Set-up only (the lists are sized here, never while running). The modems must
    // outlive the air.
    void attach(FutabaModemModel& modem);
    // Polls every modem's port, then runs the air up to `now`.
    void advance(Nanos now);

    // A modem out of range (a cut link): nothing it sends arrives, nothing reaches it.
    void set_out_of_range(const FutabaModemModel& modem, bool out);
    void set_loss_probability(float p) { params_.loss_probability = p; }
    void set_byte_error_probability(float p) { params_.byte_error_probability = p; }
    [[nodiscard]] const AirParams& params() const { return params_; }
    [[nodiscard]] const AirStats& stats() const { return stats_; }
    [[nodiscard]] Nanos airtime_ns(std::size_t message_bytes) const;

   private:
    enum class Phase : std::uint8_t { Idle, Data, Ack };

    void start_next(Nanos at);
    void end_data(Nanos at);
    bool copy_arrives();
    [[nodiscard]] bool in_range(const FutabaModemModel& modem) const;
    bool hand_over(FutabaModemModel& to, Nanos at);

    AirParams params_;
    Rng rng_;
    std::vector<FutabaModemModel*> modems_;
    std::vector<FutabaModemModel*> waiting_;  // senders in the order their commands came
    std::vector<std::uint32_t> last_copy_;    // per modem: the broadcast it last kept
    std::vector<std::uint8_t> out_of_range_;  // per modem
    std::vector<std::uint8_t> scratch_;       // a delivered copy, corrupted
    Phase phase_ = Phase::Idle;
    FutabaModemModel* sender_ = nullptr;
    std::uint8_t attempts_left_ = 0;
    bool destination_full_ = false;
    std::uint32_t send_id_ = 0;
    Nanos phase_ends_ns_ = 0;
    Nanos free_since_ns_ = 0;
    AirStats stats_{};
};

}  // namespace rd::simboard
