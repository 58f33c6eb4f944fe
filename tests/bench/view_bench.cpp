// What serving the web view costs the host, for a match of 2 x 11 robots seen by 4
// cameras and the soccer engine deciding at 60 Hz (its real debug record: routes, marks):
//   BM_ViewServe/N     the view's work in the host's thread per frame (ViewLink's hooks:
//                      the decision kept, the frame put in the mailbox), with N = 0 no page,
//                      1 one page reading the stream, 2 that page and a frozen one (connected,
//                      never reading). The encoder and the pages' threads run meanwhile.
//   BM_HostFrame/N     HostLoop::step per camera packet with the engine: N = -1 without the
//                      view, else with it and N pages as above. The frozen page's effect on
//                      the host's frame time is /2 against /1 and /-1.
// Each reports the median and p99 of single iterations (p50_us, p99_us).
// Ours first: httplib.h brings <resolv.h>, whose _res macro breaks Eigen's headers after it.
#include "bench_packets.hpp"
#include "rd/loop/host_loop.hpp"
#include "rd/soccer/engine.hpp"
#include "rd/view/view_link.hpp"

#include <benchmark/benchmark.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <optional>
#include <thread>
#include <vector>

namespace {

using namespace rd;

const std::vector<loop::Packet>& packets() {
    static const std::vector<loop::Packet> all = bench::match_packets(40.0);
    return all;
}

const soccer::Playbook& book() {
    static const soccer::Playbook b = soccer::load_playbook(RD_PLAYBOOK_DIR);
    return b;
}

void report_percentiles(benchmark::State& state, std::vector<double>& us) {
    if (us.empty()) return;
    std::sort(us.begin(), us.end());
    state.counters["p50_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

// A page reading the stream, counting messages.
class ReadingPage {
   public:
    explicit ReadingPage(int port) {
        thread_ = std::thread([this, port] {
            httplib::Client c("127.0.0.1", port);
            (void)c.Get("/events", [&](const char*, std::size_t) {
                ++chunks_;
                return !stop_.load();
            });
        });
    }
    ~ReadingPage() {
        stop_ = true;
        thread_.join();
    }
    [[nodiscard]] int chunks() const { return chunks_.load(); }

   private:
    std::atomic<bool> stop_{false};
    std::atomic<int> chunks_{0};
    std::thread thread_;
};

// A page that asked for the stream and froze: its receive buffer fills and stays full.
class FrozenPage {
   public:
    explicit FrozenPage(int port) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
        const int small = 4096;
        setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
        const std::string get = "GET /events HTTP/1.1\r\nHost: bench\r\n\r\n";
        connected_ = connected_ && write(fd_, get.data(), get.size()) == static_cast<ssize_t>(get.size());
    }
    ~FrozenPage() { close(fd_); }
    [[nodiscard]] bool connected() const { return connected_; }

   private:
    int fd_;
    bool connected_ = false;
};

// The server with 0, 1 or 2 pages (see the top); null with the error set on `state`.
struct Pages {
    std::unique_ptr<view::ViewServer> server;
    std::optional<ReadingPage> reading;
    std::optional<FrozenPage> frozen;
};

bool open_pages(benchmark::State& state, Pages& p, std::int64_t pages) {
    view::ViewOptions o;
    o.address = {"127.0.0.1", 0};
    o.write_timeout_s = 3600.0;  // the frozen page stays frozen for the whole run
    auto s = view::ViewServer::start(o);
    if (!s) {
        state.SkipWithError(s.message().c_str());
        return false;
    }
    p.server = std::move(s.value());
    const int port = std::stoi(p.server->url().substr(p.server->url().rfind(':') + 1));
    if (pages >= 1) p.reading.emplace(port);
    if (pages >= 2) {
        p.frozen.emplace(port);
        if (!p.frozen->connected()) state.SkipWithError("the frozen page did not connect");
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (p.server->stats().pages < static_cast<std::uint64_t>(pages) && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return p.server->stats().pages == static_cast<std::uint64_t>(pages);
}

// The snapshots and engine decisions of the first seconds, made once.
struct Recorded {
    std::vector<std::shared_ptr<const world::Snapshot>> snapshots;
    std::vector<soccer::Decision> decisions;
};

const Recorded& recorded() {
    static const Recorded r = [] {
        Recorded out;
        perception::Pipeline pipeline;
        soccer::Engine engine(book(), {});
        engine.set_max_robots(8);
        for (std::size_t i = 0; i < 2000; ++i) {
            auto s = pipeline.on_vision(packets()[i].receive_ns, packets()[i].bytes);
            if (!s) continue;
            out.decisions.push_back(engine.tick(*s));
            out.snapshots.push_back(std::move(s));
        }
        return out;
    }();
    return r;
}

void BM_ViewServe(benchmark::State& state) {
    Pages pages;
    if (!open_pages(state, pages, state.range(0))) return;
    const Recorded& r = recorded();
    world::WorldStore store;
    view::ViewLink link(*pages.server, "bench", {}, store);
    const loop::LoopHooks hooks = link.hooks();
    const loop::CommandBatch batch;
    std::vector<double> us;
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t k = i++ % r.snapshots.size();
        store.publish(r.snapshots[k]);  // the loop's, not the view's (outside the timing)
        const auto t0 = std::chrono::steady_clock::now();
        hooks.on_snapshot(*r.snapshots[k]);
        hooks.on_tick(*r.snapshots[k], r.decisions[k], batch);
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        // Frames come at the camera rate, not back to back: the encoder shares the cores.
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    report_percentiles(state, us);
    const auto st = pages.server->stats();
    state.counters["encoded"] = static_cast<double>(st.encoded);
    state.counters["sent"] = static_cast<double>(st.sent);
    state.counters["route_points"] = [&] {
        double n = 0;
        for (const auto& d : r.decisions.back().debug.robots) n += static_cast<double>(d.route_m.size());
        return n;
    }();
}
BENCHMARK(BM_ViewServe)->Arg(0)->Arg(1)->Arg(2)->Iterations(4000)->Unit(benchmark::kMicrosecond)->UseRealTime();

class EngineController final : public soccer::Controller {
   public:
    EngineController() : engine_(book(), {}) { engine_.set_max_robots(8); }
    soccer::Decision tick(const world::Snapshot& s) override { return engine_.tick(s); }

   private:
    soccer::Engine engine_;
};

void BM_HostFrame(benchmark::State& state) {
    const bool view = state.range(0) >= 0;
    Pages pages;
    if (view && !open_pages(state, pages, state.range(0))) return;
    perception::Pipeline pipeline;
    loop::ManualClock clock;
    world::WorldStore store;
    EngineController controller;
    loop::InProcessSink sink(64);
    std::optional<view::ViewLink> link;
    if (view) link.emplace(*pages.server, "bench", view::ViewTargets{&pipeline, nullptr, nullptr, {}}, store);
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink, nullptr, &store}, {},
                             link ? link->hooks() : loop::LoopHooks{});
    std::vector<double> us;
    std::size_t i = 0;
    for (auto _ : state) {
        if (i >= packets().size()) {
            state.SkipWithError("ran out of packets");
            break;
        }
        const loop::Packet& p = packets()[i++];
        clock.set(p.receive_ns + 200'000);
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(host_loop.step(p));
        if (link) link->apply_requests();
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    report_percentiles(state, us);
    state.counters["ticks"] = static_cast<double>(host_loop.stats().ticks);
    if (view) state.counters["encoded"] = static_cast<double>(pages.server->stats().encoded);
}
BENCHMARK(BM_HostFrame)
    ->Arg(-1)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(6000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
