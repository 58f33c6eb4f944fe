#include "rd/log/log_reader.hpp"

#include <algorithm>
#include <array>

#include "big_endian.hpp"

namespace rd::log {

Result<std::size_t, LogError> LogReader::read_exact(std::span<std::uint8_t> out) {
    auto n = source_->read(out);
    if (n) offset_ += n.value();
    return n;
}

Result<Ok, LogError> LogReader::seek(std::uint64_t offset) {
    auto r = source_->seek(offset);
    if (r) {
        offset_ = offset;
        pending_.reset();
    }
    return r;
}

std::string LogReader::cut_at(std::uint64_t at, const std::string& what) const {
    return "log cut at byte " + std::to_string(offset_) + ": " + what + " of the record at byte " + std::to_string(at) +
           (source_->cut_mid_stream() ? " (gzip stream ends early)" : "");
}

Result<LogReader, LogError> LogReader::open(std::unique_ptr<ByteSource> source) {
    LogReader reader(std::move(source));
    std::array<std::uint8_t, kHeaderBytes> h{};
    auto n = reader.read_exact(h);
    if (!n) return fail(n.error(), n.message());
    if (n.value() != h.size() || !std::equal(kMagic.begin(), kMagic.end(), h.begin())) {
        return fail(LogError::BadHeader, "not an SSL log file (no SSL_LOG_FILE header)");
    }
    const auto version = static_cast<std::int32_t>(be::get32(std::span(h).subspan<12, 4>()));
    if (version != kVersion) return fail(LogError::BadVersion, "log version " + std::to_string(version) + ", want 1");
    return reader;
}

Result<std::optional<LogReader::Header>, LogError> LogReader::read_header() {
    Header hd;
    hd.at = offset_;
    std::array<std::uint8_t, kRecordHeaderBytes> h{};
    auto n = read_exact(h);
    if (!n) return fail(n.error(), n.message());
    if (n.value() == 0 && source_->cut_mid_stream()) {
        return fail(LogError::Truncated,
                    "log cut at byte " + std::to_string(hd.at) + ", on a record boundary (gzip stream ends early)");
    }
    if (n.value() == 0) return std::optional<Header>{};
    if (n.value() != h.size()) {
        return fail(LogError::Truncated, cut_at(hd.at, std::to_string(n.value()) + " of the 16 header bytes"));
    }
    hd.receive_ns = static_cast<std::int64_t>(be::get64(std::span(h).subspan<0, 8>()));
    hd.type = static_cast<std::int32_t>(be::get32(std::span(h).subspan<8, 4>()));
    hd.size = static_cast<std::int32_t>(be::get32(std::span(h).subspan<12, 4>()));
    if (hd.size < 0 || hd.size > max_payload_bytes(hd.type)) {
        return fail(LogError::BadSize, "record size " + std::to_string(hd.size) + " (type " + std::to_string(hd.type) +
                                           ") at byte " + std::to_string(hd.at));
    }
    return std::optional<Header>{hd};
}

Result<std::optional<Record>, LogError> LogReader::next() {
    Header h;
    if (pending_) {
        h = *pending_;
        pending_.reset();
    } else {
        auto hd = read_header();
        if (!hd) return fail(hd.error(), hd.message());
        if (!hd.value()) return std::optional<Record>{};
        h = *hd.value();
    }
    Record r;
    r.receive_ns = h.receive_ns;
    r.type = h.type;
    // Grow the payload as bytes arrive: a corrupt size in a short file costs what the
    // file holds, not the size it claims.
    constexpr std::size_t kChunk = 64 * 1024;
    const auto want = static_cast<std::size_t>(h.size);
    while (r.payload.size() < want) {
        const std::size_t have = r.payload.size();
        r.payload.resize(have + std::min(kChunk, want - have));
        auto p = read_exact(std::span(r.payload).subspan(have));
        if (!p) return fail(p.error(), p.message());
        if (have + p.value() != r.payload.size()) {
            return fail(LogError::Truncated, cut_at(h.at, std::to_string(have + p.value()) + " of the " +
                                                              std::to_string(want) + " payload bytes"));
        }
    }
    return std::optional<Record>{std::move(r)};
}

LogReader::Position LogReader::position() const { return {offset_, pending_}; }

Result<Ok, LogError> LogReader::restore(const Position& p) {
    auto r = seek(p.offset);  // after the pending header, if there is one
    pending_ = p.pending;
    return r;
}

Result<LogReader::Header, LogError> LogReader::header_at(std::uint64_t offset) {
    if (auto s = seek(offset); !s) return fail(s.error(), s.message());
    auto h = read_header();
    if (!h) return fail(h.error(), h.message());
    if (!h.value()) return fail(LogError::BadIndex, "no record at byte " + std::to_string(offset));
    return *h.value();
}

Result<std::optional<LogIndex>, LogError> LogReader::read_index() {
    if (index_) return *index_;
    const auto size = source_->size();
    if (!source_->seekable() || !size || *size < kHeaderBytes + kRecordHeaderBytes + kIndexTrailerBytes) {
        return std::optional<LogIndex>{};
    }
    const Position resume = position();
    auto found = find_index(*size);
    // Back where the caller was, whatever was found.
    if (auto r = restore(resume); !r) return fail(r.error(), r.message());
    if (found) index_ = found.value();
    return found;
}

Result<std::optional<LogIndex>, LogError> LogReader::find_index(std::uint64_t size) {
    std::array<std::uint8_t, kIndexTrailerBytes> trailer{};
    if (auto s = seek(size - trailer.size()); !s) return fail(s.error(), s.message());
    auto n = read_exact(trailer);
    if (!n) return fail(n.error(), n.message());
    const bool marked = std::equal(kIndexMarker.begin(), kIndexMarker.end(), trailer.begin() + 8);
    const std::uint64_t back = be::get64(std::span(trailer).first<8>());
    if (!marked || back > size - kHeaderBytes || back < kRecordHeaderBytes + kIndexTrailerBytes) {
        return std::optional<LogIndex>{};
    }
    const std::uint64_t at = size - back;
    auto h = header_at(at);
    if (!h) return fail(h.error(), h.message());
    if (h.value().type != static_cast<std::int32_t>(MessageType::Index2021) ||
        static_cast<std::uint64_t>(h.value().size) + kRecordHeaderBytes != back) {
        return fail(LogError::BadIndex, "INDEXED trailer does not lead to an index record");
    }
    pending_ = h.value();
    auto record = next();
    if (!record) return fail(record.error(), record.message());
    auto index = decode_index(record.value()->payload, at);
    if (!index) return fail(index.error(), index.message());
    return std::optional<LogIndex>{std::move(index.value())};
}

Result<std::optional<std::int64_t>, LogError> LogReader::first_receive_ns() {
    const auto is_record = [](const Header& h) { return h.type != static_cast<std::int32_t>(MessageType::Index2021); };
    if (source_->seekable()) {
        const Position resume = position();
        auto s = seek(kHeaderBytes);
        if (!s) return fail(s.error(), s.message());
        auto h = read_header();
        if (auto r = restore(resume); !r) return fail(r.error(), r.message());
        if (!h) return fail(h.error(), h.message());
        if (!h.value() || !is_record(*h.value())) return std::optional<std::int64_t>{};
        return std::optional<std::int64_t>{h.value()->receive_ns};
    }
    if (offset() != kHeaderBytes) return fail(LogError::NotSeekable, "first record already read");
    if (!pending_) {
        auto h = read_header();
        if (!h) return fail(h.error(), h.message());
        if (!h.value()) return std::optional<std::int64_t>{};
        pending_ = h.value();
    }
    if (!is_record(*pending_)) return std::optional<std::int64_t>{};
    return std::optional<std::int64_t>{pending_->receive_ns};
}

Result<SeekResult, LogError> LogReader::seek_to_time(std::int64_t t_ns) {
    SeekResult result;
    auto index = read_index();
    // A damaged index is no index: read forward instead.
    if (!index && index.error() != LogError::BadIndex) return fail(index.error(), index.message());
    if (index && index.value() && !index.value()->offsets.empty()) {
        const auto& offsets = index.value()->offsets;
        const Position resume = position();
        // First record at or after the reading position, then binary search from there.
        auto lo =
            static_cast<std::size_t>(std::lower_bound(offsets.begin(), offsets.end(), offset()) - offsets.begin());
        const std::size_t start = lo;
        std::size_t hi = offsets.size();
        while (lo < hi) {
            const std::size_t mid = lo + (hi - lo) / 2;
            auto h = header_at(offsets[mid]);
            if (!h) return fail(h.error(), h.message());
            ++result.headers_read;
            if (h.value().receive_ns < t_ns) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        // Past the last record: the index record is next. Never backwards (the reader
        // may be at or past that place already).
        const std::uint64_t to = lo < offsets.size() ? offsets[lo] : *source_->size() - (8 * offsets.size() + 31);
        // (The probes moved the reader: back to where it was, or on to the place.)
        if (auto s = to > (resume.pending ? resume.pending->at : resume.offset) ? seek(to) : restore(resume); !s) {
            return fail(s.error(), s.message());
        }
        result.used_index = true;
        result.records_skipped = lo - start;
        return result;
    }
    for (;;) {
        if (!pending_) {
            auto h = read_header();
            if (!h) return fail(h.error(), h.message());
            if (!h.value()) return result;
            ++result.headers_read;
            pending_ = h.value();
        }
        if (pending_->receive_ns >= t_ns && pending_->type != static_cast<std::int32_t>(MessageType::Index2021)) {
            return result;
        }
        const auto size = static_cast<std::uint64_t>(pending_->size);
        const Header skipped = *pending_;
        pending_.reset();
        auto n = source_->skip(size);
        if (!n) return fail(n.error(), n.message());
        offset_ += n.value();
        if (n.value() != size) {
            return fail(LogError::Truncated, cut_at(skipped.at, std::to_string(n.value()) + " of the " +
                                                                    std::to_string(size) + " payload bytes"));
        }
        ++result.records_skipped;
    }
}

Result<std::optional<std::int64_t>, LogError> LogReader::last_receive_ns() {
    auto index = read_index();
    if (!index && index.error() != LogError::BadIndex) return fail(index.error(), index.message());
    if (index && index.value() && !index.value()->offsets.empty()) {
        const Position resume = position();
        auto h = header_at(index.value()->offsets.back());
        if (auto r = restore(resume); !r) return fail(r.error(), r.message());
        if (!h) return fail(h.error(), h.message());
        return std::optional<std::int64_t>(h.value().receive_ns);
    }
    std::optional<std::int64_t> last;
    for (;;) {
        if (!pending_) {
            auto h = read_header();
            if (!h)
                return h.error() == LogError::Truncated ? Result<std::optional<std::int64_t>, LogError>(last)
                                                        : fail(h.error(), h.message());
            if (!h.value()) return last;
            pending_ = h.value();
        }
        const Header header = *pending_;
        pending_.reset();
        auto n = source_->skip(static_cast<std::uint64_t>(header.size));
        if (!n) return fail(n.error(), n.message());
        offset_ += n.value();
        if (n.value() != static_cast<std::uint64_t>(header.size)) return last;  // cut inside this record
        if (header.type != static_cast<std::int32_t>(MessageType::Index2021)) last = header.receive_ns;
    }
}

}  // namespace rd::log
