#pragma once
// rd flash: one image onto one robot or all of them over the radio, with the flashing
// protocol (rd/codec/flash_frames.hpp):
//
//   1. every robot is asked its board and running version (--all: whoever answers a
//      broadcast query); an image for another board is refused for that robot before
//      anything is erased;
//   2. FlashBegin (broadcast, to the robots taking part), then each is asked until it
//      has erased its inactive area;
//   3. the payload goes out broadcast, a window of chunks at a time from the lowest
//      robot's position, and each robot is asked how far it got (per-robot acks; the
//      resends start where the slowest is);
//   4. FlashCommit: each robot verifies the CRC-32 and marks the image bootable;
//   5. FlashRestart: each restarts, its bootloader installs, and it is asked again until
//      it reports the new version.
// A robot that restarts in the middle (its power cut) is seen by its answer (another
// session, the old version) and started over, a few times at most; one that stops
// answering is given up (its old image keeps running). Either way the others go on.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rd/flash/image_file.hpp"
#include "rd/radio/station.hpp"

namespace rd::flash {

struct FlashConfig {
    std::vector<std::uint8_t> robots;  // the robots to flash; empty: every robot that answers (--all)
    std::uint8_t chunk_bytes = 240;
    int window_chunks = 16;                 // chunks sent between two rounds of queries
    double discover_s = 1.0;                // --all: how long to listen for answers
    double silence_s = 5.0;                 // a robot that answers nothing for this long is given up
    double erase_limit_s = 15.0;            // and one still erasing after this
    double restart_limit_s = 10.0;          // to come back with the new version
    int max_restarts = 3;                   // starts over after a robot restarted mid-flash
    std::uint32_t abandon_after_bytes = 0;  // > 0: stop sending there, as a lost link would (for tests)
    std::uint16_t session = 0;              // 0: chosen from the clock
};

struct RobotOutcome {
    std::uint8_t robot = 0;
    std::uint8_t board = 0;
    std::uint32_t version_before = 0;
    std::optional<std::uint32_t> version_after;  // when it came back with the new image
    bool done = false;
    int restarts_seen = 0;  // restarted in the middle, started over
    std::string problem;    // why not done
};

struct FlashReport {
    std::vector<RobotOutcome> robots;
    double data_s = 0.0;  // the payload phase: first chunk to the last robot's last byte
    double total_s = 0.0;
    std::uint64_t chunks_sent = 0;
    std::uint64_t queries = 0;
    std::uint32_t payload_bytes = 0;
    [[nodiscard]] bool all_done() const;
};

// Where progress and events go.
class FlashOutput {
   public:
    virtual ~FlashOutput() = default;
    virtual void line(const std::string& text) = 0;
    // fraction of the payload stored on the slowest robot
    virtual void progress(double fraction, const std::string& text) = 0;
};

enum class FlashError : std::uint8_t { NoRobot, Refused, Stopped };

[[nodiscard]] Result<FlashReport, FlashError> flash_robots(radio::Station& station, const ImageFile& image,
                                                           const FlashConfig& config, FlashOutput& out,
                                                           const std::atomic<bool>& stop);

}  // namespace rd::flash
