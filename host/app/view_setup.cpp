#include "view_setup.hpp"

#include <fmt/format.h>

namespace rd::app {

std::unique_ptr<view::ViewServer> start_view(const ViewFlags& options, const config::HostConfig& host,
                                             std::string_view command) {
    const std::string address = options.address.value_or(host.view.address);
    auto parsed = config::parse_host_port(address);
    if (!parsed) {
        fmt::print(stderr, "rd {}: --view-address {}\n", command, parsed.message());
        return nullptr;
    }
    view::ViewOptions v;
    v.address = parsed.value();
    v.max_rate_hz = host.view.max_rate_hz;
    v.max_pages = host.view.max_pages;
    auto server = view::ViewServer::start(v);
    if (!server) {
        fmt::print(stderr, "rd {}: view: {}\n", command, server.message());
        return nullptr;
    }
    // On stderr: a replay's stdout is a function of the log alone.
    fmt::print(stderr, "rd {}: view at {}\n", command, server.value()->url());
    return std::move(server.value());
}

}  // namespace rd::app
