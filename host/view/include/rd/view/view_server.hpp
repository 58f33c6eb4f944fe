#pragma once
// The web view's server (cpp-httplib): the page and its scripts (embedded in the binary),
// one stream of frames per page (Server-Sent Events, GET /events), the settings a page
// sends back (POST /api/settings, see view_request.hpp) and the newest frame on request
// (GET /api/frame).
//
// The host never waits for a page. publish() puts the frame in a one-slot mailbox (the
// newest replaces one not yet taken: a pointer swap under a mutex) and returns. An encoder
// thread takes the newest frame at most max_rate_hz times a second and writes its message
// once for every page; each page's connection thread sends the newest message when its
// socket takes it. A slow page gets fewer frames; a frozen page holds only its own thread,
// until the write times out and the connection is dropped (the page reconnects).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rd/config/host_port.hpp"
#include "rd/result.hpp"
#include "rd/view/view_frame.hpp"
#include "rd/view/view_request.hpp"

namespace rd::view {

struct ViewOptions {
    config::HostPort address{"127.0.0.1", 8080};  // port 0: any free port (url() says which)
    double max_rate_hz = 60.0;                    // messages per second to a page at most
    int max_pages = 4;                            // streams at once; more are refused (503)
    double write_timeout_s = 2.0;                 // a page that takes nothing this long is dropped
};

struct ViewStats {
    std::uint64_t published = 0;         // frames the host gave
    std::uint64_t encoded = 0;           // messages written (at most max_rate_hz a second, with a page)
    std::uint64_t sent = 0;              // messages sent to pages, all pages together
    std::uint64_t pages = 0;             // streams open now
    std::uint64_t pages_refused = 0;     // over max_pages
    std::uint64_t requests = 0;          // settings taken from pages
    std::uint64_t requests_refused = 0;  // malformed
};

enum class ViewError : std::uint8_t { Listen };

class ViewServer {
   public:
    // Listens (and says why not: the address taken, not ours); serving starts at once.
    [[nodiscard]] static Result<std::unique_ptr<ViewServer>, ViewError> start(const ViewOptions& options);
    ~ViewServer();
    ViewServer(const ViewServer&) = delete;
    ViewServer& operator=(const ViewServer&) = delete;

    // "http://HOST:PORT/" with the port really taken.
    [[nodiscard]] const std::string& url() const;
    // Never blocks on a page: see above.
    void publish(ViewFrame frame);
    // The settings pages sent since the last call, in order.
    [[nodiscard]] std::vector<ViewRequest> take_requests();
    // Waits until a page sends a setting or the time is up (for a paused replay's loop).
    void wait_for_request(std::chrono::milliseconds timeout);
    [[nodiscard]] ViewStats stats() const;

    struct Impl;

   private:
    explicit ViewServer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace rd::view
