#pragma once
// `--view` on `rd perceive` and `rd replay`: the web view's server from the command line
// and [view], its URL printed when it starts.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "rd/config/host_config.hpp"
#include "rd/view/view_server.hpp"

namespace rd::app {

struct ViewFlags {
    bool enabled = false;                // --view
    std::optional<std::string> address;  // --view-address HOST:PORT (overrides [view] address)
    bool paused = false;                 // rd replay --paused: held at the first frame until the page says
};

// Null, with the reason on stderr (prefixed "rd COMMAND: "), when it cannot listen.
[[nodiscard]] std::unique_ptr<view::ViewServer> start_view(const ViewFlags& options, const config::HostConfig& host,
                                                           std::string_view command);

}  // namespace rd::app
