#include "rd/view/view_server.hpp"

#include <fmt/format.h>
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "rd/view/assets.hpp"
#include "rd/view/view_message.hpp"

namespace rd::view {

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kKeepAlive = std::chrono::milliseconds(500);  // a stream with nothing new says so this often
constexpr int kSpareThreads = 4;                             // for the page's files and settings
// Each page's send buffer (not the kernel's autotuned megabytes): a slow page gets the
// newest frames rather than a backlog of old ones, and a frozen one fills it in a few frames.
constexpr int kSendBufferBytes = 64 * 1024;

}  // namespace

struct ViewServer::Impl {
    ViewOptions options;
    httplib::Server http;
    std::string url;
    std::thread listener;
    std::thread encoder;

    // The host's side: the newest frame not yet taken.
    std::mutex in_mutex;
    std::condition_variable in_ready;
    ViewFrame incoming;
    bool fresh = false;
    bool wanted = false;  // a page joined: send it the newest frame at once
    bool stopping = false;
    // The encoder waits for a frame (not in its pause between messages): only then does
    // publish() wake it, so the host wakes another thread at most max_rate_hz times a
    // second, and never without a page (a woken thread may take the host's core).
    bool encoder_waiting = false;
    ViewFrame newest;  // the encoder's (or /api/frame's) last frame

    // The pages' side: the newest message, once for all.
    std::mutex out_mutex;
    std::condition_variable out_ready;
    std::shared_ptr<const std::string> message;  // "data: {...}\n\n"
    std::uint64_t message_number = 0;

    std::mutex request_mutex;
    std::condition_variable request_ready;
    std::vector<ViewRequest> requests;

    // Counters, each on its own: the host's publish() touches only its own.
    std::atomic<std::uint64_t> published{0}, encoded{0}, sent{0}, pages_refused{0}, requests_taken{0},
        requests_refused{0};
    std::atomic<int> pages{0};

    void encode_loop();
    void serve_stream(httplib::Response& res);
    void serve_settings(const httplib::Request& req, httplib::Response& res);
};

void ViewServer::Impl::encode_loop() {
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.max_rate_hz));
    auto next = Clock::now();
    for (;;) {
        ViewFrame frame;
        {
            std::unique_lock lock(in_mutex);
            encoder_waiting = true;
            in_ready.wait(lock, [&] { return stopping || wanted || (fresh && pages.load() > 0); });
            encoder_waiting = false;
            if (stopping) return;
            if (fresh) {
                newest = std::move(incoming);
                incoming = {};
                fresh = false;
            }
            wanted = false;
            frame = newest;
        }
        if (!frame.status) continue;  // nothing published yet
        auto text = std::make_shared<std::string>("data: ");
        text->append(to_message(frame));
        text->append("\n\n");
        {
            const std::lock_guard lock(out_mutex);
            message = std::move(text);
            ++message_number;
        }
        out_ready.notify_all();
        encoded.fetch_add(1, std::memory_order_relaxed);
        // At most max_rate_hz: frames published meanwhile wait in the mailbox (the newest wins).
        next = std::max(next + period, Clock::now());
        std::unique_lock lock(in_mutex);
        in_ready.wait_until(lock, next, [&] { return stopping; });
        if (stopping) return;
    }
}

void ViewServer::Impl::serve_stream(httplib::Response& res) {
    if (pages.fetch_add(1) >= options.max_pages) {
        pages.fetch_sub(1);
        pages_refused.fetch_add(1, std::memory_order_relaxed);
        res.status = 503;
        res.set_content("too many pages watching (max_pages)\n", "text/plain");
        return;
    }
    {
        const std::lock_guard lock(in_mutex);
        wanted = true;
    }
    in_ready.notify_one();
    res.set_header("Cache-Control", "no-store");
    auto last = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, last](std::size_t, httplib::DataSink& sink) {
            std::shared_ptr<const std::string> text;
            {
                std::unique_lock lock(out_mutex);
                out_ready.wait_for(lock, kKeepAlive, [&] { return message_number != *last || stopping; });
                if (stopping) return false;
                if (message_number != *last) {
                    text = message;
                    *last = message_number;
                }
            }
            if (!text) return sink.write(": idle\n\n", 8);  // finds a page that has gone
            if (!sink.write(text->data(), text->size())) return false;
            sent.fetch_add(1, std::memory_order_relaxed);
            return true;
        },
        [this](bool) { pages.fetch_sub(1); });
}

void ViewServer::Impl::serve_settings(const httplib::Request& req, httplib::Response& res) {
    auto parsed = parse_requests(req.body);
    if (!parsed) {
        requests_refused.fetch_add(1, std::memory_order_relaxed);
        res.status = 400;
        res.set_content(nlohmann::json{{"error", parsed.message()}}.dump(), "application/json");
        return;
    }
    {
        const std::lock_guard lock(request_mutex);
        for (auto& r : parsed.value()) requests.push_back(std::move(r));
    }
    request_ready.notify_all();
    requests_taken.fetch_add(parsed.value().size(), std::memory_order_relaxed);
    res.set_content("{\"ok\":true}", "application/json");
}

