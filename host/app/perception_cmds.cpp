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
#include "rd/view/view_link.hpp"
#include "rd/world/snapshot_json.hpp"
#include "rd/world/world_store.hpp"
#include "view_setup.hpp"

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
        "telemetry {} (dropped {}), other frames {}; simulator reports {}, damaged {}\n",
        link.describe(), s.batches_sent, s.batches_refused, s.radio.delivered, s.radio.no_answer, s.radio.no_reply,
        s.radio.replaced, s.telemetry, s.telemetry_dropped, s.other_frames, s.simulator_reports,
        s.radio.receive_errors);
}

void print_notices(radio::LoopRadio& link) {
    for (const auto& n : link.take_notices()) fmt::print(stderr, "rd perceive: radio: {}\n", n);
}

void print_commands(const loop::LoopStats& st, std::string_view controller) {
    fmt::print("soccer: controller {}, batches {}, command digest {:016x}; commands dropped {}, fields saturated {}\n",
               controller, st.ticks, st.command_digest, st.commands_dropped, st.saturated_fields);
}

std::unique_ptr<soccer::Controller> controller_for(const SoccerOptions& soccer, const config::HostConfig& host,
                                                   std::string_view command, ControllerHandles* handles) {
    if (!soccer.enabled) return nullptr;
    std::string error;
    auto c = make_controller(soccer.controller, host, error, handles);
    if (!c) fmt::print(stderr, "rd {}: {}\n", command, error);
    return c;
}

constexpr std::int64_t kMaxWaitNs = 3'600'000'000'000;      // an hour: longer than any match
constexpr auto kHoldPoll = std::chrono::milliseconds(100);  // a held replay looks for Ctrl-C this often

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

// The log, opened for reading from its first record.
std::optional<log::LogReader> open_log(const std::string& file, bool warn) {
    auto source = log::open_file_source(file);
    if (!source) {
        fmt::print(stderr, "rd replay: {}\n", source.message());
        return std::nullopt;
    }
    if (const auto warning = log::compression_mismatch(file, *source.value()); warning && warn) {
        fmt::print(stderr, "rd replay: warning: {} (read by its content)\n", *warning);
    }
    auto reader = log::LogReader::open(std::move(source.value()));
    if (!reader) {
        fmt::print(stderr, "rd replay: {}: {}\n", file, reader.message());
        return std::nullopt;
    }
    return std::move(reader.value());
}

