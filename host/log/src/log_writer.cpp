#include "rd/log/log_writer.hpp"

#include <zlib.h>

#include <array>
#include <climits>
#include <vector>

#include "big_endian.hpp"
#include "rd/log/log_index.hpp"

namespace rd::log {

struct LogWriter::File {
    gzFile gz = nullptr;
    WriterOptions options;
    std::uint64_t offset = kHeaderBytes;  // uncompressed
    std::vector<std::uint64_t> offsets;   // of every record written, for the index
    std::uint64_t records = 0;
};

std::string_view name(LogError e) {
    switch (e) {
        case LogError::Open: return "open";
        case LogError::Io: return "io";
        case LogError::BadHeader: return "bad-header";
        case LogError::BadVersion: return "bad-version";
        case LogError::Truncated: return "truncated";
        case LogError::BadSize: return "bad-size";
        case LogError::BadIndex: return "bad-index";
        case LogError::NotSeekable: return "not-seekable";
    }
    return "unknown";
}

bool gzip_by_name(std::string_view path) { return path.size() >= 3 && path.substr(path.size() - 3) == ".gz"; }

LogWriter::LogWriter(std::unique_ptr<File> file) : file_(std::move(file)) {}
LogWriter::LogWriter(LogWriter&&) noexcept = default;
LogWriter& LogWriter::operator=(LogWriter&&) noexcept = default;
LogWriter::~LogWriter() { (void)close(); }

Result<LogWriter, LogError> LogWriter::create(const std::string& path, WriterOptions options) {
    // "T": zlib's transparent mode writes the bytes uncompressed through the same API.
    gzFile gz = gzopen(path.c_str(), gzip_by_name(path) ? "wb6" : "wbT");
    if (gz == nullptr) return fail(LogError::Open, "cannot create " + path);
    auto file = std::make_unique<File>();
    file->gz = gz;
    file->options = options;
    LogWriter w(std::move(file));
    std::array<std::uint8_t, kHeaderBytes> header{};
    std::copy(kMagic.begin(), kMagic.end(), header.begin());
    be::put32(std::span(header).subspan<12, 4>(), static_cast<std::uint32_t>(kVersion));
    if (gzwrite(gz, header.data(), static_cast<unsigned>(header.size())) != static_cast<int>(header.size())) {
        return fail(LogError::Io, "cannot write the header of " + path);
    }
    return w;
}

Result<Ok, LogError> LogWriter::put(std::int64_t receive_ns, std::int32_t type, std::span<const std::uint8_t> payload) {
    std::array<std::uint8_t, kRecordHeaderBytes> h{};
    be::put64(std::span(h).subspan<0, 8>(), static_cast<std::uint64_t>(receive_ns));
    be::put32(std::span(h).subspan<8, 4>(), static_cast<std::uint32_t>(type));
    be::put32(std::span(h).subspan<12, 4>(), static_cast<std::uint32_t>(payload.size()));
    const auto n = static_cast<unsigned>(payload.size());
    if (gzwrite(file_->gz, h.data(), static_cast<unsigned>(h.size())) != static_cast<int>(h.size()) ||
        (n > 0 && gzwrite(file_->gz, payload.data(), n) != static_cast<int>(n))) {
        return fail(LogError::Io, "write failed");
    }
    file_->offset += kRecordHeaderBytes + payload.size();
    return Ok{};
}

Result<Ok, LogError> LogWriter::write(std::int64_t receive_ns, MessageType type,
                                      std::span<const std::uint8_t> payload) {
    if (!file_ || file_->gz == nullptr) return fail(LogError::Io, "log is closed");
    if (type == MessageType::Index2021) return fail(LogError::BadIndex, "the writer adds the index itself");
    if (payload.size() > static_cast<std::size_t>(kMaxPayloadBytes)) {
        return fail(LogError::BadSize, "payload of " + std::to_string(payload.size()) + " bytes is too large");
    }
    const std::uint64_t at = file_->offset;
    auto r = put(receive_ns, static_cast<std::int32_t>(type), payload);
    if (r) ++file_->records;
    if (r && file_->options.write_index) file_->offsets.push_back(at);
    return r;
}

std::uint64_t LogWriter::records() const { return file_ ? file_->records : 0; }

Result<Ok, LogError> LogWriter::close() {
    if (!file_ || file_->gz == nullptr) return Ok{};
    Result<Ok, LogError> indexed = Ok{};
    if (file_->options.write_index) {
        const auto index = encode_index(file_->offsets);
        if (index.size() > static_cast<std::size_t>(kMaxIndexBytes)) {
            indexed = fail(LogError::BadSize, "too many records for an index");
        } else {
            indexed = put(0, static_cast<std::int32_t>(MessageType::Index2021), index);
        }
    }
    const int rc = gzclose(file_->gz);
    file_->gz = nullptr;
    if (!indexed) return indexed;
    if (rc != Z_OK) return fail(LogError::Io, "close failed");
    return Ok{};
}

}  // namespace rd::log
