#include "perception_cmds.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <thread>

#include "controllers.hpp"
#include "rd/log/log_reader.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/loop/log_source.hpp"
#include "rd/loop/queue_source.hpp"
#include "rd/loop/recorder.hpp"
#include "rd/loop/run.hpp"
#include "rd/loop/settings.hpp"
#include "rd/loop/udp_source.hpp"
#include "rd/radio/loop_radio.hpp"
#include "rd/radio/open.hpp"
#include "rd/world/snapshot_json.hpp"
#include "rd/world/world_store.hpp"

namespace rd::app {

namespace {

void print_snapshot(const world::Snapshot& s) {
    const std::string ball = s.ball ? fmt::format("{:+.4f} {:+.4f} {:+.3f} {:+.3f}", s.ball->pos_m.x(),
                                                  s.ball->pos_m.y(), s.ball->vel_mps.x(), s.ball->vel_mps.y())
                                    : std::string("-");
    fmt::print("{} t={:.4f} ball={} ours={} theirs={} game={}\n", s.sequence, s.t_s, ball, s.ours.size(),
               s.theirs.size(), referee::name(s.referee.game.phase));
}

void print_stats(const perception::PipelineStats& st) {
    fmt::print("vision accepted {} refused {}", st.vision.accepted, st.vision.refused_total());
    for (std::size_t i = 0; i < vision::kDecodeErrorCount; ++i) {
        if (st.vision.refused[i] != 0) {
            fmt::print(" [{} {}]", vision::name(static_cast<vision::DecodeError>(i)), st.vision.refused[i]);
        }
    }
    std::uint64_t parts = 0;
    for (const auto n : st.vision.parts_refused) parts += n;
    fmt::print(
        "; parts refused {}; detections dropped {}; referee accepted {} refused {} unknown-values {}; snapshots {}\n",
        parts, st.vision.dropped.non_finite + st.vision.dropped.out_of_field + st.vision.dropped.bad_robot_id,
        st.referee_accepted, st.referee_refused, st.referee_unknown_values, st.snapshots);
}

void print_radio(const radio::LoopRadio& link) {
    const auto s = link.stats();
    fmt::print(
        "radio {}: batches sent {} refused {}; modem delivered {}, no answer {}, no reply {}, replaced {}; "
        "telemetry {} (dropped {}), other frames {}\n",
        link.describe(), s.batches_sent, s.batches_refused, s.radio.delivered, s.radio.no_answer, s.radio.no_reply,
        s.radio.replaced, s.telemetry, s.telemetry_dropped, s.other_frames);
}

void print_notices(radio::LoopRadio& link) {
    for (const auto& n : link.take_notices()) fmt::print(stderr, "rd perceive: radio: {}\n", n);
}

void print_commands(const loop::LoopStats& st, std::string_view controller) {
    fmt::print("soccer: controller {}, batches {}, command digest {:016x}; commands dropped {}, fields saturated {}\n",
               controller, st.ticks, st.command_digest, st.commands_dropped, st.saturated_fields);
}

std::unique_ptr<soccer::Controller> controller_for(const SoccerOptions& soccer, const config::HostConfig& host,
                                                   std::string_view command) {
    if (!soccer.enabled) return nullptr;
    std::string error;
    auto c = make_controller(soccer.controller, host, error);
    if (!c) fmt::print(stderr, "rd {}: {}\n", command, error);
    return c;
}

constexpr std::int64_t kMaxWaitNs = 3'600'000'000'000;  // an hour: longer than any match

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT; the only way a signal may talk to us
void on_sigint(int) { g_stop = 1; }

// Moves the reader to --from; the end of the window as a receive time.
Result<loop::LogWindow, log::LogError> position(log::LogReader& reader, const ReplayOptions& options) {
    loop::LogWindow window;
    if (!options.from_s && !options.to_s) return window;
    auto first = reader.first_receive_ns();
    if (!first) return fail(first.error(), first.message());
    if (!first.value()) return window;
    const auto at = [&](double s) { return *first.value() + static_cast<std::int64_t>(s * 1e9); };
    if (options.to_s) window.until_ns = at(*options.to_s);
    if (!options.from_s) return window;
    auto seek = reader.seek_to_time(at(*options.from_s));
    if (!seek) return fail(seek.error(), seek.message());
    const auto& s = seek.value();
    fmt::print("seek to {:.3f} s: {} records skipped, {} record headers read ({})\n", *options.from_s,
               s.records_skipped, s.headers_read,
               s.used_index ? "binary search over the index" : "no index: read forward");
    return window;
}

// The controller's batches against the log's: exit 3 when they differ.
int print_batches(const loop::LogSourceStats& s, const loop::LoopStats& st, std::string_view controller) {
    print_commands(st, controller);
    if (s.batches == 0) {
        fmt::print("recorded batches: none in the log (the controller's own were fed back)\n");
        return 0;
    }
    fmt::print("recorded batches: {} matched, {} differed, {} unrecorded, {} recorded only\n", st.batches_matched,
               st.batches_differed, st.batches_unrecorded, st.recorded_only);
    if (st.first_difference) {
        fmt::print("first difference: snapshot {}, byte {}\n", st.first_difference->snapshot_sequence,
                   st.first_difference->byte_offset);
    }
    return st.batches_differed + st.batches_unrecorded + st.recorded_only == 0 ? 0 : 3;
}

}  // namespace

void apply(const SoccerOptions& soccer, config::HostConfig& host) {
    if (soccer.playbook) host.soccer.playbook = *soccer.playbook;
    if (soccer.play) host.soccer.play = *soccer.play;
}

void apply(const TeamOptions& team, config::HostConfig& host) {
    if (team.color) host.team.color = *team.color == "blue" ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
    if (team.goal_positive_x) host.team.our_goal_on_positive_x = true;
}

void apply(const PerceiveOptions& o, config::HostConfig& host) {
    apply(o.team, host);
    auto& n = host.network;
    if (o.vision_group) n.vision_group = *o.vision_group;
    if (o.vision_port) n.vision_port = *o.vision_port;
    if (o.referee_group) n.referee_group = *o.referee_group;
    if (o.referee_port) n.referee_port = *o.referee_port;
    if (o.interface_ip) n.interface_ip = *o.interface_ip;
}

int run_replay(const ReplayOptions& options, config::HostConfig host) {
    apply(options.team, host);
    apply(options.soccer, host);
    const auto controller = controller_for(options.soccer, host, "replay");
    if (options.soccer.enabled && !controller) return 2;
    auto file = log::open_file_source(options.file);
    if (!file) {
        fmt::print(stderr, "rd replay: {}\n", file.message());
        return 1;
    }
    if (const auto warning = log::compression_mismatch(options.file, *file.value())) {
        fmt::print(stderr, "rd replay: warning: {} (read by its content)\n", *warning);
    }
    auto reader = log::LogReader::open(std::move(file.value()));
    if (!reader) {
        fmt::print(stderr, "rd replay: {}: {}\n", options.file, reader.message());
        return 1;
    }
    const auto window = position(reader.value(), options);
    if (!window) {
        fmt::print(stderr, "rd replay: {}: {}\n", options.file, window.message());
        return 1;
    }
    loop::ManualClock clock;  // the log's receive times
    loop::LogSource source(reader.value(), &clock, window.value());
    perception::Pipeline pipeline(loop::pipeline_config(host));
    loop::InProcessSink sink(1);  // the batches are digested, not sent
    loop::LoopHooks hooks;
    if (options.print) hooks.on_snapshot = print_snapshot;
    if (options.json) hooks.on_snapshot = [](const world::Snapshot& s) { fmt::print("{}\n", world::to_json(s)); };
    loop::HostLoop host_loop({pipeline, clock, controller.get(), &sink}, loop::loop_config(host), hooks);

    loop::RunOptions run;
    std::optional<std::int64_t> first_ns;
    const auto start = std::chrono::steady_clock::now();
    if (options.realtime) {
        run.before_step = [&](const loop::Packet& p) {
            if (!first_ns) first_ns = p.receive_ns;
            // Pacing only: the loop sees the recorded times either way, so output is identical.
            // A time before the first is not waited for, none for more than an hour (hostile logs).
            std::int64_t after = 0;
            if (__builtin_sub_overflow(p.receive_ns, *first_ns, &after) || after < 0) return;
            std::this_thread::sleep_until(start + std::chrono::nanoseconds(std::min<std::int64_t>(after, kMaxWaitNs)));
        };
    }
    // A cut or damaged log ends the run with an error; what it held is summarised below.
    (void)loop::run(source, host_loop, run);
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_stats(pipeline.stats());
    const auto& s = source.stats();
    const auto& st = host_loop.stats();
    const std::uint64_t index_records = s.index_entries ? 1 : 0;
    fmt::print("records {} (vision {}, referee {}, other {}), snapshots {}, digest {:016x}\n", s.records, s.vision,
               s.referee, s.records - s.vision - s.referee - index_records, st.snapshots, st.snapshot_digest);
    fmt::print("vision 2010 {}, type-1 guessed {}, index {}\n", s.vision_legacy, s.guessed,
               s.index_entries ? fmt::format("{} entries", *s.index_entries) : std::string("none"));
    if (s.telemetry + s.batches > 0) {
        fmt::print("ours: telemetry {} (refused {}), recorded batches {} (refused {})\n", s.telemetry,
                   st.telemetry_refused, s.batches, st.records_refused);
    }
    const int batches = controller ? print_batches(s, st, options.soccer.controller) : 0;
    // On stderr: stdout is a function of the log, the same every run.
    fmt::print(stderr, "rd replay: {} records in {:.3f} s\n", s.records, elapsed_s);
    if (s.stop) {
        fmt::print(stderr, "rd replay: {}: {}\n", options.file, s.stop->message);
        if (s.stop->error != log::LogError::Truncated) return 1;
    }
    return batches;
}

int run_perceive(const PerceiveOptions& options, config::HostConfig host) {
    apply(options, host);
    apply(options.soccer, host);
    const auto controller = controller_for(options.soccer, host, "perceive");
    if (options.soccer.enabled && !controller) return 2;
    const auto& net = host.network;
    auto vision_rx = vision::UdpReceiver::open({net.vision_group, net.vision_port, net.interface_ip});
    if (!vision_rx) {
        fmt::print(stderr, "rd perceive: vision socket ({}): {}\n", vision::name(vision_rx.error()),
                   vision_rx.message());
        return 1;
    }
    auto referee_rx = vision::UdpReceiver::open({net.referee_group, net.referee_port, net.interface_ip});
    if (!referee_rx) {
        fmt::print(stderr, "rd perceive: referee socket ({}): {}\n", vision::name(referee_rx.error()),
                   referee_rx.message());
        return 1;
    }
    std::optional<loop::ThreadedRecorder> recorder;  // gzip work off the loop's thread
    if (!options.record.empty()) {
        auto w = log::LogWriter::create(options.record);
        if (!w) {
            fmt::print(stderr, "rd perceive: {}\n", w.message());
            return 1;
        }
        recorder.emplace(std::move(w.value()));
    }
    std::signal(SIGINT, on_sigint);
    loop::WallClock clock;
    loop::UdpSource source(vision_rx.value(), referee_rx.value(), clock);
    // With --radio the batches go to the robots and their telemetry comes back; without,
    // batches stay in process (the newest few are kept).
    std::optional<radio::LoopRadio> link;
    if (!options.radio.empty()) {
        auto opened = radio::open_radio(options.radio);
        if (!opened) {
            fmt::print(stderr, "rd perceive: {}\n", opened.message());
            return 1;
        }
        link.emplace(std::move(opened.value()), clock);
    }
    loop::InProcessSink in_process(16);
    loop::CommandSink& sink = link ? static_cast<loop::CommandSink&>(*link) : in_process;
    const std::array<loop::PacketSource*, 2> inputs{&source, link ? &link->telemetry() : nullptr};
    loop::MultiSource sources(std::span<loop::PacketSource* const>(inputs).first(link ? 2 : 1));
    perception::Pipeline pipeline(loop::pipeline_config(host));
    world::WorldStore store;  // where the view will read from
    loop::HostLoop host_loop({pipeline, clock, controller.get(), &sink, recorder ? &*recorder : nullptr, &store},
                             loop::loop_config(host));

    const auto start = std::chrono::steady_clock::now();
    auto next_status = start + std::chrono::seconds(1);
    loop::RunOptions run;
    run.on_dropped = [](const std::string& why) { fmt::print(stderr, "rd perceive: {}\n", why); };
    run.keep_going = [&] {
        const auto now = std::chrono::steady_clock::now();
        if (g_stop != 0) return false;
        if (options.duration_s > 0.0 && now - start >= std::chrono::duration<double>(options.duration_s)) return false;
        if (link) print_notices(*link);
        if (now >= next_status) {
            print_stats(pipeline.stats());
            if (link) print_radio(*link);
            if (const auto latest = store.latest()) print_snapshot(*latest);
            next_status += std::chrono::seconds(1);
        }
        return true;
    };
    const auto outcome = loop::run(sources, host_loop, run);
    print_stats(pipeline.stats());
    if (link) {
        print_notices(*link);
        print_radio(*link);
    }
    fmt::print("snapshots {}, digest {:016x}\n", host_loop.stats().snapshots, host_loop.stats().snapshot_digest);
    if (controller) print_commands(host_loop.stats(), options.soccer.controller);
    if (!outcome) {
        fmt::print(stderr, "rd perceive: recording: {}\n", outcome.message());
        return 1;
    }
    if (recorder) {
        if (auto r = recorder->close(); !r) {
            fmt::print(stderr, "rd perceive: recording: {}\n", r.message());
            return 1;
        }
    }
    return 0;
}

}  // namespace rd::app
