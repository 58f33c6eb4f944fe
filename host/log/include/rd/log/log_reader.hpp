#pragma once
// Reads an SSL log record by record from any byte source: a file (gzip or plain, told
// by its first bytes), or memory (tests, the fuzzer). A damaged file gives an error
// naming the byte offset; a file that ends early says where it was cut. It never
// allocates more for one record than the bytes that arrive (at most
// max_payload_bytes(type)). Seekable sources (plain files, memory) can seek by receive
// time through the index record; others seek by reading forward.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "rd/log/log_format.hpp"
#include "rd/log/log_index.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/result.hpp"

namespace rd::log {

class ByteSource {
   public:
    virtual ~ByteSource() = default;
    // Fills up to out.size() bytes; fewer only at the end. An error is a failed read.
    [[nodiscard]] virtual Result<std::size_t, LogError> read(std::span<std::uint8_t> out) = 0;
    // Skips up to n bytes; fewer only at the end.
    [[nodiscard]] virtual Result<std::uint64_t, LogError> skip(std::uint64_t n);
    // Random access, for sources where it is cheap.
    [[nodiscard]] virtual bool seekable() const { return false; }
    [[nodiscard]] virtual Result<Ok, LogError> seek(std::uint64_t offset);
    [[nodiscard]] virtual std::optional<std::uint64_t> size() const { return std::nullopt; }
    [[nodiscard]] virtual bool compressed() const { return false; }
    // A gzip stream that ended without its trailer: the file was cut.
    [[nodiscard]] virtual bool cut_mid_stream() const { return false; }
};

class MemorySource final : public ByteSource {
   public:
    explicit MemorySource(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
    [[nodiscard]] Result<std::size_t, LogError> read(std::span<std::uint8_t> out) override;
    [[nodiscard]] bool seekable() const override { return true; }
    [[nodiscard]] Result<Ok, LogError> seek(std::uint64_t offset) override;
    [[nodiscard]] std::optional<std::uint64_t> size() const override { return bytes_.size(); }

   private:
    std::span<const std::uint8_t> bytes_;
    std::size_t offset_ = 0;
};

// gzip or plain by the first two bytes (the gzip magic), whatever the name says.
[[nodiscard]] Result<std::unique_ptr<ByteSource>, LogError> open_file_source(const std::string& path);
// A warning when the name's ".gz" and the content disagree (the official tools go by
// the name and would misread the file); nullopt when they agree.
[[nodiscard]] std::optional<std::string> compression_mismatch(const std::string& path, const ByteSource& source);

struct SeekResult {
    bool used_index = false;
    std::uint64_t records_skipped = 0;
    std::uint64_t headers_read = 0;  // record headers read to find the place
};

class LogReader {
   public:
    // Reads and checks the file header.
    [[nodiscard]] static Result<LogReader, LogError> open(std::unique_ptr<ByteSource> source);
    // The next record; nullopt at a clean end of file. A record cut by the end of the
    // file is LogError::Truncated, with the byte offset of the cut record.
    [[nodiscard]] Result<std::optional<Record>, LogError> next();
    // The index record, read from the end of a seekable source without reading the
    // records; nullopt when the file has none (or cannot seek). The reading position
    // stays where it was.
    [[nodiscard]] Result<std::optional<LogIndex>, LogError> read_index();
    // The receive time of the first record, without consuming it; nullopt for a log
    // without records.
    [[nodiscard]] Result<std::optional<std::int64_t>, LogError> first_receive_ns();
    // Moves forward to the first record received at or after t_ns: by binary search
    // over the index's record offsets when there is one, else by reading record
    // headers and skipping payloads. Receive times are taken as non-decreasing (the
    // recorders write records as they arrive).
    [[nodiscard]] Result<SeekResult, LogError> seek_to_time(std::int64_t t_ns);
    // The receive time of the last record before the index (the end of a replay's
    // timeline); nullopt for a log without records. With an index, one header is read
    // and the reading position stays; without one, every header after the reading
    // position is read and the reader is at the end afterwards. A log cut short gives
    // the last whole record's time.
    [[nodiscard]] Result<std::optional<std::int64_t>, LogError> last_receive_ns();
    // Byte offset (uncompressed) of the next record.
    [[nodiscard]] std::uint64_t offset() const { return pending_ ? pending_->at : offset_; }
    [[nodiscard]] bool compressed() const { return source_->compressed(); }

   private:
    struct Header {
        std::uint64_t at = 0;
        std::int64_t receive_ns = 0;
        std::int32_t type = 0;
        std::int32_t size = 0;
    };
    struct Position {
        std::uint64_t offset = 0;
        std::optional<Header> pending;
    };
    explicit LogReader(std::unique_ptr<ByteSource> source) : source_(std::move(source)) {}
    [[nodiscard]] Position position() const;
    [[nodiscard]] Result<Ok, LogError> restore(const Position& p);
    [[nodiscard]] Result<std::size_t, LogError> read_exact(std::span<std::uint8_t> out);
    // The header at the current position; nullopt at a clean end.
    [[nodiscard]] Result<std::optional<Header>, LogError> read_header();
    [[nodiscard]] Result<Header, LogError> header_at(std::uint64_t offset);
    [[nodiscard]] Result<std::optional<LogIndex>, LogError> find_index(std::uint64_t size);
    [[nodiscard]] Result<Ok, LogError> seek(std::uint64_t offset);
    [[nodiscard]] std::string cut_at(std::uint64_t at, const std::string& what) const;
    std::unique_ptr<ByteSource> source_;
    std::uint64_t offset_ = 0;
    std::optional<Header> pending_;  // read, its payload not yet
    std::optional<std::optional<LogIndex>> index_;
};

}  // namespace rd::log
