// Byte sources over files: plain (stdio, seekable) and gzip (zlib, forward only).
#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cstdio>
#include <vector>

#include "rd/log/log_reader.hpp"

namespace rd::log {

namespace {

class PlainFileSource final : public ByteSource {
   public:
    explicit PlainFileSource(std::FILE* f) : f_(f) {}
    PlainFileSource(const PlainFileSource&) = delete;
    PlainFileSource& operator=(const PlainFileSource&) = delete;
    ~PlainFileSource() override { std::fclose(f_); }

    Result<std::size_t, LogError> read(std::span<std::uint8_t> out) override {
        const std::size_t n = std::fread(out.data(), 1, out.size(), f_);
        if (n < out.size() && std::ferror(f_) != 0) return fail(LogError::Io, "read failed");
        return n;
    }
    Result<std::uint64_t, LogError> skip(std::uint64_t n) override {
        const auto here = static_cast<std::uint64_t>(ftello(f_));
        const auto end = size().value_or(here);
        const std::uint64_t step = std::min(n, end > here ? end - here : 0);
        if (auto r = seek(here + step); !r) return fail(r.error(), r.message());
        return step;
    }
    [[nodiscard]] bool seekable() const override { return true; }
    Result<Ok, LogError> seek(std::uint64_t offset) override {
        if (offset > static_cast<std::uint64_t>(LLONG_MAX) || fseeko(f_, static_cast<off_t>(offset), SEEK_SET) != 0) {
            return fail(LogError::Io, "seek to byte " + std::to_string(offset) + " failed");
        }
        return Ok{};
    }
    [[nodiscard]] std::optional<std::uint64_t> size() const override {
        struct stat st {};
        if (fstat(fileno(f_), &st) != 0) return std::nullopt;
        return static_cast<std::uint64_t>(st.st_size);
    }

   private:
    std::FILE* f_;
};

class GzFileSource final : public ByteSource {
   public:
    explicit GzFileSource(gzFile gz) : gz_(gz) {}
    GzFileSource(const GzFileSource&) = delete;
    GzFileSource& operator=(const GzFileSource&) = delete;
    ~GzFileSource() override { gzclose(gz_); }

    Result<std::size_t, LogError> read(std::span<std::uint8_t> out) override {
        std::size_t done = 0;
        while (done < out.size()) {
            const auto chunk = static_cast<unsigned>(std::min<std::size_t>(out.size() - done, INT_MAX));
            const int n = gzread(gz_, out.data() + done, chunk);
            if (n <= 0) {
                if (auto r = check_end(n); !r) return fail(r.error(), r.message());
                break;
            }
            done += static_cast<std::size_t>(n);
        }
        return done;
    }
    Result<std::uint64_t, LogError> skip(std::uint64_t n) override {
        // Decompresses forward without copying out.
        std::uint64_t done = 0;
        std::array<std::uint8_t, 64 * 1024> scratch{};
        while (done < n) {
            const auto want = static_cast<unsigned>(std::min<std::uint64_t>(n - done, scratch.size()));
            const int got = gzread(gz_, scratch.data(), want);
            if (got <= 0) {
                if (auto r = check_end(got); !r) return fail(r.error(), r.message());
                break;
            }
            done += static_cast<std::uint64_t>(got);
        }
        return done;
    }
    [[nodiscard]] bool compressed() const override { return true; }
    [[nodiscard]] bool cut_mid_stream() const override { return cut_; }

   private:
    // End of data: clean, cut (the stream ended without its trailer), or corrupt.
    Result<Ok, LogError> check_end(int n) {
        int errnum = Z_OK;
        const char* message = gzerror(gz_, &errnum);
        if (errnum == Z_BUF_ERROR) {
            cut_ = true;
            return Ok{};
        }
        if (n < 0 || (errnum != Z_OK && errnum != Z_STREAM_END)) {
            return fail(LogError::Io, std::string("gzip: ") + message);
        }
        return Ok{};
    }
    gzFile gz_;
    bool cut_ = false;
};

}  // namespace

Result<std::uint64_t, LogError> ByteSource::skip(std::uint64_t n) {
    std::array<std::uint8_t, 64 * 1024> scratch{};
    std::uint64_t done = 0;
    while (done < n) {
        const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(n - done, scratch.size()));
        auto got = read(std::span(scratch).first(want));
        if (!got) return fail(got.error(), got.message());
        done += got.value();
        if (got.value() < want) break;
    }
    return done;
}

Result<Ok, LogError> ByteSource::seek(std::uint64_t offset) {
    return fail(LogError::NotSeekable, "cannot seek to byte " + std::to_string(offset) + " (compressed)");
}

Result<std::size_t, LogError> MemorySource::read(std::span<std::uint8_t> out) {
    const std::size_t n = std::min(out.size(), bytes_.size() - offset_);
    std::copy_n(bytes_.begin() + static_cast<std::ptrdiff_t>(offset_), n, out.begin());
    offset_ += n;
    return n;
}

Result<Ok, LogError> MemorySource::seek(std::uint64_t offset) {
    if (offset > bytes_.size()) return fail(LogError::Io, "seek past the end");
    offset_ = static_cast<std::size_t>(offset);
    return Ok{};
}

Result<std::unique_ptr<ByteSource>, LogError> open_file_source(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return fail(LogError::Open, "cannot open " + path);
    std::array<unsigned char, 2> magic{};
    const bool gzip = std::fread(magic.data(), 1, 2, f) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
    if (!gzip) {
        std::rewind(f);
        return std::unique_ptr<ByteSource>(std::make_unique<PlainFileSource>(f));
    }
    std::fclose(f);
    gzFile gz = gzopen(path.c_str(), "rb");
    if (gz == nullptr) return fail(LogError::Open, "cannot open " + path);
    return std::unique_ptr<ByteSource>(std::make_unique<GzFileSource>(gz));
}

std::optional<std::string> compression_mismatch(const std::string& path, const ByteSource& source) {
    if (gzip_by_name(path) == source.compressed()) return std::nullopt;
    return source.compressed() ? path + " is gzip-compressed but its name does not end in .gz"
                               : path + " ends in .gz but is not gzip-compressed";
}

}  // namespace rd::log
