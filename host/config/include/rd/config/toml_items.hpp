#pragma once
// A TOML document as a flat list: every table and every value with its dotted path and
// where it is in the file (toml++ parses; only this file's .cpp includes it). Checking
// against a schema (apply.hpp) then needs no TOML library.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rd/config/schema.hpp"

namespace rd::config {

struct Position {
    std::uint32_t line = 0;  // 1-based; 0: unknown
    std::uint32_t column = 0;
};

struct ConfigError {
    Position at;
    std::string message;
};

// "file:line:column: message" (or "file: message" without a position).
[[nodiscard]] std::string format_error(std::string_view file, const ConfigError& e);

struct TomlItem {
    std::string path;   // "tracker.ball.rolling_decel_mps2"
    Position at;        // of the key
    Position value_at;  // of the value
    bool is_table = false;
    std::optional<Value> value;  // leaves of the four kinds the schema knows
    std::string_view type;       // TOML's name for the value's type ("string", "array", ...)
};

struct TomlDocument {
    std::vector<TomlItem> items;        // parents before their children
    std::optional<ConfigError> syntax;  // the document does not parse (then no items)
};

[[nodiscard]] TomlDocument read_toml(std::string_view text, std::string_view file);

// TOML text for a value (strings quoted and escaped, reals always with a '.' or exponent).
[[nodiscard]] std::string toml_literal(const Value& v);

}  // namespace rd::config
