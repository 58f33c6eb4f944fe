// The --radio URI parser over arbitrary text: never crashes; what it accepts is
// consistent (ids in range and unique, ports non-zero, baud and chip angle in range), and what it
// refuses says why in a message naming the URI.
#include <cstdlib>
#include <string_view>

#include "rd/radio/uri.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto r = rd::radio::parse_radio_uri(text);
    if (!r) {
        if (r.message().rfind("--radio ", 0) != 0) std::abort();
        return 0;
    }
    const auto& u = r.value();
    if (u.baud < 300 || u.baud > 4000000 || u.address_base > 239) std::abort();
    switch (u.kind) {
        case rd::radio::UriKind::Tty:
            if (u.path.empty()) std::abort();
            break;
        case rd::radio::UriKind::Udp:
            if (u.port == 0 || u.host.empty()) std::abort();
            break;
        case rd::radio::UriKind::Sim:
            for (std::size_t i = 0; i < u.sim_ids.size(); ++i) {
                if (u.sim_ids[i] < 0 || u.sim_ids[i] > 15) std::abort();
                for (std::size_t j = i + 1; j < u.sim_ids.size(); ++j)
                    if (u.sim_ids[i] == u.sim_ids[j]) std::abort();
            }
            break;
        case rd::radio::UriKind::Usb:
            if (u.serial && u.serial->empty()) std::abort();
            break;
        case rd::radio::UriKind::Grsim:
            if (u.port == 0) std::abort();
            [[fallthrough]];
        case rd::radio::UriKind::SimControl:
            if (u.host.empty() || !(u.chip_angle_deg > 0.0 && u.chip_angle_deg < 90.0)) std::abort();
            break;
    }
    return 0;
}
