// The SSL log reader over arbitrary bytes, replayed through the host loop with a
// controller running (vision and referee payloads reach their decoders, the tracker and
// the world; our own records, command batches and telemetry, reach theirs and the
// comparison with the controller's batches). Properties beyond "no crash, no UB": the
// replay ends, with records or an error, after at most size / 16 records (each consumes
// at least its 16-byte header), and the counters agree with each other.
#include <cstdint>
#include <cstdlib>

#include "rd/log/log_reader.hpp"
#include "rd/loop/chase_controller.hpp"
#include "rd/loop/log_source.hpp"
#include "rd/loop/run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rd;
    const std::span<const std::uint8_t> bytes(data, size);
    auto reader = log::LogReader::open(std::make_unique<log::MemorySource>(bytes));
    if (!reader.ok()) return 0;
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    perception::Pipeline pipeline;
    loop::ChaseController controller;
    loop::InProcessSink sink(4);
    loop::LoopConfig config;
    config.tick_period_s = 0.0;
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink}, config);
    std::size_t steps = 0;
    loop::RunOptions options;
    options.before_step = [&](const loop::Packet&) {
        if (++steps > size / log::kRecordHeaderBytes) std::abort();
    };
    (void)loop::run(source, host_loop, options);
    const auto& s = source.stats();
    const auto& st = host_loop.stats();
    std::uint64_t packets = 0;
    for (const auto n : st.packets) packets += n;
    if (packets != steps || packets + s.skipped + (s.index_entries ? 1u : 0u) != s.records ||
        st.snapshots != pipeline.stats().snapshots || st.ticks != st.snapshots ||
        s.referee != pipeline.stats().referee_accepted + pipeline.stats().referee_refused ||
        st.batches_matched + st.batches_differed + st.batches_unrecorded > st.ticks ||
        st.batches_matched + st.batches_differed + st.recorded_only + st.records_refused != s.batches) {
        std::abort();
    }
    return 0;
}
