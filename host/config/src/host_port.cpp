#include "rd/config/host_port.hpp"

#include <arpa/inet.h>

#include <charconv>

namespace rd::config {

Result<HostPort, AddressError> parse_host_port(std::string_view text) {
    const auto refuse = [&](std::string_view why) {
        return fail(AddressError::Malformed,
                    "'" + std::string(text) + "': " + std::string(why) + "; expected HOST:PORT, e.g. 127.0.0.1:8080");
    };
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) return refuse("no ':PORT'");
    const std::string_view host = text.substr(0, colon);
    const std::string_view port = text.substr(colon + 1);
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || value > 65535) {
        return refuse("the port is not a number from 0 to 65535");
    }
    HostPort out;
    out.port = static_cast<std::uint16_t>(value);
    if (host == "localhost") {
        out.host = "127.0.0.1";
        return out;
    }
    in_addr a{};
    if (inet_pton(AF_INET, std::string(host).c_str(), &a) != 1) return refuse("the host is not an IPv4 address");
    out.host = std::string(host);
    return out;
}

}  // namespace rd::config
