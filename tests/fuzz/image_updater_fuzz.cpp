// The image updater driven by arbitrary flash frames (begin, data at any offset, commit,
// restart, abort) and ticks, on a flash that may cut the power at any operation.
// Properties beyond "no crash" (ASan/UBSan): the commit mark is only ever on an image
// whose stored bytes match its CRC-32 (it verified before it marked), and what the
// bootloader then runs is an intact image for this board.
#include <cstdlib>
#include <vector>

#include "boot/boot_loader.hpp"
#include "boot/image_updater.hpp"
#include "rd/codec/crc32.hpp"
#include "rd/hal/doubles/fake_image_flash.hpp"

namespace {

constexpr std::uint8_t kBoard = 3;

class Bytes {
   public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    [[nodiscard]] bool empty() const { return at_ >= size_; }
    std::uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() << 8 | u8()); }

   private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

struct NoWait final : rd::fw::FlashIdle {
    void wait() override {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    rd::hal::doubles::FakeImageFlash area({1024, 1024, 2048}, 64, 5);
    rd::hal::doubles::FakeImageFlash running({4096}, 64, 9);
    area.set_busy_polls(2, 1);
    if (in.u8() % 4 == 0)
        area.cut_power_at_operation(1 + in.u8() % 64, rd::hal::doubles::FakeImageFlash::CutDamage::Undefined);
    rd::fw::ImageUpdater u(area);
    if (!u.configure({kBoard, 64, 50})) std::abort();
    std::vector<std::uint8_t> payload(1 + in.u8() * 8u);
    for (auto& b : payload) b = in.u8();
    const rd::codec::ImageHeader good{kBoard, 0x010000, static_cast<std::uint32_t>(payload.size()),
                                      rd::codec::crc32(payload), 0};
    rd::hal::Micros now = 0;
    while (!in.empty()) {
        const std::uint8_t op = in.u8();
        const std::uint16_t session = in.u8() % 3;
        switch (op % 5) {
            case 0: {
                rd::codec::ImageHeader h = good;
                if ((op & 0x80) != 0) h.payload_crc ^= in.u16();  // a header whose CRC the bytes will not match
                if ((op & 0x40) != 0) h.board = in.u8();
                u.begin({0, 0, 1, session, static_cast<std::uint8_t>(1 + in.u8() % 240), h}, (op & 0x20) != 0, now);
                break;
            }
            case 1: {
                const std::uint32_t offset = in.u16() % (payload.size() + 64);
                const std::size_t n = 1 + in.u8() % 240;
                std::vector<std::uint8_t> chunk(n);
                for (std::size_t i = 0; i < n; ++i)
                    chunk[i] = offset + i < payload.size() && (op & 0x80) == 0 ? payload[offset + i] : in.u8();
                u.data({0, 0, session, offset, chunk});
                break;
            }
            case 2: {
                static constexpr rd::codec::FrameType kTypes[] = {
                    rd::codec::FrameType::FlashCommit, rd::codec::FrameType::FlashRestart,
                    rd::codec::FrameType::FlashAbort, rd::codec::FrameType::FlashQuery};
                u.control({kTypes[in.u8() % 4], 0, 0, 1, session}, now);
                break;
            }
            default:
                for (int i = 0, n = 1 + in.u8() % 64; i < n; ++i) {
                    now += 1000;
                    u.step(now);
                    (void)u.restart_due(now);
                }
                break;
        }
    }
    area.power_on();
    // The mark vouches for the bytes.
    rd::fw::SlotImage staged;
    if (rd::fw::read_slot_header(area, kBoard, staged) != rd::hal::FlashStatus::Ok) std::abort();
    if (staged.present) {
        bool committed = false;
        bool intact = false;
        if (rd::fw::read_mark(area, rd::fw::SlotMark::Commit, staged.header, committed) != rd::hal::FlashStatus::Ok)
            std::abort();
        if (rd::fw::check_payload(area, staged.header, intact) != rd::hal::FlashStatus::Ok) std::abort();
        if (committed && !intact) std::abort();
    }
    NoWait idle;
    const auto r = rd::fw::run_bootloader(running, area, {kBoard}, idle);
    if (r.action == rd::fw::BootAction::Installed || r.action == rd::fw::BootAction::Run) {
        bool intact = false;
        if (rd::fw::check_payload(running, r.image, intact) != rd::hal::FlashStatus::Ok || !intact) std::abort();
        if (r.image.board != kBoard) std::abort();
    }
    return 0;
}
