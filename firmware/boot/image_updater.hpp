#pragma once
// The application's half of an update: takes the flashing protocol's frames
// (rd/codec/flash_frames.hpp) for this robot and writes the new image into the inactive
// image area, so the image the robot runs is never touched while it runs:
//
//   FlashBegin   checked before anything is erased (board, size; not while the robot is
//                being driven), then the area's blocks are erased, one per tick.
//   FlashData    stored where it continues what is there, a program unit per tick.
//   FlashCommit  reads everything back (a few hundred bytes per tick), checks the header
//                and the CRC-32, and only then programs the commit mark (image_slot.hpp).
//   FlashRestart once committed: the robot restarts into its bootloader, which installs.
//   FlashAbort   forgets the transfer (nothing was marked, so nothing will be installed).
//
// A power cut or a lost link at any point leaves the running image as it was: until the
// commit mark is written, the bootloader ignores the inactive area. The link hands the
// frames over (team checked, robot in the mask); the robot answers FlashQuery with
// status(). Erase, program and read go through the area's asynchronous interface, so no
// tick waits on the flash.
#include <array>
#include <cstdint>

#include "boot/image_slot.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/hal/clock.hpp"

namespace rd::fw {

struct UpdaterConfig {
    std::uint8_t board = 0;  // images for other boards are refused
    std::uint32_t verify_bytes_per_step = 256;
    std::uint32_t restart_delay_ms = 50;  // after FlashRestart, so what is queued goes out first
};

struct UpdaterCounters {
    std::uint32_t sessions = 0;  // FlashBegin that started a transfer
    std::uint32_t refused = 0;   // FlashBegin refused before erasing
    std::uint32_t chunks_stored = 0;
    std::uint32_t chunks_ignored = 0;  // not the continuation, another session, no room
    std::uint32_t erases = 0;
    std::uint32_t programs = 0;
    std::uint32_t commits = 0;
};

struct UpdaterStatus {
    codec::FlashState state = codec::FlashState::Idle;
    codec::FlashFault fault = codec::FlashFault::None;
    std::uint16_t session = 0;
    codec::ImageHeader image{};  // announced by FlashBegin
    std::uint32_t received = 0;  // payload bytes taken, in order
    UpdaterCounters counters{};
};

class ImageUpdater {
   public:
    explicit ImageUpdater(hal::ImageFlash& inactive) : flash_(inactive) {}

    // False if the area cannot hold images (its layout, image_slot.hpp).
    [[nodiscard]] bool configure(const UpdaterConfig& config);
    // `driven`: the robot takes command frames now (no flashing then).
    void begin(const codec::FlashBegin& frame, bool driven, hal::Micros now_us);
    void data(const codec::FlashData& frame);
    // Commit, restart or abort (a query changes nothing: answer with status()).
    void control(const codec::FlashControl& frame, hal::Micros now_us);
    // Ends the operation under way, if it has, and starts at most one more (or verifies a
    // few hundred bytes).
    void step(hal::Micros now_us);

    // True once, when the robot should restart into its bootloader.
    [[nodiscard]] bool restart_due(hal::Micros now_us);
    // Erasing, receiving or verifying, or an operation not yet ended: step() has work.
    [[nodiscard]] bool working() const;
    [[nodiscard]] const UpdaterStatus& status() const { return status_; }

   private:
    void fail(codec::FlashFault fault);
    void start_next_erase();
    void program_buffered();
    void verify_step();
    [[nodiscard]] bool complete() const;
    [[nodiscard]] bool in_session(std::uint16_t session) const;

    hal::ImageFlash& flash_;
    UpdaterConfig config_{};
    SlotLayout layout_{};
    UpdaterStatus status_{};
    bool configured_ = false;
    bool op_pending_ = false;
    // Erasing: the blocks over the image, then those of the marks.
    std::uint32_t erase_at_ = 0;
    std::uint32_t image_end_ = 0;
    std::uint8_t marks_left_ = 0;
    // Receiving: bytes not programmed yet, starting at area offset write_at_.
    std::array<std::uint8_t, kMaxImageUnit + codec::kMaxFlashChunkBytes> buffer_{};
    std::uint32_t buffered_ = 0;
    std::uint32_t write_at_ = 0;
    // Verifying.
    bool header_checked_ = false;
    bool mark_written_ = false;
    PayloadCheck check_{};
    hal::Micros restart_at_us_ = 0;
};

}  // namespace rd::fw
