#include "rd/log/log_index.hpp"

#include <algorithm>
#include <string>

#include "big_endian.hpp"

namespace rd::log {

Result<LogIndex, LogError> decode_index(std::span<const std::uint8_t> payload, std::uint64_t index_record_offset) {
    if (payload.size() < kIndexTrailerBytes || (payload.size() - kIndexTrailerBytes) % 8 != 0) {
        return fail(LogError::BadIndex, "index of " + std::to_string(payload.size()) + " bytes is not 8 N + 15");
    }
    const auto marker = payload.last(kIndexMarker.size());
    if (!std::equal(kIndexMarker.begin(), kIndexMarker.end(), marker.begin())) {
        return fail(LogError::BadIndex, "index does not end in INDEXED");
    }
    const std::uint64_t back = be::get64(payload.subspan(payload.size() - kIndexTrailerBytes).first<8>());
    if (back != payload.size() + kRecordHeaderBytes) {
        return fail(LogError::BadIndex, "index back distance " + std::to_string(back) + " is not its record's size");
    }
    LogIndex index;
    const std::size_t n = (payload.size() - kIndexTrailerBytes) / 8;
    index.offsets.reserve(n);
    std::uint64_t previous = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t o = be::get64(payload.subspan(8 * i).first<8>());
        if (o < kHeaderBytes || o + kRecordHeaderBytes > index_record_offset || (i > 0 && o <= previous)) {
            return fail(LogError::BadIndex, "index entry " + std::to_string(i) + " (" + std::to_string(o) +
                                                ") is not a record offset before the index");
        }
        index.offsets.push_back(o);
        previous = o;
    }
    return index;
}

std::vector<std::uint8_t> encode_index(std::span<const std::uint64_t> offsets) {
    std::vector<std::uint8_t> out(8 * offsets.size() + kIndexTrailerBytes);
    for (std::size_t i = 0; i < offsets.size(); ++i) be::put64(std::span(out).subspan(8 * i).first<8>(), offsets[i]);
    be::put64(std::span(out).subspan(8 * offsets.size()).first<8>(), out.size() + kRecordHeaderBytes);
    std::copy(kIndexMarker.begin(), kIndexMarker.end(), out.end() - static_cast<std::ptrdiff_t>(kIndexMarker.size()));
    return out;
}

}  // namespace rd::log
