// param list | get | set over the robot's parameter table (rd/codec/param_specs.hpp).
#include <fmt/format.h>

#include <charconv>

#include "rd/bench/bench.hpp"
#include "rd/codec/param_specs.hpp"

namespace rd::bench {
namespace {

const char* status_text(codec::ParamStatus s) {
    switch (s) {
        case codec::ParamStatus::Ok: return "ok";
        case codec::ParamStatus::UnknownParameter: return "the robot does not know it (an older firmware?)";
        case codec::ParamStatus::ReadOnly: return "read-only";
        case codec::ParamStatus::OutOfRange: return "refused: out of range, or the module refused the value";
        case codec::ParamStatus::StorageError: return "in effect, but the robot cannot store it (flash fault)";
    }
    return "?";
}

// A parameter by name ("kicker.target") or id ("0x0200", "512").
const codec::ParamSpec* find(const std::string& which) {
    if (const auto* p = codec::find_param_spec(std::string_view(which))) return p;
    unsigned id = 0;
    const bool hex = which.size() > 2 && which[0] == '0' && (which[1] == 'x' || which[1] == 'X');
    const char* first = which.data() + (hex ? 2 : 0);
    const auto r = std::from_chars(first, which.data() + which.size(), id, hex ? 16 : 10);
    if (r.ec != std::errc() || r.ptr != which.data() + which.size() || id > 0xFFFF) return nullptr;
    return codec::find_param_spec(static_cast<std::uint16_t>(id));
}

std::string flags_text(const codec::ParamSpec& p) {
    std::string s;
    for (const auto f : {codec::ParamFlag::ReadOnly, codec::ParamFlag::Persisted, codec::ParamFlag::Integer})
        if (p.has(f)) s += (s.empty() ? "" : ",") + std::string(codec::to_string(f));
    return s;
}

std::string value_text(const codec::ParamSpec& p, float v) {
    const std::string unit = *p.unit != '\0' ? std::string(" ") + p.unit : "";
    return p.has(codec::ParamFlag::Integer) ? fmt::format("{:.0f}{}", v, unit) : fmt::format("{:g}{}", v, unit);
}

}  // namespace

Exit Bench::param_list() {
    if (!reached()) return unreached();
    out_.line(fmt::format("{:<6} {:<28} {:>14} {:<12} {:<20} {}", "id", "name", "value", "unit", "range", "flags"));
    for (const codec::ParamSpec& p : codec::param_specs()) {
        const auto a = read_param(p.id);
        if (!a.answered) return silent();
        const std::string value = a.value.status == codec::ParamStatus::Ok ? fmt::format("{:g}", a.value.value)
                                                                           : std::string(status_text(a.value.status));
        const std::string range = p.has(codec::ParamFlag::ReadOnly) ? "" : fmt::format("{:g}..{:g}", p.min, p.max);
        out_.line(
            fmt::format("0x{:04x} {:<28} {:>14} {:<12} {:<20} {}", p.id, p.name, value, p.unit, range, flags_text(p)));
    }
    return Exit::Ok;
}

Exit Bench::param_get(const std::string& which) {
    const codec::ParamSpec* p = find(which);
    if (p == nullptr) {
        out_.line("rd bench: no parameter '" + which + "' (rd bench ... param list shows them)");
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    const auto a = read_param(p->id);
    if (!a.answered) return silent();
    if (a.value.status != codec::ParamStatus::Ok) {
        out_.line(fmt::format("rd bench: {} {}: {}", who(), p->name, status_text(a.value.status)));
        return Exit::NotDone;
    }
    out_.line(fmt::format("{}: {} = {}", who(), p->name, value_text(*p, a.value.value)));
    return Exit::Ok;
}

Exit Bench::param_set(const std::string& which, const std::string& text) {
    const codec::ParamSpec* p = find(which);
    if (p == nullptr) {
        out_.line("rd bench: no parameter '" + which + "' (rd bench ... param list shows them)");
        return Exit::Usage;
    }
    float value = 0.0f;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
        out_.line("rd bench: '" + text + "' is not a number");
        return Exit::Usage;
    }
    if (p->has(codec::ParamFlag::ReadOnly)) {
        out_.line(fmt::format("rd bench: {} is read-only", p->name));
        return Exit::Usage;
    }
    if (!codec::param_value_valid(*p, value)) {
        out_.line(fmt::format("rd bench: {} takes {}{:g}..{:g} {}", p->name,
                              p->has(codec::ParamFlag::Integer) ? "whole numbers " : "", p->min, p->max, p->unit));
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    const auto before = read_param(p->id);
    if (!before.answered) return silent();
    const auto a = write_param(p->id, value);
    if (!a.answered) return silent();
    const std::string now = value_text(*p, a.value.value);
    if (a.value.status != codec::ParamStatus::Ok) {
        out_.line(
            fmt::format("rd bench: {} {} = {}: {}; it is {}", who(), p->name, text, status_text(a.value.status), now));
        return Exit::NotDone;
    }
    out_.line(fmt::format("{}: {} = {} (was {}){}", who(), p->name, now, value_text(*p, before.value.value),
                          p->has(codec::ParamFlag::Persisted) ? ", stored" : ""));
    return Exit::Ok;
}

}  // namespace rd::bench
