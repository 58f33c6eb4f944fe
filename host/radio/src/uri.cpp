#include "rd/radio/uri.hpp"

#include <charconv>

namespace rd::radio {
namespace {

Failure<UriError> bad(std::string_view text, const std::string& why) {
    return fail(UriError::Syntax, "--radio " + std::string(text) + ": " + why);
}

template <typename T>
bool number(std::string_view s, T& out, int base = 10) {
    if (s.empty()) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out, base);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool decimal(std::string_view s, double& out) {
    if (s.empty()) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view s, char by) {
    std::vector<std::string_view> parts;
    for (;;) {
        const auto at = s.find(by);
        parts.push_back(s.substr(0, at));
        if (at == std::string_view::npos) return parts;
        s.remove_prefix(at + 1);
    }
}

}  // namespace

Result<RadioUri, UriError> parse_radio_uri(std::string_view text) {
    RadioUri u;
    u.text = std::string(text);
    const auto colon = text.find(':');
    if (colon == std::string_view::npos)
        return bad(text, "expected KIND:WHERE (tty:/dev/ttyUSB0, usb:0403:6001, udp:HOST:PORT, sim:3)");
    const std::string_view kind = text.substr(0, colon);
    std::string_view rest = text.substr(colon + 1);
    std::string_view query;
    if (const auto q = rest.find('?'); q != std::string_view::npos) {
        query = rest.substr(q + 1);
        rest = rest.substr(0, q);
    }
    if (kind == "tty" || kind == "pty") {
        u.kind = UriKind::Tty;
        if (rest.empty()) return bad(text, "no device path");
        u.path = std::string(rest);
    } else if (kind == "usb") {
        u.kind = UriKind::Usb;
        const auto parts = split(rest, ':');
        if (parts.size() < 2 || parts.size() > 3 || parts[0].size() != 4 || parts[1].size() != 4 ||
            !number(parts[0], u.vid, 16) || !number(parts[1], u.pid, 16))
            return bad(text, "expected usb:VID:PID[:SERIAL] with 4 hex digits each (e.g. usb:0403:6001)");
        if (parts.size() == 3) {
            if (parts[2].empty()) return bad(text, "empty serial number");
            u.serial = std::string(parts[2]);
        }
    } else if (kind == "udp") {
        u.kind = UriKind::Udp;
        const auto at = rest.rfind(':');
        if (at == std::string_view::npos || at == 0 || !number(rest.substr(at + 1), u.port) || u.port == 0)
            return bad(text, "expected udp:HOST:PORT");
        u.host = std::string(rest.substr(0, at));
    } else if (kind == "sim") {
        u.kind = UriKind::Sim;
        for (const auto id : split(rest, ',')) {
            int n = -1;
            if (!number(id, n) || n < 0 || n > 15) return bad(text, "robot ids are 0..15, separated by commas");
            for (const int seen : u.sim_ids)
                if (seen == n) return bad(text, "robot " + std::to_string(n) + " twice");
            u.sim_ids.push_back(n);
        }
    } else if (kind == "grsim" || kind == "simctl") {
        u.kind = kind == "grsim" ? UriKind::Grsim : UriKind::SimControl;
        u.host = "127.0.0.1";
        if (!rest.empty()) {
            const auto at = rest.rfind(':');
            u.host = std::string(rest.substr(0, at));
            if (at != std::string_view::npos && (!number(rest.substr(at + 1), u.port) || u.port == 0))
                return bad(text, "expected " + std::string(kind) + ":HOST[:PORT] with a port 1..65535");
            if (u.host.empty()) return bad(text, "empty host");
        }
        if (u.kind == UriKind::Grsim && u.port == 0) u.port = 20011;
    } else {
        return bad(text, "unknown kind '" + std::string(kind) + "' (tty, pty, usb, udp, sim, grsim, simctl)");
    }
    if (query.empty()) return u;
    for (const auto option : split(query, '&')) {
        const auto eq = option.find('=');
        const std::string_view key = option.substr(0, eq);
        const std::string_view value = eq == std::string_view::npos ? std::string_view() : option.substr(eq + 1);
        const auto need = [](bool ok, const char* what) { return ok ? std::string() : std::string(what); };
        std::string problem;
        const bool simulator = u.kind == UriKind::Grsim || u.kind == UriKind::SimControl;
        if (simulator && key == "team") {
            problem = need(value == "yellow" || value == "blue", "team is yellow or blue");
            u.yellow = value == "yellow";
        } else if (simulator && key == "chip-angle") {
            problem = need(decimal(value, u.chip_angle_deg) && u.chip_angle_deg > 0.0 && u.chip_angle_deg < 90.0,
                           "chip-angle is between 0 and 90 degrees");
        } else if (u.kind == UriKind::Grsim && key == "status-port") {
            std::uint16_t port = 0;
            problem = need(number(value, port), "status-port is 0..65535 (0: do not listen)");
            u.status_port = port;
        } else if (simulator) {
            problem = "unknown option '" + std::string(key) + "' (team, chip-angle" +
                      (u.kind == UriKind::Grsim ? ", status-port)" : ")");
        } else if (key == "baud") {
            problem = need(number(value, u.baud) && u.baud >= 300 && u.baud <= 4000000, "baud is 300..4000000");
        } else if (key == "cable") {
            problem = need(value == "1" || value == "0", "cable is 0 or 1");
            u.cable = value == "1";
        } else if (key == "address-base") {
            problem = need(number(value, u.address_base) && u.address_base <= 239, "address-base is 0..239");
        } else if (key == "reply-ms") {
            problem =
                need(number(value, u.reply_ms) && u.reply_ms >= 10 && u.reply_ms <= 60000, "reply-ms is 10..60000");
        } else if (key == "chip" && u.kind == UriKind::Usb) {
            problem =
                need(value == "ftdi" || value == "cp210x" || value == "cdc-acm", "chip is ftdi, cp210x or cdc-acm");
            u.chip = std::string(value);
        } else if (key == "detach" && u.kind == UriKind::Usb) {
            problem = need(value == "1" || value == "0", "detach is 0 or 1");
            u.detach = value == "1";
        } else if (key == "interface" && u.kind == UriKind::Usb) {
            problem = need(number(value, u.interface) && u.interface >= 0 && u.interface <= 15, "interface is 0..15");
        } else if (key == "team" && u.kind == UriKind::Sim) {
            problem = need(number(value, u.sim_team) && u.sim_team >= 0 && u.sim_team <= 255, "team is 0..255");
        } else if (key == "speed" && u.kind == UriKind::Sim) {
            problem = need(decimal(value, u.sim_speed) && u.sim_speed >= 0.0 && u.sim_speed <= 1000.0,
                           "speed is 0..1000 (0: as fast as possible)");
        } else if (key == "seed" && u.kind == UriKind::Sim) {
            problem = need(number(value, u.sim_seed), "seed is a whole number");
        } else {
            problem = "unknown option '" + std::string(key) + "'";
        }
        if (!problem.empty()) return bad(text, problem);
    }
    return u;
}

}  // namespace rd::radio
