// SSL log files as the league's recorders write them, built byte by byte.
#include <vector>

#include "rd/log/log_reader.hpp"
#include "wire.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::log;

TEST_GROUP(LogWire){};

// 200,000 records (some minutes of 4-camera vision) give an index of 1.6 MB.
TEST(LogWire, IndexRecordOverOneMebibyteIsReadToTheEnd) {
    testkit::LogBytes log;
    std::vector<std::uint64_t> offsets;
    const std::vector<std::uint8_t> payload{0x08, 0x01};
    for (int i = 0; i < 200'000; ++i) offsets.push_back(log.record(1'000'000'000 + i * 4'000'000ll, 4, payload));
    log.index(offsets);
    auto reader = LogReader::open(std::make_unique<MemorySource>(log.bytes()));
    CHECK(reader.ok());
    std::size_t records = 0;
    for (;;) {
        auto next = reader.value().next();
        if (!next.ok()) FAIL(next.message().c_str());
        if (!next.value()) break;
        ++records;
    }
    LONGS_EQUAL(200'001, records);
}

namespace {

// Records 4 ms apart from t = 1 s, each payload its own index; then the index record.
testkit::LogBytes indexed_log(int n, bool with_index, std::vector<std::uint64_t>* offsets_out = nullptr) {
    testkit::LogBytes log;
    std::vector<std::uint64_t> offsets;
    for (int i = 0; i < n; ++i) {
        const std::vector<std::uint8_t> payload{static_cast<std::uint8_t>(i >> 16), static_cast<std::uint8_t>(i >> 8),
                                                static_cast<std::uint8_t>(i)};
        offsets.push_back(log.record(1'000'000'000 + i * 4'000'000ll, 4, payload));
    }
    if (with_index) log.index(offsets);
    if (offsets_out != nullptr) *offsets_out = offsets;
    return log;
}

int payload_number(const Record& r) { return (r.payload[0] << 16) | (r.payload[1] << 8) | r.payload[2]; }

}  // namespace

TEST(LogWire, IndexReadFromTheEndWithoutReadingTheRecords) {
    std::vector<std::uint64_t> offsets;
    const auto log = indexed_log(200'000, true, &offsets);
    LONGS_EQUAL(8 * 200'000 + 15, log.bytes().size() - offsets.back() - 19 - 16);  // 1.6 MB
    auto reader = LogReader::open(std::make_unique<MemorySource>(log.bytes()));
    const auto index = reader.value().read_index();
    CHECK(index.ok());
    CHECK(index.value().has_value());
    CHECK(index.value()->offsets == offsets);
    LONGS_EQUAL(16, reader.value().offset());  // still at the first record
    LONGS_EQUAL(0, payload_number(*reader.value().next().value()));
    // Not indexed: none.
    const auto plain = indexed_log(10, false);
    auto r2 = LogReader::open(std::make_unique<MemorySource>(plain.bytes()));
    CHECK_FALSE(r2.value().read_index().value().has_value());
}

TEST(LogWire, SeekByBinarySearchOverTheIndex) {
    const auto log = indexed_log(200'000, true);
    auto reader = LogReader::open(std::make_unique<MemorySource>(log.bytes()));
    CHECK(*reader.value().first_receive_ns().value() == 1'000'000'000);
    const auto seek = reader.value().seek_to_time(1'000'000'000 + 150'000 * 4'000'000ll + 1);  // just past 150,000
    CHECK(seek.ok());
    CHECK(seek.value().used_index);
    CHECK(seek.value().headers_read <= 18);  // log2(200,000)
    LONGS_EQUAL(150'001, seek.value().records_skipped);
    LONGS_EQUAL(150'001, payload_number(*reader.value().next().value()));
    // Past the end: the index record is all that is left.
    CHECK(reader.value().seek_to_time(1'000'000'000'000ll).ok());
    LONGS_EQUAL(6, reader.value().next().value()->type);
    CHECK_FALSE(reader.value().next().value().has_value());
}

TEST(LogWire, SeekWithoutAnIndexReadsForward) {
    const auto log = indexed_log(1000, false);
    auto reader = LogReader::open(std::make_unique<MemorySource>(log.bytes()));
    const auto seek = reader.value().seek_to_time(1'000'000'000 + 2'000'000'000ll);
    CHECK(seek.ok());
    CHECK_FALSE(seek.value().used_index);
    LONGS_EQUAL(500, seek.value().records_skipped);
    LONGS_EQUAL(500, payload_number(*reader.value().next().value()));
}

TEST(LogWire, LastReceiveTimeThroughTheIndexOrReadingForward) {
    constexpr std::int64_t kLast = 1'000'000'000 + 999 * 4'000'000ll;
    const auto indexed = indexed_log(1000, true);
    auto reader = LogReader::open(std::make_unique<MemorySource>(indexed.bytes()));
    const auto last = reader.value().last_receive_ns();
    CHECK(last.ok());
    CHECK(*last.value() == kLast);                                   // the index record is not the last
    LONGS_EQUAL(0, payload_number(*reader.value().next().value()));  // position kept
    const auto plain = indexed_log(1000, false);
    auto r2 = LogReader::open(std::make_unique<MemorySource>(plain.bytes()));
    CHECK(*r2.value().last_receive_ns().value() == kLast);
    // Cut inside the last record: the one before it is the last whole one.
    auto cut = plain.bytes();
    cut.resize(cut.size() - 1);
    auto r3 = LogReader::open(std::make_unique<MemorySource>(cut));
    CHECK(*r3.value().last_receive_ns().value() == kLast - 4'000'000);
    // No records.
    const auto none = indexed_log(0, false);
    auto r4 = LogReader::open(std::make_unique<MemorySource>(none.bytes()));
    CHECK_FALSE(r4.value().last_receive_ns().value().has_value());
}

TEST(LogWire, DamagedIndexIsAnErrorNotAWrongSeek) {
    std::vector<std::uint64_t> offsets;
    testkit::LogBytes log = indexed_log(10, false, &offsets);
    offsets[3] = offsets[5];  // not ascending
    log.index(offsets);
    auto reader = LogReader::open(std::make_unique<MemorySource>(log.bytes()));
    const auto index = reader.value().read_index();
    CHECK(index.error() == LogError::BadIndex);
    STRCMP_CONTAINS("entry 4", index.message().c_str());
}

TEST(LogWire, IndexPayloadRoundTrip) {
    const std::vector<std::uint64_t> offsets{16, 40, 1000};
    const auto payload = encode_index(offsets);
    LONGS_EQUAL(8 * 3 + 15, payload.size());
    const auto index = decode_index(payload, 2000);
    CHECK(index.value().offsets == offsets);
    CHECK(decode_index(payload, 1010).error() == LogError::BadIndex);  // an entry past the index itself
    auto short_marker = payload;
    short_marker.back() = 'X';
    CHECK(decode_index(short_marker, 2000).error() == LogError::BadIndex);
    // Found by fuzz_log_seek: an offset whose end (offset + record header) wraps past 2^64.
    const std::vector<std::uint64_t> wrapping{16, 0xFFFF'FFFF'FFFF'FFF8u};
    const auto wrapped = decode_index(encode_index(wrapping), 2000);
    CHECK(wrapped.error() == LogError::BadIndex);
    STRCMP_CONTAINS("entry 1", wrapped.message().c_str());
}
