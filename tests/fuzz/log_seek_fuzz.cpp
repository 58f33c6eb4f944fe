// The SSL log reader's random access over arbitrary bytes: the index read from the end,
// seeks by receive time (by the index or forward), then reading on. Properties beyond
// "no crash, no UB": a decoded index has ascending offsets inside the file; a seek never
// moves the reader backwards; and reading ends after at most size / 16 records.
#include <cstdint>
#include <cstdlib>

#include "rd/log/log_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rd::log;
    const std::span<const std::uint8_t> bytes(data, size);
    auto reader = LogReader::open(std::make_unique<MemorySource>(bytes));
    if (!reader.ok()) return 0;
    auto& r = reader.value();
    const auto index = r.read_index();
    if (index.ok() && index.value()) {
        std::uint64_t previous = 0;
        for (const auto o : index.value()->offsets) {
            if (o <= previous || o >= size) std::abort();
            previous = o;
        }
    }
    if (r.offset() != kHeaderBytes) std::abort();  // reading the index does not move the reader
    const auto first = r.first_receive_ns();
    // Seek to times taken from the data itself, so some land inside the log.
    std::int64_t t = first.ok() && first.value() ? *first.value() : 0;
    for (int step = 0; step < 3; ++step) {
        const std::uint64_t before = r.offset();
        t += size > 20 ? static_cast<std::int64_t>(data[size - 1 - static_cast<std::size_t>(step)]) << 20 : 1;
        const auto seek = r.seek_to_time(t);
        if (!seek.ok()) break;
        if (r.offset() < before) std::abort();
        auto next = r.next();
        if (!next.ok() || !next.value()) break;
    }
    std::size_t records = 0;
    for (;;) {
        auto next = r.next();
        if (!next.ok() || !next.value()) break;
        if (++records > size / kRecordHeaderBytes) std::abort();
    }
    return 0;
}
