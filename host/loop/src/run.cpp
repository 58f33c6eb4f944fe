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
        if (next.value() == SourceStatus::Idle) {
            if (auto r = loop.flush(); !r) {  // a held tick's arrival is all in
                outcome = fail(RunError::Record, r.message());
                break;
            }
            continue;
        }
        if (options.before_step) options.before_step(packet);
        if (auto r = loop.step(packet); !r) {
            outcome = fail(RunError::Record, r.message());
            break;
        }
    }
    if (auto r = loop.finish(); !r && outcome) outcome = fail(RunError::Record, r.message());
    return outcome;
}

}  // namespace rd::loop
