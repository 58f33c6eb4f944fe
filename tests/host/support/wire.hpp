#pragma once
// Protobuf and SSL-log bytes built by hand from the published field numbers, for tests
// that must not trust our own .proto files or encoders: a field number or type we got
// wrong there shows up as a failing test here.
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <vector>

namespace rd::testkit {

// One protobuf message, field by field (wire types 0 varint, 1 fixed64, 2 length-delimited, 5 fixed32).
class Wire {
   public:
    Wire& varint(std::uint32_t field, std::uint64_t v) {
        key(field, 0);
        put_varint(v);
        return *this;
    }
    // int32/int64/enum: negative values are sign-extended to 10 bytes.
    Wire& int64(std::uint32_t field, std::int64_t v) { return varint(field, static_cast<std::uint64_t>(v)); }
    // sint32/sint64: zigzag.
    Wire& sint64(std::uint32_t field, std::int64_t v) {
        return varint(field, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
    }
    Wire& boolean(std::uint32_t field, bool v) { return varint(field, v ? 1 : 0); }
    Wire& f32(std::uint32_t field, float v) {
        key(field, 5);
        const auto u = std::bit_cast<std::uint32_t>(v);
        for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
        return *this;
    }
    Wire& f64(std::uint32_t field, double v) {
        key(field, 1);
        const auto u = std::bit_cast<std::uint64_t>(v);
        for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
        return *this;
    }
    Wire& string(std::uint32_t field, std::string_view s) {
        key(field, 2);
        put_varint(s.size());
        bytes_.insert(bytes_.end(), s.begin(), s.end());
        return *this;
    }
    Wire& message(std::uint32_t field, const Wire& m) {
        key(field, 2);
        put_varint(m.bytes_.size());
        bytes_.insert(bytes_.end(), m.bytes_.begin(), m.bytes_.end());
        return *this;
    }
    // packed repeated uint32
    Wire& packed(std::uint32_t field, std::initializer_list<std::uint32_t> values) {
        Wire body;
        for (const auto v : values) body.put_varint(v);
        key(field, 2);
        put_varint(body.bytes_.size());
        bytes_.insert(bytes_.end(), body.bytes_.begin(), body.bytes_.end());
        return *this;
    }
    [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }

   private:
    void key(std::uint32_t field, std::uint32_t wire_type) {
        put_varint((static_cast<std::uint64_t>(field) << 3) | wire_type);
    }
    void put_varint(std::uint64_t v) {
        while (v >= 0x80) {
            bytes_.push_back(static_cast<std::uint8_t>(v | 0x80));
            v >>= 7;
        }
        bytes_.push_back(static_cast<std::uint8_t>(v));
    }
    std::vector<std::uint8_t> bytes_;
};

// An SSL log file in memory: "SSL_LOG_FILE", int32 1, then big-endian records.
class LogBytes {
   public:
    LogBytes() {
        const std::string_view magic = "SSL_LOG_FILE";
        bytes_.assign(magic.begin(), magic.end());
        be(1, 4);
    }
    // Returns the record's offset in the file.
    std::uint64_t record(std::int64_t receive_ns, std::int32_t type, const std::vector<std::uint8_t>& payload) {
        const std::uint64_t at = bytes_.size();
        be(static_cast<std::uint64_t>(receive_ns), 8);
        be(static_cast<std::uint32_t>(type), 4);
        be(payload.size(), 4);
        bytes_.insert(bytes_.end(), payload.begin(), payload.end());
        return at;
    }
    // The auto-recorder's index (type 6, time 0): every record's offset, the distance
    // back from the end of the file to this record, "INDEXED".
    void index(const std::vector<std::uint64_t>& offsets) {
        const std::uint64_t payload = 8 * offsets.size() + 15;
        be(0, 8);
        be(6, 4);
        be(payload, 4);
        for (const auto o : offsets) be(o, 8);
        be(payload + 16, 8);
        const std::string_view marker = "INDEXED";
        bytes_.insert(bytes_.end(), marker.begin(), marker.end());
    }
    [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }

   private:
    void be(std::uint64_t v, int n) {
        for (int i = n - 1; i >= 0; --i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    std::vector<std::uint8_t> bytes_;
};

}  // namespace rd::testkit
