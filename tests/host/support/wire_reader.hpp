#pragma once
// Protobuf bytes read back field by field from the published field numbers, for tests
// that check our encoders' bytes without our own .proto files (wire.hpp writes them).
#include <bit>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rd::testkit {

struct WireField {
    std::uint32_t number = 0;
    std::uint32_t wire_type = 0;
    std::uint64_t value = 0;          // varint, fixed32, fixed64
    std::vector<std::uint8_t> bytes;  // length-delimited

    [[nodiscard]] float f32() const { return std::bit_cast<float>(static_cast<std::uint32_t>(value)); }
    [[nodiscard]] double f64() const { return std::bit_cast<double>(value); }
};

// The message's fields in order; empty with ok false when the bytes are not one.
class WireMessage {
   public:
    explicit WireMessage(std::span<const std::uint8_t> in) {
        std::size_t i = 0;
        auto varint = [&](std::uint64_t& v) {
            v = 0;
            for (int shift = 0; shift < 64; shift += 7) {
                if (i >= in.size()) return false;
                const std::uint8_t b = in[i++];
                v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
                if ((b & 0x80) == 0) return true;
            }
            return false;
        };
        while (i < in.size()) {
            std::uint64_t key = 0;
            if (!varint(key)) {
                fail();
                return;
            }
            WireField f;
            f.number = static_cast<std::uint32_t>(key >> 3);
            f.wire_type = static_cast<std::uint32_t>(key & 7);
            if (f.wire_type == 0) {
                if (!varint(f.value)) {
                    fail();
                    return;
                }
            } else if (f.wire_type == 1 || f.wire_type == 5) {
                const std::size_t n = f.wire_type == 1 ? 8 : 4;
                if (i + n > in.size()) {
                    fail();
                    return;
                }
                for (std::size_t k = 0; k < n; ++k) f.value |= static_cast<std::uint64_t>(in[i + k]) << (8 * k);
                i += n;
            } else if (f.wire_type == 2) {
                std::uint64_t n = 0;
                if (!varint(n) || n > in.size() - i) {
                    fail();
                    return;
                }
                f.bytes.assign(in.begin() + static_cast<std::ptrdiff_t>(i),
                               in.begin() + static_cast<std::ptrdiff_t>(i + n));
                i += n;
            } else {
                fail();
                return;
            }
            fields_.push_back(std::move(f));
        }
    }

    [[nodiscard]] bool ok() const { return ok_; }
    [[nodiscard]] std::optional<WireField> field(std::uint32_t number) const {
        for (const WireField& f : fields_)
            if (f.number == number) return f;
        return std::nullopt;
    }
    [[nodiscard]] std::vector<WireField> all(std::uint32_t number) const {
        std::vector<WireField> out;
        for (const WireField& f : fields_)
            if (f.number == number) out.push_back(f);
        return out;
    }
    // A nested message (length-delimited field), or an empty, not-ok one.
    [[nodiscard]] WireMessage message(std::uint32_t number) const {
        const auto f = field(number);
        if (!f || f->wire_type != 2) return WireMessage();
        return WireMessage(f->bytes);
    }
    [[nodiscard]] const std::vector<WireField>& fields() const { return fields_; }

   private:
    WireMessage() : ok_(false) {}
    void fail() {
        ok_ = false;
        fields_.clear();
    }
    bool ok_ = true;
    std::vector<WireField> fields_;
};

// A string field's text ("" when absent).
[[nodiscard]] inline std::string text(const WireMessage& m, std::uint32_t number) {
    const auto f = m.field(number);
    return f ? std::string(f->bytes.begin(), f->bytes.end()) : std::string();
}

}  // namespace rd::testkit
