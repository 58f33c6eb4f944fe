#include "rd/config/toml_items.hpp"

#include <fmt/format.h>

#include <iterator>

#if RD_TOML_COMPILED_IN
// The fuzz build compiles toml++ in. Its debug assertions are off there, as in the
// release library we link otherwise: toml++ 3.3.0 asserts a precondition of parse_key()
// that malformed table headers ("[\x02", "[[[1]]]") break, where the release library
// reports the parse error its next check finds (fixed upstream: tomlplusplus PR #301).
#define TOML_ASSERT(expr) static_cast<void>(0)
#endif
#include <toml++/toml.h>  // after the definition above

namespace rd::config {

namespace {

Position position(const toml::source_region& r) { return {r.begin.line, r.begin.column}; }

std::string_view type_name(toml::node_type t) {
    switch (t) {
        case toml::node_type::table: return "table";
        case toml::node_type::array: return "array";
        case toml::node_type::string: return "string";
        case toml::node_type::integer: return "integer";
        case toml::node_type::floating_point: return "float";
        case toml::node_type::boolean: return "boolean";
        case toml::node_type::date: return "date";
        case toml::node_type::time: return "time";
        case toml::node_type::date_time: return "date-time";
        case toml::node_type::none: break;
    }
    return "nothing";
}

std::optional<Value> value_of(const toml::node& n) {
    if (const auto* s = n.as_string()) return Value{std::string(s->get())};
    if (const auto* i = n.as_integer()) return Value{i->get()};
    if (const auto* f = n.as_floating_point()) return Value{f->get()};
    if (const auto* b = n.as_boolean()) return Value{b->get()};
    return std::nullopt;
}

void flatten(const toml::table& table, const std::string& prefix, std::vector<TomlItem>& out) {
    for (const auto& [key, node] : table) {
        TomlItem item;
        item.path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
        item.at = position(key.source());
        item.value_at = position(node.source());
        item.type = type_name(node.type());
        item.is_table = node.is_table();
        item.value = value_of(node);
        out.push_back(item);
        if (const auto* child = node.as_table()) flatten(*child, item.path, out);
    }
}

}  // namespace

std::string format_error(std::string_view file, const ConfigError& e) {
    if (e.at.line == 0) return fmt::format("{}: {}", file, e.message);
    return fmt::format("{}:{}:{}: {}", file, e.at.line, e.at.column, e.message);
}

TomlDocument read_toml(std::string_view text, std::string_view file) {
    TomlDocument doc;
    try {
        const toml::table root = toml::parse(text, file);
        flatten(root, "", doc.items);
    } catch (const toml::parse_error& e) {
        doc.syntax = ConfigError{position(e.source()), fmt::format("TOML syntax: {}", e.description())};
    }
    return doc;
}

std::string toml_literal(const Value& v) {
    if (const auto* d = std::get_if<double>(&v)) {
        if (std::isnan(*d)) return "nan";
        if (std::isinf(*d)) return *d > 0 ? "inf" : "-inf";
        std::string s = fmt::format("{}", *d);
        if (s.find_first_of(".e") == std::string::npos) s += ".0";
        return s;
    }
    if (const auto* i = std::get_if<std::int64_t>(&v)) return fmt::format("{}", *i);
    if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    std::string out = "\"";
    for (const char c : std::get<std::string>(v)) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7f) {
            fmt::format_to(std::back_inserter(out), "\\u{:04X}", static_cast<unsigned>(u));
        } else {
            out += c;
        }
    }
    out += '"';
    return out;
}

}  // namespace rd::config
