#include "rd/loop/batch_record.hpp"

#include <string>

#include "rd/codec/codec_error.hpp"

namespace rd::loop {

std::string_view name(BatchRecordError e) {
    switch (e) {
        case BatchRecordError::TooShort: return "too short";
        case BatchRecordError::BadVersion: return "unknown layout version";
        case BatchRecordError::BadStatus: return "unknown send status";
        case BatchRecordError::BadFrame: return "command frame does not decode";
    }
    return "?";
}

std::vector<std::uint8_t> encode_batch_record(SendStatus status, std::uint64_t snapshot_sequence,
                                              std::span<const std::uint8_t> frame_bytes) {
    std::vector<std::uint8_t> out;
    out.reserve(kBatchRecordHeaderBytes + frame_bytes.size());
    out.push_back(kBatchRecordVersion);
    out.push_back(static_cast<std::uint8_t>(status));
    for (int shift = 56; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(snapshot_sequence >> shift));
    out.insert(out.end(), frame_bytes.begin(), frame_bytes.end());
    return out;
}

Result<BatchRecord, BatchRecordError> decode_batch_record(std::span<const std::uint8_t> payload) {
    if (payload.size() < kBatchRecordHeaderBytes) {
        return fail(BatchRecordError::TooShort, std::to_string(payload.size()) + " bytes");
    }
    if (payload[0] != kBatchRecordVersion) {
        return fail(BatchRecordError::BadVersion, "version " + std::to_string(payload[0]));
    }
    if (payload[1] > static_cast<std::uint8_t>(SendStatus::Refused)) {
        return fail(BatchRecordError::BadStatus, "status " + std::to_string(payload[1]));
    }
    BatchRecord r;
    r.status = static_cast<SendStatus>(payload[1]);
    for (std::size_t i = 2; i < kBatchRecordHeaderBytes; ++i)
        r.snapshot_sequence = (r.snapshot_sequence << 8) | payload[i];
    r.frame_bytes = payload.subspan(kBatchRecordHeaderBytes);
    if (const auto e = codec::decode_command(r.frame_bytes, r.frame); e != codec::DecodeError::Ok) {
        return fail(BatchRecordError::BadFrame, codec::to_string(e));
    }
    return r;
}

}  // namespace rd::loop
