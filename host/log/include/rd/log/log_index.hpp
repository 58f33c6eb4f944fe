#pragma once
// The index record (type 6) of an SSL log: encode and decode its payload.
#include <cstdint>
#include <span>
#include <vector>

#include "rd/log/log_format.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/result.hpp"

namespace rd::log {

struct LogIndex {
    std::vector<std::uint64_t> offsets;  // of every record before the index, ascending
};

// Checks the layout (8 N + 15 bytes, "INDEXED" at the end, the back distance equal to
// the whole record, offsets ascending and inside the file before the index) and
// returns the offsets. index_record_offset: where the index record itself starts.
[[nodiscard]] Result<LogIndex, LogError> decode_index(std::span<const std::uint8_t> payload,
                                                      std::uint64_t index_record_offset);
[[nodiscard]] std::vector<std::uint8_t> encode_index(std::span<const std::uint64_t> offsets);

}  // namespace rd::log
