#pragma once
// The payload of our command-batch log record (type 1000, rd_record_types.hpp):
//   u8 layout version (1) | u8 send status | u64 snapshot sequence (big-endian) | frame bytes
// where the frame bytes are the command frame exactly as handed to the radio.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "rd/codec/command_frame.hpp"
#include "rd/result.hpp"

namespace rd::loop {

inline constexpr std::uint8_t kBatchRecordVersion = 1;
inline constexpr std::size_t kBatchRecordHeaderBytes = 10;

enum class SendStatus : std::uint8_t {
    Sent = 0,
    Refused = 1,  // the transport refused it: the robots did not get it
};

struct BatchRecord {
    SendStatus status = SendStatus::Sent;
    std::uint64_t snapshot_sequence = 0;
    std::span<const std::uint8_t> frame_bytes;  // into the payload decoded from
    codec::CommandFrame frame;                  // decoded from frame_bytes
};

enum class BatchRecordError : std::uint8_t { TooShort, BadVersion, BadStatus, BadFrame };
[[nodiscard]] std::string_view name(BatchRecordError e);

[[nodiscard]] std::vector<std::uint8_t> encode_batch_record(SendStatus status, std::uint64_t snapshot_sequence,
                                                            std::span<const std::uint8_t> frame_bytes);
[[nodiscard]] Result<BatchRecord, BatchRecordError> decode_batch_record(std::span<const std::uint8_t> payload);

}  // namespace rd::loop