// The log's first record's receive time and its length in seconds, for the view's
// timeline (read with a reader of its own: without an index it reads to the end).
struct LogSpan {
    bool known = false;
    std::int64_t first_ns = 0;
    double length_s = 0.0;
};
LogSpan timeline_of(const std::string& file) {
    auto reader = open_log(file, false);
    if (!reader) return {};
    const auto first = reader->first_receive_ns();
    const auto last = reader->last_receive_ns();
    if (!first || !first.value() || !last || !last.value()) return {};
    return {true, *first.value(), static_cast<double>(*last.value() - *first.value()) * 1e-9};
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
    ControllerHandles handles;
    const auto controller = controller_for(options.soccer, host, "replay", &handles);
    if (options.soccer.enabled && !controller) return 2;
    auto reader = open_log(options.file, true);
    if (!reader) return 1;
    const auto window = position(*reader, options);
    if (!window) {
        fmt::print(stderr, "rd replay: {}: {}\n", options.file, window.message());
        return 1;
    }
    std::unique_ptr<view::ViewServer> server;
    if (options.view.enabled && !(server = start_view(options.view, host, "replay"))) return 1;
    loop::ManualClock clock;  // the log's receive times
    std::optional<loop::LogSource> source(std::in_place, *reader, &clock, window.value());
    perception::Pipeline pipeline(loop::pipeline_config(host));
    loop::InProcessSink sink(1);  // the batches are digested, not sent
    loop::LoopHooks hooks;
    if (options.print) hooks.on_snapshot = print_snapshot;
    if (options.json) hooks.on_snapshot = [](const world::Snapshot& s) { fmt::print("{}\n", world::to_json(s)); };
    world::WorldStore store;
    view::Playback playback(options.view.paused);
    std::optional<view::ViewLink> link;
    const LogSpan timeline = server ? timeline_of(options.file) : LogSpan{};
    if (server) {
        link.emplace(*server, "replay", view::ViewTargets{&pipeline, handles.engine, &playback, handles.plays}, store);
        if (timeline.known) link->set_timeline(timeline.first_ns, timeline.length_s);
        hooks = link->hooks(hooks);
        std::signal(SIGINT, on_sigint);
    }
    loop::HostLoop host_loop({pipeline, clock, controller.get(), &sink, nullptr, &store}, loop::loop_config(host),
                             hooks);

    loop::RunOptions run;
    std::optional<std::int64_t> first_ns;
    auto start = std::chrono::steady_clock::now();
    const auto run_start = start;
    if (options.realtime || server) {
        run.before_step = [&](const loop::Packet& p) {
            if (!first_ns) {
                first_ns = p.receive_ns;
                start = std::chrono::steady_clock::now();
            }
            // Pacing only: the loop sees the recorded times either way, so output is identical.
            // A time before the first is not waited for, none for more than an hour (hostile logs).
            std::int64_t after = 0;
            if (__builtin_sub_overflow(p.receive_ns, *first_ns, &after) || after < 0) return;
            std::this_thread::sleep_until(start + std::chrono::nanoseconds(std::min<std::int64_t>(after, kMaxWaitNs)));
        };
    }
    // The view's playback: held while paused (pacing starts again after), out of the run for a seek.
    std::optional<double> seek_to;
    const auto wait_for_page = [&] {
        server->wait_for_request(kHoldPoll);
        link->apply_requests();
    };
    if (link) {
        run.keep_going = [&] {
            link->apply_requests();
            bool held = false;
            for (; playback.holding() && g_stop == 0; held = true) wait_for_page();
            if (held) first_ns.reset();
            seek_to = playback.take_seek();
            return !seek_to && g_stop == 0;
        };
    }
    // A cut or damaged log ends the run with an error; what it held is summarised below.
    for (;;) {
        const auto outcome = loop::run(*source, host_loop, run);
        if (!link || g_stop != 0 || !outcome) break;
        if (!seek_to) {  // the end: a page may still seek back
            link->set_at_end(true);
            while (!seek_to && g_stop == 0) {
                wait_for_page();
                seek_to = playback.take_seek();
            }
            link->set_at_end(false);
            if (!seek_to) break;
        }
        // From the start again (a gzip log cannot seek back), forward to the place, with a
        // fresh pipeline (its tracks were for another time), our colour kept.
        source.reset();
        reader = open_log(options.file, false);
        if (!reader) return 1;
        if (timeline.known) {
            if (auto r = reader->seek_to_time(timeline.first_ns + static_cast<std::int64_t>(*seek_to * 1e9)); !r) {
                fmt::print(stderr, "rd replay: {}: {}\n", options.file, r.message());
                return 1;
            }
        }
        const auto color = pipeline.our_color();
        pipeline = perception::Pipeline(loop::pipeline_config(host));
        pipeline.set_our_color(color);
        source.emplace(*reader, &clock, window.value());
        first_ns.reset();
        seek_to.reset();
        if (playback.paused()) playback.step();  // held: show the frame at the new place
    }
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    print_stats(pipeline.stats());
    const auto& s = source->stats();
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
    if (s.simulator_reports > 0)
        fmt::print("ours: simulator reports {} (refused {})\n", s.simulator_reports, st.simulator_reports_refused);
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
    ControllerHandles handles;
    const auto controller = controller_for(options.soccer, host, "perceive", &handles);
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
        auto uri = radio::parse_radio_uri(options.radio);
        if (!uri) {
            fmt::print(stderr, "rd perceive: {}\n", uri.message());
            return 1;
        }
        // Another simulator's robots play our colour unless the URI says otherwise.
        if (!uri.value().yellow) uri.value().yellow = host.team.color == vision::TeamColor::Yellow;
        auto opened = radio::open_radio(uri.value());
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
    world::WorldStore store;  // where the view reads from
    std::unique_ptr<view::ViewServer> server;
    if (options.view.enabled && !(server = start_view(options.view, host, "perceive"))) return 1;
    std::optional<view::ViewLink> view_link;
    if (server) {
        view_link.emplace(*server, "perceive", view::ViewTargets{&pipeline, handles.engine, nullptr, handles.plays},
                          store);
    }
    loop::HostLoop host_loop({pipeline, clock, controller.get(), &sink, recorder ? &*recorder : nullptr, &store},
                             loop::loop_config(host), view_link ? view_link->hooks() : loop::LoopHooks{});

    const auto start = std::chrono::steady_clock::now();
    auto next_status = start + std::chrono::seconds(1);
    loop::RunOptions run;
    run.on_dropped = [](const std::string& why) { fmt::print(stderr, "rd perceive: {}\n", why); };
    run.keep_going = [&] {
        const auto now = std::chrono::steady_clock::now();
        if (g_stop != 0) return false;
        if (view_link) view_link->apply_requests();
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
        if (link->stats().simulator_reports > 0)
            fmt::print("ours: simulator reports on {} robots, {} messages refused\n",
                       pipeline.stats().simulator_reports_accepted, host_loop.stats().simulator_reports_refused);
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
