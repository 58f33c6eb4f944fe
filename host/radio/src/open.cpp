#include "rd/radio/open.hpp"

#include "rd/radio/cable_radio.hpp"
#include "rd/radio/simulator_radio.hpp"
#include "rd/radio/usb.hpp"
#include "rd/robot/sim_port.hpp"

namespace rd::radio {

Result<std::unique_ptr<Radio>, PortError> open_radio(const RadioUri& uri) {
    Result<std::unique_ptr<SerialPort>, PortError> port = fail(PortError::Unsupported, "no transport");
    switch (uri.kind) {
        case UriKind::Tty: port = open_tty(uri.path, uri.baud); break;
        case UriKind::Udp: port = open_udp(uri.host, uri.port); break;
        case UriKind::Usb: {
            UsbPortOptions o;
            o.vid = uri.vid;
            o.pid = uri.pid;
            o.serial = uri.serial;
            o.chip = uri.chip;
            o.baud = uri.baud;
            o.open = {uri.interface, uri.detach};
            port = open_usb(std::shared_ptr<UsbBackend>(make_libusb_backend()), o);
            break;
        }
        case UriKind::Grsim:
        case UriKind::SimControl: {
            if (!uri.yellow)
                return fail(PortError::Unsupported, "--radio " + uri.text + ": which team? add ?team=yellow or blue");
            const std::uint16_t p = uri.port != 0 ? uri.port : (*uri.yellow ? 10302 : 10301);
            auto udp = open_udp(uri.host, p);
            if (!udp) return fail(udp.error(), udp.message());
            std::unique_ptr<SerialPort> status;
            const std::uint16_t status_port = uri.status_port.value_or(*uri.yellow ? 30012 : 30011);
            if (uri.kind == UriKind::Grsim && status_port != 0) {
                auto l = open_udp_listener(status_port);
                if (!l)
                    return fail(l.error(), "--radio " + uri.text + ": grSim's robot status: " + l.message() +
                                               " (another client of this team? status-port=N, or 0 not to read it)");
                status = std::move(l.value());
            }
            SimulatorRadioConfig c;
            c.protocol = uri.kind == UriKind::Grsim ? SimulatorProtocol::Grsim : SimulatorProtocol::SimulationProtocol;
            c.yellow = *uri.yellow;
            c.chip_angle_deg = uri.chip_angle_deg;
            return std::unique_ptr<Radio>(
                std::make_unique<SimulatorRadio>(std::move(udp.value()), std::move(status), c));
        }
        case UriKind::Sim: {
            robot::DeskOptions d;
            d.ids = uri.sim_ids;
            d.team = uri.sim_team;
            d.baud = uri.baud;
            d.address_base = uri.address_base;
            d.speed = uri.sim_speed;
            d.seed = uri.sim_seed;
            d.cable = uri.cable;
            if (uri.cable && uri.sim_ids.size() != 1)
                return fail(PortError::Unsupported, "--radio " + uri.text + ": a cable reaches one robot: give one id");
            port = robot::open_sim_port(d);
            break;
        }
    }
    if (!port) return fail(port.error(), port.message());
    if (uri.cable)
        return std::unique_ptr<Radio>(
            std::make_unique<CableRadio>(std::move(port.value()), uri.baud, 0, uri.address_base));
    ModemRadioConfig config;
    config.modem.baud_rate = uri.baud;
    config.address_base = uri.address_base;
    config.reply_timeout_ns = std::int64_t{uri.reply_ms} * 1'000'000;
    return std::unique_ptr<Radio>(std::make_unique<ModemRadio>(std::move(port.value()), config));
}

Result<std::unique_ptr<Radio>, PortError> open_radio(std::string_view text) {
    auto uri = parse_radio_uri(text);
    if (!uri) return fail(PortError::Unsupported, uri.message());
    return open_radio(uri.value());
}

}  // namespace rd::radio
