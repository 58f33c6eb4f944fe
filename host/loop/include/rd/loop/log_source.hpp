#pragma once
// An SSL log as a packet source, in file order: SSL-Vision 2014 and 2010 (each with its
// own geometry message), referee, type-1 records by their guessed format, and our own
// records (telemetry received, command batches sent). The index record is counted and
// skipped, like other types. Each record's receive time is put on the clock before its
// packet is returned, so in replay the host's clock is the log's. Vision and referee
// records of one receive time are one arrival (Packet::arrival), as one read of the
// sockets was. A log that ends early (a recorder killed mid-write) gives what it holds,
// then a Read error saying where it was cut; `stats().stop` keeps why.
#include <cstdint>
#include <optional>
#include <string>

#include "rd/log/log_reader.hpp"
#include "rd/loop/clock.hpp"
#include "rd/loop/packet.hpp"

namespace rd::loop {

// Why the log ended before a clean end of file.
struct LogStop {
    log::LogError error = log::LogError::Truncated;  // Truncated: cut; others: damaged
    std::string message;                             // with the byte offset
};

struct LogSourceStats {
    std::uint64_t records = 0;  // read, inside the window
    std::uint64_t vision = 0;   // of which legacy (2010) and type-1 guessed below
    std::uint64_t vision_legacy = 0;
    std::uint64_t referee = 0;
    std::uint64_t guessed = 0;  // type-1 records read as vision or referee
    std::uint64_t telemetry = 0;
    std::uint64_t batches = 0;
    std::uint64_t simulator_reports = 0;         // grSim robot status and robot feedback
    std::uint64_t skipped = 0;                   // other types (tracker packets, blanks, unknown), damaged indexes
    std::optional<std::uint64_t> index_entries;  // the index record, when the log has a sound one
    std::optional<LogStop> stop;
};

struct LogWindow {
    std::optional<std::int64_t> until_ns;  // stop at the first record received at or after this
};

class LogSource final : public PacketSource {
   public:
    // clock may be null (nothing to drive).
    LogSource(log::LogReader& reader, ManualClock* clock, LogWindow window = {})
        : reader_(reader), clock_(clock), window_(window) {}
    [[nodiscard]] Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) override;
    [[nodiscard]] const LogSourceStats& stats() const { return stats_; }

   private:
    // The next packet of the file, without putting it on the clock.
    [[nodiscard]] Result<SourceStatus, SourceError> fetch(Packet& out);

    log::LogReader& reader_;
    ManualClock* clock_;
    LogWindow window_;
    LogSourceStats stats_;
    bool ended_ = false;
    std::optional<Packet> ahead_;                             // read to tell where an arrival ends
    std::optional<Result<SourceStatus, SourceError>> after_;  // the end (or damage) met reading ahead
};

}  // namespace rd::loop
