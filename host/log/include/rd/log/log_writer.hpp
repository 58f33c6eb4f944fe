#pragma once
// Writes an SSL log file: gzip-compressed when the name ends in ".gz" (as the official
// tools decide), plain otherwise; by default ends it with the index record on close,
// as the official auto-recorder does, so readers can seek.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "rd/log/log_format.hpp"
#include "rd/result.hpp"

namespace rd::log {

enum class LogError : std::uint8_t { Open, Io, BadHeader, BadVersion, Truncated, BadSize, BadIndex, NotSeekable };
[[nodiscard]] std::string_view name(LogError e);

// The official tools' rule: gzip if and only if the name ends in ".gz".
[[nodiscard]] bool gzip_by_name(std::string_view path);

struct WriterOptions {
    bool write_index = true;  // the index record (type 6) on close
};

class LogWriter {
   public:
    [[nodiscard]] static Result<LogWriter, LogError> create(const std::string& path, WriterOptions options = {});
    LogWriter(LogWriter&&) noexcept;
    LogWriter& operator=(LogWriter&&) noexcept;
    ~LogWriter();

    // Any record but the index (the writer adds that itself).
    [[nodiscard]] Result<Ok, LogError> write(std::int64_t receive_ns, MessageType type,
                                             std::span<const std::uint8_t> payload);
    // Writes the index (if enabled), flushes and closes; the destructor does the same
    // but cannot report a failure.
    [[nodiscard]] Result<Ok, LogError> close();
    [[nodiscard]] std::uint64_t records() const;

   private:
    struct File;
    explicit LogWriter(std::unique_ptr<File> file);
    [[nodiscard]] Result<Ok, LogError> put(std::int64_t receive_ns, std::int32_t type,
                                           std::span<const std::uint8_t> payload);
    std::unique_ptr<File> file_;
};

}  // namespace rd::log
