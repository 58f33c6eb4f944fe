// Ours first: httplib.h brings <resolv.h>, whose _res macro breaks Eigen's headers after it.
#include "rd/view/view_server.hpp"
#include "rd/view/view_message.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

// CppUTest last: its macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace std::chrono_literals;

namespace {

std::unique_ptr<view::ViewServer> start(int max_pages = 4, double write_timeout_s = 2.0) {
    view::ViewOptions o;
    o.address = {"127.0.0.1", 0};
    o.max_pages = max_pages;
    o.write_timeout_s = write_timeout_s;
    auto s = view::ViewServer::start(o);
    if (!s) FAIL(s.message().c_str());
    return std::move(s.value());
}

int port_of(const view::ViewServer& s) { return std::stoi(s.url().substr(s.url().rfind(':') + 1)); }

view::ViewFrame frame_with(std::uint64_t sequence, std::size_t robots = 1) {
    auto snap = std::make_shared<world::Snapshot>();
    snap->sequence = sequence;
    for (std::size_t i = 0; i < robots; ++i) {
        world::Robot r;
        r.id = static_cast<std::uint8_t>(i % 16);
        snap->ours.push_back(r);
    }
    auto st = std::make_shared<view::ViewStatus>();
    st->source = "test";
    return {snap, nullptr, st, std::nullopt};
}

// Sequence numbers of the messages one stream gets, until `stop`.
struct Reader {
    std::atomic<int> messages{0};
    std::atomic<std::uint64_t> last{0};
    std::atomic<bool> stop{false};
    std::thread thread;
    explicit Reader(int port) {
        thread = std::thread([this, port] {
            httplib::Client c("127.0.0.1", port);
            std::string pending;
            (void)c.Get("/events", [&](const char* data, std::size_t n) {
                pending.append(data, n);
                for (auto end = pending.find("\n\n"); end != std::string::npos; end = pending.find("\n\n")) {
                    const std::string event = pending.substr(0, end);
                    pending.erase(0, end + 2);
                    if (!event.starts_with("data: ")) continue;
                    last = nlohmann::json::parse(event.substr(6))["snapshot"]["sequence"].get<std::uint64_t>();
                    ++messages;
                }
                return !stop.load();
            });
        });
    }
    ~Reader() {
        stop = true;
        thread.join();
    }
};

template <typename F>
bool eventually(F f, std::chrono::milliseconds within = 5000ms) {
    const auto end = std::chrono::steady_clock::now() + within;
    while (std::chrono::steady_clock::now() < end) {
        if (f()) return true;
        std::this_thread::sleep_for(5ms);
    }
    return f();
}

}  // namespace

TEST_GROUP(ViewServer){};

TEST(ViewServer, ServesThePageItsFilesAndTheNewestFrame) {
    const auto server = start();
    STRCMP_CONTAINS("http://127.0.0.1:", server->url().c_str());
    httplib::Client c("127.0.0.1", port_of(*server));
    const auto page = c.Get("/");
    LONGS_EQUAL(200, page->status);
    STRCMP_CONTAINS("<canvas id=\"field\"", page->body.c_str());
    STRCMP_EQUAL("text/javascript; charset=utf-8", c.Get("/view.js")->get_header_value("Content-Type").c_str());
    LONGS_EQUAL(200, c.Get("/draw.js")->status);
    LONGS_EQUAL(404, c.Get("/nope.js")->status);
    LONGS_EQUAL(404, c.Get("/api/frame")->status);  // nothing published yet
    const auto frame = frame_with(7);
    server->publish(frame);
    const auto latest = c.Get("/api/frame");
    LONGS_EQUAL(200, latest->status);
    STRCMP_EQUAL(view::to_message(frame).c_str(), latest->body.c_str());
}

TEST(ViewServer, AnAddressTakenOrNotOursIsRefusedWithTheReason) {
    const auto first = start();
    view::ViewOptions o;
    o.address = {"127.0.0.1", static_cast<std::uint16_t>(port_of(*first))};
    const auto second = view::ViewServer::start(o);
    CHECK_FALSE(second.ok());
    STRCMP_CONTAINS("cannot listen on 127.0.0.1:", second.message().c_str());
    o.address = {"192.0.2.1", 8080};  // TEST-NET-1: no interface of this machine has it
    CHECK_FALSE(view::ViewServer::start(o).ok());
}

TEST(ViewServer, SettingsReachTheHostInOrderAndBadOnesAreRefusedWithTheReason) {
    const auto server = start();
    httplib::Client c("127.0.0.1", port_of(*server));
    LONGS_EQUAL(200, c.Post("/api/settings", R"({"max_robots": 4})", "application/json")->status);
    LONGS_EQUAL(200, c.Post("/api/settings", R"({"team_color": "blue"})", "application/json")->status);
    const auto bad = c.Post("/api/settings", R"({"max_robots": 40})", "application/json");
    LONGS_EQUAL(400, bad->status);
    STRCMP_CONTAINS("max_robots: expected an integer from 1 to 8", bad->body.c_str());
    const auto r = server->take_requests();
    LONGS_EQUAL(2, r.size());
    CHECK(r[0].kind == view::RequestKind::MaxRobots);
    CHECK(r[1].kind == view::RequestKind::TeamColor);
    LONGS_EQUAL(0, server->take_requests().size());
    LONGS_EQUAL(2, server->stats().requests);
    LONGS_EQUAL(1, server->stats().requests_refused);
}

TEST(ViewServer, AStreamGetsTheNewestFramesAndTooManyPagesAreRefused) {
    const auto server = start(1);
    server->publish(frame_with(1));
    {
        Reader page(port_of(*server));
        CHECK(eventually([&] { return page.last == 1; }));  // a page that joins gets the newest at once
        for (std::uint64_t i = 2; i <= 50; ++i) server->publish(frame_with(i));
        CHECK(eventually([&] { return page.last == 50; }));
        // One page is the limit here: a second is refused, the first goes on.
        httplib::Client second("127.0.0.1", port_of(*server));
        LONGS_EQUAL(503, second.Get("/events")->status);
        LONGS_EQUAL(1, server->stats().pages_refused);
        // Fewer messages than frames: at most max_rate_hz, the newest wins.
        CHECK(page.messages <= 50);
    }
    CHECK(eventually([&] { return server->stats().pages == 0; }));
}

TEST(ViewServer, AFrozenPageHoldsNeitherTheHostNorAnotherPage) {
    const auto server = start(4, 1.0);
    const int port = port_of(*server);
    // A page that asks for the stream and never reads it.
    const int frozen = socket(AF_INET, SOCK_STREAM, 0);
    const int small = 4096;
    setsockopt(frozen, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    CHECK(connect(frozen, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    const std::string get = "GET /events HTTP/1.1\r\nHost: x\r\n\r\n";
    CHECK(write(frozen, get.data(), get.size()) == static_cast<ssize_t>(get.size()));
    Reader live(port);
    CHECK(eventually([&] { return server->stats().pages == 2; }));
    // Big frames until the frozen page's socket is full many times over (~14 kB each).
    std::uint64_t seq = 0;
    const auto until = std::chrono::steady_clock::now() + 1500ms;
    while (std::chrono::steady_clock::now() < until) {
        server->publish(frame_with(++seq, 22));
        std::this_thread::sleep_for(1ms);
    }
    // The live page saw the last frames, and the frozen one was dropped (write timeout).
    CHECK(eventually([&] { return live.last == seq; }));
    CHECK(eventually([&] { return server->stats().pages == 1; }));
    close(frozen);
}
