#pragma once
// A TOML document checked against a schema and applied to a config: every unknown
// section or key, wrong type and out-of-range value is reported (all of them, in file
// order) with its position and what was expected; the values that pass are set, the
// rest keep their defaults.
#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "rd/config/schema.hpp"
#include "rd/config/toml_items.hpp"

namespace rd::config {

struct ApplyResult {
    std::vector<ConfigError> errors;    // sorted by position
    std::vector<std::string> keys_set;  // dotted paths of the keys the file set
};

namespace apply_detail {

// What a key accepts, as the error messages say it ("a number from 0 to 5 (m/s^2)").
[[nodiscard]] std::string expected(Kind kind, const Range& range, std::string_view unit,
                                   const std::vector<std::string_view>& choices);
// Checks a file value against a key; nullopt and `out` set when it passes, else the message.
[[nodiscard]] std::optional<std::string> check(Kind kind, const Range& range, std::string_view unit,
                                               const std::vector<std::string_view>& choices, TextCheck text_check,
                                               const TomlItem& item, Value& out);
// "a float", "an integer"
[[nodiscard]] std::string a(std::string_view noun);
// "did you mean 'x'?" when one candidate is close, and the list of candidates.
[[nodiscard]] std::string suggest(std::string_view wrong, const std::vector<std::string>& candidates);

}  // namespace apply_detail

template <typename Root>
ApplyResult apply(const TomlDocument& doc, std::span<const Section<Root>> sections, Root& root) {
    ApplyResult result;
    if (doc.syntax) {
        result.errors.push_back(*doc.syntax);
        return result;
    }
    const auto section_named = [&](std::string_view path) -> const Section<Root>* {
        for (const auto& s : sections) {
            if (s.name == path) return &s;
        }
        return nullptr;
    };
    // The tables one level below `parent` ("" for the top level) that lead to sections.
    const auto next_level = [&](std::string_view parent) {
        std::vector<std::string> names;
        for (const auto& sec : sections) {
            const std::string_view n = sec.name;
            if (!parent.empty() && !(n.size() > parent.size() && n.starts_with(parent) && n[parent.size()] == '.')) {
                continue;
            }
            const std::size_t from = parent.empty() ? 0 : parent.size() + 1;
            const std::string child(n.substr(0, n.find('.', from)));
            if (std::find(names.begin(), names.end(), child) == names.end()) names.push_back(child);
        }
        return names;
    };
    const auto is_prefix = [&](std::string_view path) {
        return std::any_of(sections.begin(), sections.end(), [&](const auto& s) {
            const std::string_view n = s.name;
            return n.size() > path.size() && n.starts_with(path) && n[path.size()] == '.';
        });
    };
    std::vector<std::string> skipped;  // unknown tables: their contents are not reported again
    for (const TomlItem& item : doc.items) {
        const bool under_skipped = std::any_of(skipped.begin(), skipped.end(), [&](const std::string& p) {
            return item.path.size() > p.size() && item.path.starts_with(p) && item.path[p.size()] == '.';
        });
        if (under_skipped) continue;
        const std::size_t dot = item.path.rfind('.');
        const std::string parent = dot == std::string::npos ? "" : item.path.substr(0, dot);
        const std::string key = dot == std::string::npos ? item.path : item.path.substr(dot + 1);
        const Section<Root>* section = section_named(parent);
        if (item.is_table && (section_named(item.path) != nullptr || is_prefix(item.path))) continue;
        if (section == nullptr) {
            if (item.is_table) skipped.push_back(item.path);
            const auto candidates = next_level(parent);
            std::string what;
            if (section_named(item.path) != nullptr) {
                what = "[" + item.path + "] must be a table, got " + apply_detail::a(item.type);
            } else if (item.is_table) {
                what = "unknown section [" + item.path + "]; " + apply_detail::suggest(item.path, candidates);
            } else if (parent.empty()) {
                what = "'" + key + "' is outside every section; " + apply_detail::suggest(key, candidates);
            } else {
                what = "unknown key '" + key + "' in [" + parent + "]; " + apply_detail::suggest(item.path, candidates);
            }
            result.errors.push_back({item.at, what});
            continue;
        }
        const auto k =
            std::find_if(section->keys.begin(), section->keys.end(), [&](const Key<Root>& e) { return e.name == key; });
        if (k == section->keys.end()) {
            if (item.is_table) skipped.push_back(item.path);
            std::vector<std::string> candidates;
            for (const auto& e : section->keys) candidates.push_back(std::string(e.name));
            result.errors.push_back(
                {item.at, "unknown key '" + key + "' in [" + parent + "]; " + apply_detail::suggest(key, candidates)});
            continue;
        }
        Value v;
        if (auto bad = apply_detail::check(k->kind, k->range, k->unit, k->choices, k->check, item, v)) {
            result.errors.push_back({item.value_at, item.path + ": " + *bad});
            continue;
        }
        k->set(root, v);
        result.keys_set.push_back(item.path);
    }
    std::stable_sort(result.errors.begin(), result.errors.end(), [](const ConfigError& a, const ConfigError& b) {
        return a.at.line != b.at.line ? a.at.line < b.at.line : a.at.column < b.at.column;
    });
    return result;
}

// The config as a TOML file every key of the schema is in, each with its unit, range and help.
template <typename Root>
std::string format_toml(std::span<const Section<Root>> sections, Root root) {
    std::string out;
    for (const auto& s : sections) {
        if (!out.empty()) out += '\n';
        out += "# " + std::string(s.help) + "\n[" + std::string(s.name) + "]\n";
        for (const auto& k : s.keys) {
            out += std::string(k.name) + " = " + toml_literal(k.get(root)) + "  # " + std::string(k.help) + "; " +
                   apply_detail::expected(k.kind, k.range, k.unit, k.choices) + "\n";
        }
    }
    return out;
}

}  // namespace rd::config
