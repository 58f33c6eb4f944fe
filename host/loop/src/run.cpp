#include "rd/loop/run.hpp"

namespace rd::loop {

Result<Ok, RunError> run(PacketSource& source, HostLoop& loop, const RunOptions& options) {
    Packet packet;
    Result<Ok, RunError> outcome = Ok{};
    while (!options.keep_going || options.keep_going()) {
        auto next = source.next(packet, options.wait_ms);
        if (!next) {
            if (next.error() == SourceError::Receive) {
                if (options.on_dropped) options.on_dropped(next.message());
                continue;
            }
            outcome = fail(RunError::Source, next.message());
            break;
        }
        if (next.value() == SourceStatus::End) break;
        if (next.value() == SourceStatus::Idle) continue;
        if (options.before_step) options.before_step(packet);
        if (auto r = loop.step(packet); !r) {
            outcome = fail(RunError::Record, r.message());
            break;
        }
    }
    loop.finish();
    return outcome;
}

}  // namespace rd::loop
