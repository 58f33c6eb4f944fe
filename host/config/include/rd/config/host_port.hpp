#pragma once
// "HOST:PORT" as the command line and the configuration file write an address to listen
// on: HOST an IPv4 address (dotted) or "localhost", PORT 0 to 65535 (0: any free port,
// the one taken is reported).
#include <cstdint>
#include <string>
#include <string_view>

#include "rd/result.hpp"

namespace rd::config {

struct HostPort {
    std::string host;  // dotted IPv4 ("localhost" becomes 127.0.0.1)
    std::uint16_t port = 0;
};

enum class AddressError : std::uint8_t { Malformed };

// The message says what was expected, e.g. "expected HOST:PORT, e.g. 127.0.0.1:8080".
[[nodiscard]] Result<HostPort, AddressError> parse_host_port(std::string_view text);

}  // namespace rd::config
