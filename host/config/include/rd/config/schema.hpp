#pragma once
// The configuration file's schema as data: one small table per section, one line per
// key (key, field, unit, range, help). The loader (load.hpp) checks a file against it
// and the formatter writes a file from it, so adding a section is a table and one line
// in the list of sections. A section binds one struct inside the root config:
//
//   using Ball = Bind<HostConfig, &HostConfig::tracker, &tracker::TrackerConfig::ball>;
//   Section<HostConfig> ball{"tracker.ball", "The ball filter", member_count(...), {
//       Ball::real<&tracker::BallConfig::rolling_decel_mps2>("rolling_decel_mps2", "m/s^2", {0.0, 5.0}, "..."),
//   }};
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rd::config {

// A value as the file holds it.
using Value = std::variant<double, std::int64_t, bool, std::string>;

enum class Kind : std::uint8_t { Real, Integer, Flag, Text, Choice };

struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;  // lo itself is not allowed (e.g. "greater than 0")

    [[nodiscard]] bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && x <= hi; }
};

inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true};  // greater than 0
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity()};

// What a text value must look like; nullopt when fine, else what was expected.
using TextCheck = std::optional<std::string> (*)(std::string_view);

template <typename E>
struct Choice {
    std::string_view name;
    E value;
};

template <typename Root>
struct Key {
    std::string_view name;  // the TOML key
    std::string_view unit;  // "" when none
    std::string_view help;
    Kind kind = Kind::Real;
    Range range{};                          // Real, Integer
    std::vector<std::string_view> choices;  // Choice
    TextCheck check = nullptr;              // Text
    Value (*get)(Root&) = nullptr;
    void (*set)(Root&, const Value&) = nullptr;  // the value has passed the checks above
};

template <typename Root>
struct Section {
    std::string_view name;  // dotted: "tracker.ball" is the table [tracker.ball]
    std::string_view help;
    std::size_t members = 0;  // of the struct it binds: every member must have a key (tested)
    std::vector<Key<Root>> keys;
};

// Keys of the struct reached from Root by the member pointers Path (none: Root itself).
template <typename Root, auto... Path>
struct Bind {
    static auto& at(Root& root) { return (root.*....*Path); }

    template <auto Member>
    static Key<Root> real(std::string_view name, std::string_view unit, Range range, std::string_view help) {
        Key<Root> k{name, unit, help, Kind::Real, range, {}, nullptr, nullptr, nullptr};
        k.get = [](Root& r) -> Value { return static_cast<double>(at(r).*Member); };
        k.set = [](Root& r, const Value& v) { at(r).*Member = std::get<double>(v); };
        return k;
    }

    template <auto Member>
    static Key<Root> integer(std::string_view name, std::string_view unit, Range range, std::string_view help) {
        Key<Root> k{name, unit, help, Kind::Integer, range, {}, nullptr, nullptr, nullptr};
        k.get = [](Root& r) -> Value { return static_cast<std::int64_t>(at(r).*Member); };
        k.set = [](Root& r, const Value& v) {
            using T = std::remove_reference_t<decltype(at(r).*Member)>;
            at(r).*Member = static_cast<T>(std::get<std::int64_t>(v));
        };
        return k;
    }

    template <auto Member>
    static Key<Root> flag(std::string_view name, std::string_view help) {
        Key<Root> k{name, "", help, Kind::Flag, {}, {}, nullptr, nullptr, nullptr};
        k.get = [](Root& r) -> Value { return static_cast<bool>(at(r).*Member); };
        k.set = [](Root& r, const Value& v) { at(r).*Member = std::get<bool>(v); };
        return k;
    }

    template <auto Member>
    static Key<Root> text(std::string_view name, TextCheck check, std::string_view help) {
        Key<Root> k{name, "", help, Kind::Text, {}, {}, check, nullptr, nullptr};
        k.get = [](Root& r) -> Value { return std::string(at(r).*Member); };
        k.set = [](Root& r, const Value& v) { at(r).*Member = std::get<std::string>(v); };
        return k;
    }

    // Table: a static array of Choice<E>{name, value}.
    template <auto Member, const auto& Table>
    static Key<Root> choice(std::string_view name, std::string_view help) {
        Key<Root> k{name, "", help, Kind::Choice, {}, {}, nullptr, nullptr, nullptr};
        for (const auto& c : Table) k.choices.push_back(c.name);
        k.get = [](Root& r) -> Value {
            for (const auto& c : Table) {
                if (c.value == at(r).*Member) return std::string(c.name);
            }
            return std::string("?");
        };
        k.set = [](Root& r, const Value& v) {
            for (const auto& c : Table) {
                if (c.name == std::get<std::string>(v)) at(r).*Member = c.value;
            }
        };
        return k;
    }
};

}  // namespace rd::config
