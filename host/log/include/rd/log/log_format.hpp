#pragma once
// The standard SSL log file format (as written by the SSL log recorders):
//   header : 12 bytes "SSL_LOG_FILE", int32 version (1)
//   record : int64 receive time (ns), int32 message type, int32 payload size, payload
// All integers big-endian. gzip or plain by the file's ".gz" suffix.
//
// The official auto-recorder ends every log with an index record (type 6, time 0):
// payload = N int64 offsets of the records (from the start of the uncompressed file),
// int64 "bytes back from the end of the file to this record", ASCII "INDEXED". It is
// 8 N + 15 bytes: over 1 MiB for logs of more than about 131,000 records.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace rd::log {

inline constexpr std::string_view kMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kVersion = 1;
inline constexpr std::size_t kHeaderBytes = 16;
inline constexpr std::size_t kRecordHeaderBytes = 16;
// Vision and referee packets are UDP datagrams; anything bigger is a corrupt size field.
inline constexpr std::int32_t kMaxPayloadBytes = 1 << 20;
// The index grows with the log: 256 MiB holds 33 million records (days of 4-camera vision).
inline constexpr std::int32_t kMaxIndexBytes = 1 << 28;
inline constexpr std::string_view kIndexMarker = "INDEXED";
inline constexpr std::size_t kIndexTrailerBytes = 8 + kIndexMarker.size();

enum class MessageType : std::int32_t {
    Blank = 0,
    Unknown = 1,  // guess by parsing
    Vision2010 = 2,
    Referee2013 = 3,
    Vision2014 = 4,
    Tracker2020 = 5,
    Index2021 = 6,
};

struct Record {
    std::int64_t receive_ns = 0;
    std::int32_t type = 0;  // raw: unknown types are kept, and skipped by consumers
    std::vector<std::uint8_t> payload;
    bool operator==(const Record&) const = default;
};

// The largest payload a record of this type may declare.
[[nodiscard]] constexpr std::int32_t max_payload_bytes(std::int32_t type) {
    return type == static_cast<std::int32_t>(MessageType::Index2021) ? kMaxIndexBytes : kMaxPayloadBytes;
}

}  // namespace rd::log
