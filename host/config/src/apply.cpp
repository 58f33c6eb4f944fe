#include "rd/config/apply.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rd::config::apply_detail {

namespace {

std::string range_text(const Range& r) {
    const bool has_lo = std::isfinite(r.lo);
    const bool has_hi = std::isfinite(r.hi);
    if (has_lo && has_hi) {
        return r.lo_open ? fmt::format(" greater than {} and at most {}", r.lo, r.hi)
                         : fmt::format(" from {} to {}", r.lo, r.hi);
    }
    if (has_lo) return r.lo_open ? fmt::format(" greater than {}", r.lo) : fmt::format(" of at least {}", r.lo);
    if (has_hi) return fmt::format(" of at most {}", r.hi);
    return "";
}

std::string got(const TomlItem& item) {
    if (!item.value) return "got " + a(item.type);
    return fmt::format("got {} ({})", toml_literal(*item.value), a(item.type));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string a(std::string_view noun) {
    const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
    return fmt::format("{} {}", vowel ? "an" : "a", noun);
}

std::string expected(Kind kind, const Range& range, std::string_view unit,
                     const std::vector<std::string_view>& choices) {
    const std::string in_unit = unit.empty() ? "" : fmt::format(" ({})", unit);
    switch (kind) {
        case Kind::Real: return "a number" + range_text(range) + in_unit;
        case Kind::Integer: return "an integer" + range_text(range) + in_unit;
        case Kind::Flag: return "true or false";
        case Kind::Text: return "a string";
        case Kind::Choice: {
            std::string list;
            for (const auto c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
            return "one of " + list;
        }
    }
    return "?";
}

std::optional<std::string> check(Kind kind, const Range& range, std::string_view unit,
                                 const std::vector<std::string_view>& choices, TextCheck text_check,
                                 const TomlItem& item, Value& out) {
    const std::string want = "expected " + expected(kind, range, unit, choices);
    const auto mismatch = [&] { return want + ", " + got(item); };
    if (!item.value) return mismatch();
    const Value& v = *item.value;
    switch (kind) {
        case Kind::Real: {
            double x = 0.0;
            if (const auto* d = std::get_if<double>(&v)) {
                x = *d;
            } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
                x = static_cast<double>(*i);
            } else {
                return mismatch();
            }
            if (!std::isfinite(x) || !range.contains(x)) return mismatch();
            out = x;
            return std::nullopt;
        }
        case Kind::Integer: {
            const auto* i = std::get_if<std::int64_t>(&v);
            if (i == nullptr || !range.contains(static_cast<double>(*i))) return mismatch();
            out = *i;
            return std::nullopt;
        }
        case Kind::Flag:
            if (!std::holds_alternative<bool>(v)) return mismatch();
            out = v;
            return std::nullopt;
        case Kind::Text: {
            const auto* s = std::get_if<std::string>(&v);
            if (s == nullptr) return mismatch();
            if (text_check != nullptr) {
                if (auto bad = text_check(*s)) return "expected " + *bad + ", " + got(item);
            }
            out = v;
            return std::nullopt;
        }
        case Kind::Choice: {
            const auto* s = std::get_if<std::string>(&v);
            if (s == nullptr || std::find(choices.begin(), choices.end(), *s) == choices.end()) return mismatch();
            out = v;
            return std::nullopt;
        }
    }
    return mismatch();
}

std::string suggest(std::string_view wrong, const std::vector<std::string>& candidates) {
    if (candidates.empty()) return "nothing is expected here";
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, wrong.size() / 3) + 1;
    std::string list;
    for (const auto& c : candidates) {
        list += (list.empty() ? "" : ", ") + c;
        const std::size_t d = edit_distance(wrong, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return (best.empty() ? "" : "did you mean '" + best + "'? ") + "expected one of: " + list;
}

}  // namespace rd::config::apply_detail
