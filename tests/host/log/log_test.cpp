// SSL log files: bytes on disk, plain and gzip round trips, damaged files.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "rd/log/log_reader.hpp"
#include "rd/log/log_writer.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::log;

namespace {

std::string temp_path(const char* tag, const char* suffix = ".log") {
    return std::string("/tmp/rd_log_test_") + std::to_string(::getpid()) + "_" + tag + suffix;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_sample(const std::string& path, WriterOptions options = {}) {
    auto w = LogWriter::create(path, options);
    CHECK(w.ok());
    const std::vector<std::uint8_t> a{0xde, 0xad};
    const std::vector<std::uint8_t> b{};
    CHECK(w.value().write(0x0102030405060708, MessageType::Vision2014, a).ok());
    CHECK(w.value().write(-5, MessageType::Referee2013, b).ok());
    CHECK(w.value().close().ok());
}

std::vector<Record> read_all(std::unique_ptr<ByteSource> src) {
    auto r = LogReader::open(std::move(src));
    CHECK(r.ok());
    std::vector<Record> out;
    for (int guard = 0; guard < 100; ++guard) {
        auto next = r.value().next();
        CHECK(next.ok());
        if (!next.value()) break;
        out.push_back(*next.value());
    }
    return out;
}

Result<std::optional<Record>, LogError> first_record(const std::vector<std::uint8_t>& bytes) {
    auto r = LogReader::open(std::make_unique<MemorySource>(bytes));
    CHECK(r.ok());
    return r.value().next();
}

}  // namespace

TEST_GROUP(LogFile){};

TEST(LogFile, PlainFileHasTheStandardLayout) {
    const auto path = temp_path("plain");
    write_sample(path, WriterOptions{false});
    const auto bytes = file_bytes(path);
    std::remove(path.c_str());
    const std::vector<std::uint8_t> expected{
        'S',  'S',  'L',  '_',  'L',  'O',  'G',  '_',  'F', 'I', 'L', 'E', 0, 0, 0, 1,  // header, version 1
        1,    2,    3,    4,    5,    6,    7,    8,    0,   0,   0,   4,   0, 0, 0, 2, 0xde, 0xad,  // vision 2014
        0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xfb, 0,   0,   0,   3,   0, 0, 0, 0};             // referee, empty
    LONGS_EQUAL(expected.size(), bytes.size());
    MEMCMP_EQUAL(expected.data(), bytes.data(), expected.size());
}

// As the auto-recorder ends a log: type 6, time 0, the offsets of the two records (16
// and 34), the 47 bytes back from the end to the index record, "INDEXED".
TEST(LogFile, WriterEndsTheLogWithTheIndex) {
    const auto path = temp_path("indexed");
    write_sample(path);
    const auto bytes = file_bytes(path);
    std::remove(path.c_str());
    const std::vector<std::uint8_t> index{0,   0,   0,   0,   0,   0,   0,  0,  0, 0, 0, 6, 0, 0, 0, 31,  // header
                                          0,   0,   0,   0,   0,   0,   0,  16, 0, 0, 0, 0, 0, 0, 0, 34,  // offsets
                                          0,   0,   0,   0,   0,   0,   0,  47,  // back to the record
                                          'I', 'N', 'D', 'E', 'X', 'E', 'D'};
    LONGS_EQUAL(50 + index.size(), bytes.size());
    MEMCMP_EQUAL(index.data(), bytes.data() + 50, index.size());
}

TEST(LogFile, GzipByTheNameRoundTrip) {
    CHECK(gzip_by_name("match.log.gz"));
    CHECK_FALSE(gzip_by_name("match.log"));
    CHECK_FALSE(gzip_by_name("gz"));
    const auto path = temp_path("gz", ".log.gz");
    write_sample(path, WriterOptions{false});
    const auto bytes = file_bytes(path);
    CHECK(bytes.size() > 2);
    LONGS_EQUAL(0x1f, bytes[0]);  // gzip magic
    LONGS_EQUAL(0x8b, bytes[1]);
    auto src = open_file_source(path);
    CHECK(src.ok());
    const auto records = read_all(std::move(src.value()));
    std::remove(path.c_str());
    LONGS_EQUAL(2, records.size());
    CHECK(records[0].receive_ns == 0x0102030405060708);
    LONGS_EQUAL(4, records[0].type);
    LONGS_EQUAL(2, records[0].payload.size());
    LONGS_EQUAL(0xad, records[0].payload[1]);
    CHECK(records[1].receive_ns == -5);
    LONGS_EQUAL(3, records[1].type);
    CHECK(records[1].payload.empty());
}

TEST(LogFile, PlainFileReadsBackThroughTheSameReader) {
    const auto path = temp_path("plain2");
    write_sample(path, WriterOptions{false});
    auto src = open_file_source(path);
    const auto records = read_all(std::move(src.value()));
    std::remove(path.c_str());
    LONGS_EQUAL(2, records.size());
}

TEST(LogFile, MissingFileAndBadHeader) {
    CHECK(open_file_source("/nonexistent/dir/x.log").error() == LogError::Open);
    const std::vector<std::uint8_t> not_log{'N', 'O', 'T', '_', 'A', '_', 'L', 'O', 'G', '!', '!', '!', 0, 0, 0, 1};
    CHECK(LogReader::open(std::make_unique<MemorySource>(not_log)).error() == LogError::BadHeader);
    const std::vector<std::uint8_t> short_header{'S', 'S', 'L'};
    CHECK(LogReader::open(std::make_unique<MemorySource>(short_header)).error() == LogError::BadHeader);
    std::vector<std::uint8_t> v2{'S', 'S', 'L', '_', 'L', 'O', 'G', '_', 'F', 'I', 'L', 'E', 0, 0, 0, 2};
    CHECK(LogReader::open(std::make_unique<MemorySource>(v2)).error() == LogError::BadVersion);
}

TEST(LogFile, TruncatedAndOversizedRecords) {
    const std::vector<std::uint8_t> header{'S', 'S', 'L', '_', 'L', 'O', 'G', '_', 'F', 'I', 'L', 'E', 0, 0, 0, 1};
    auto truncated_header = header;
    truncated_header.insert(truncated_header.end(), {0, 0, 0, 0, 0, 0, 0, 1, 0, 0});
    const auto a = first_record(truncated_header);
    CHECK(a.error() == LogError::Truncated);
    STRCMP_CONTAINS("byte 16", a.message().c_str());
    auto truncated_payload = header;
    truncated_payload.insert(truncated_payload.end(), {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 9, 1, 2});
    CHECK(first_record(truncated_payload).error() == LogError::Truncated);
    auto negative = header;
    negative.insert(negative.end(), {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 4, 0xff, 0xff, 0xff, 0xff});
    CHECK(first_record(negative).error() == LogError::BadSize);
    auto huge = header;
    huge.insert(huge.end(), {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 4, 0, 0x10, 0, 1});  // 1 MiB + 1
    CHECK(first_record(huge).error() == LogError::BadSize);
    // The index may be that big; claimed in a short file it is a cut record, not a big allocation.
    auto big_index = header;
    big_index.insert(big_index.end(), {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 6, 0, 0x20, 0, 7, 1, 2, 3});
    CHECK(first_record(big_index).error() == LogError::Truncated);
    auto huge_index = header;
    huge_index.insert(huge_index.end(), {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 6, 0x10, 0, 0, 1});  // 256 MiB + 1
    CHECK(first_record(huge_index).error() == LogError::BadSize);
    // A clean end right after the header: no records, no error.
    const auto empty = first_record(header);
    CHECK(empty.ok());
    CHECK_FALSE(empty.value().has_value());
}

TEST(LogFile, WriterRefusesOversizedPayloadAndWritesAfterClose) {
    const auto path = temp_path("refuse");
    auto w = LogWriter::create(path);
    const std::vector<std::uint8_t> big(static_cast<std::size_t>(kMaxPayloadBytes) + 1, 0);
    CHECK(w.value().write(0, MessageType::Vision2014, big).error() == LogError::BadSize);
    CHECK(w.value().write(0, MessageType::Index2021, std::vector<std::uint8_t>(15)).error() == LogError::BadIndex);
    CHECK(w.value().close().ok());
    const std::vector<std::uint8_t> small{1};
    CHECK(w.value().write(0, MessageType::Vision2014, small).error() == LogError::Io);
    std::remove(path.c_str());
    CHECK(LogWriter::create("/nonexistent/dir/x.log.gz").error() == LogError::Open);
}