Result<std::unique_ptr<ViewServer>, ViewError> ViewServer::start(const ViewOptions& options) {
    auto impl = std::make_unique<Impl>();
    impl->options = options;
    Impl* p = impl.get();
    const std::size_t threads = static_cast<std::size_t>(std::max(1, options.max_pages)) + kSpareThreads;
    p->http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
    const auto write_timeout =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::duration<double>(options.write_timeout_s));
    p->http.set_write_timeout(write_timeout.count() / 1'000'000, write_timeout.count() % 1'000'000);
    p->http.set_socket_options([](socket_t sock) {
        // SO_REUSEADDR (a restart finds the port free), not httplib's SO_REUSEPORT: a second
        // rd on the same port must be refused, not share the pages with the first.
        const int yes = 1;
        setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
        setsockopt(sock, SOL_SOCKET, SO_SNDBUF, &kSendBufferBytes,
                   sizeof kSendBufferBytes);  // accepted sockets inherit it
    });
    p->http.Get("/events", [p](const httplib::Request&, httplib::Response& res) { p->serve_stream(res); });
    p->http.Post("/api/settings",
                 [p](const httplib::Request& req, httplib::Response& res) { p->serve_settings(req, res); });
    p->http.Get("/api/frame", [p](const httplib::Request&, httplib::Response& res) {
        ViewFrame frame;
        {
            const std::lock_guard lock(p->in_mutex);
            frame = p->fresh ? p->incoming : p->newest;
        }
        if (!frame.status) {
            res.status = 404;
            res.set_content("{\"error\":\"no frame yet\"}", "application/json");
            return;
        }
        res.set_content(to_message(frame), "application/json");
    });
    p->http.Get(R"(/[a-z.]*)", [](const httplib::Request& req, httplib::Response& res) {
        const auto asset = find_asset(req.path);
        if (!asset) {
            res.status = 404;
            return;
        }
        res.set_content(reinterpret_cast<const char*>(asset->bytes.data()), asset->bytes.size(),
                        std::string(asset->content_type));
    });
    int port = options.address.port;
    if (port == 0) {
        port = p->http.bind_to_any_port(options.address.host);
    } else if (!p->http.bind_to_port(options.address.host, port)) {
        port = -1;
    }
    if (port < 0) {
        return fail(ViewError::Listen, fmt::format("cannot listen on {}:{} (taken, or not an address of this machine)",
                                                   options.address.host, options.address.port));
    }
    p->url = fmt::format("http://{}:{}/", options.address.host, port);
    p->listener = std::thread([p] { p->http.listen_after_bind(); });
    // Serving before we return: httplib's stop() before its loop has started would not stop it.
    for (int i = 0; i < 2000 && !p->http.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    p->encoder = std::thread([p] { p->encode_loop(); });
    return std::unique_ptr<ViewServer>(new ViewServer(std::move(impl)));
}

ViewServer::ViewServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ViewServer::~ViewServer() {
    {
        const std::lock_guard in(impl_->in_mutex);
        const std::lock_guard out(impl_->out_mutex);
        impl_->stopping = true;
    }
    impl_->in_ready.notify_all();
    impl_->out_ready.notify_all();
    impl_->http.stop();
    impl_->listener.join();
    impl_->encoder.join();
}

const std::string& ViewServer::url() const { return impl_->url; }

void ViewServer::publish(ViewFrame frame) {
    ViewFrame replaced;  // released outside the lock
    bool wake = false;
    {
        const std::lock_guard lock(impl_->in_mutex);
        replaced = std::exchange(impl_->incoming, std::move(frame));
        impl_->fresh = true;
        wake = impl_->encoder_waiting && impl_->pages.load() > 0;
        if (wake) impl_->encoder_waiting = false;
    }
    if (wake) impl_->in_ready.notify_one();
    impl_->published.fetch_add(1, std::memory_order_relaxed);
}

std::vector<ViewRequest> ViewServer::take_requests() {
    const std::lock_guard lock(impl_->request_mutex);
    return std::exchange(impl_->requests, {});
}

void ViewServer::wait_for_request(std::chrono::milliseconds timeout) {
    std::unique_lock lock(impl_->request_mutex);
    impl_->request_ready.wait_for(lock, timeout, [&] { return !impl_->requests.empty(); });
}

ViewStats ViewServer::stats() const {
    const Impl& i = *impl_;
    return {i.published.load(),
            i.encoded.load(),
            i.sent.load(),
            static_cast<std::uint64_t>(std::max(0, i.pages.load())),
            i.pages_refused.load(),
            i.requests_taken.load(),
            i.requests_refused.load()};
}

}  // namespace rd::view
