#pragma once
// The JSON writer the snapshot walk drives (see snapshot_walk.hpp for the visitor's
// calls): objects for structs, [x, y] for vectors, null for an absent optional and for a
// number that is not finite, enums by name through label(e) (found by argument-dependent
// lookup: a module with its own enums writes label() beside them). One line, shortest
// round-trip numbers, strings that are not UTF-8 made safe.
#include <fmt/format.h>

#include <Eigen/Core>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "rd/vision/decode.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::world {

inline std::string_view label(vision::TeamColor c) { return c == vision::TeamColor::Blue ? "blue" : "yellow"; }
inline std::string_view label(referee::Phase p) { return referee::name(p); }
inline std::string_view label(referee::Stage s) { return referee::name(s); }
inline std::string_view label(referee::Command c) { return referee::name(c); }
inline std::string_view label(codec::KickerState k) { return codec::to_string(k); }
inline std::string_view label(TelemetrySource s) { return s == TelemetrySource::Robot ? "robot" : "simulator"; }
inline std::string_view label(codec::KickKind k) {
    return k == codec::KickKind::Straight ? "straight" : k == codec::KickKind::Chip ? "chip" : "none";
}
inline std::string_view label(referee::GameEventType t) { return referee::name(t); }
inline std::string_view label(referee::MatchType m) { return referee::name(m); }
inline std::string_view label(referee::HullColor h) { return referee::name(h); }

template <std::size_t N, typename E>
std::string_view from_table(const std::array<std::string_view, N>& names, E e) {
    const auto i = static_cast<std::size_t>(e);
    return i < N ? names[i] : "unknown";
}
inline std::string_view label(vision::FieldShape s) { return vision::name(s); }
inline std::string_view label(vision::SizeSource s) {
    static constexpr std::array<std::string_view, 4> kNames{"default", "message", "lines", "legacy"};
    return from_table(kNames, s);
}
inline std::string_view label(vision::VisionSource s) {
    static constexpr std::array<std::string_view, 6> kNames{"unknown",          "other", "ssl-vision",
                                                            "vision-processor", "grsim", "erforce-sim"};
    return from_table(kNames, s);
}

// Length of the valid UTF-8 sequence at s[i], or 0 (strings from the wire need not be UTF-8).
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned lead = b(i);
    const std::size_t n = lead < 0x80           ? 1
                          : (lead >> 5) == 0x6  ? 2
                          : (lead >> 4) == 0xe  ? 3
                          : (lead >> 3) == 0x1e ? 4
                                                : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(i + k) & 0xc0u) != 0x80u) return 0;
    }
    return n;
}

class JsonWriter {
   public:
    explicit JsonWriter(std::size_t reserve) { out_.reserve(reserve); }

    template <typename T>
    void leaf(std::string_view name, const T& x) {
        key(name);
        if constexpr (std::is_same_v<T, double>) {
            number(x);
        } else if constexpr (std::is_same_v<T, float>) {
            if (std::isfinite(x)) {
                chars(x);  // the shortest text that reads back to the same float
            } else {
                out_ += "null";
            }
        } else if constexpr (std::is_same_v<T, bool>) {
            out_ += x ? "true" : "false";
        } else if constexpr (std::is_enum_v<T>) {
            string(label(x));
        } else if constexpr (std::is_integral_v<T>) {
            chars(+x);
        } else if constexpr (std::is_same_v<T, std::string>) {
            string(x);
        } else {
            static_assert(std::is_same_v<T, Eigen::Vector2d> || std::is_same_v<T, Eigen::Vector3d>,
                          "a leaf type the JSON writer does not know");
            out_ += '[';
            for (Eigen::Index i = 0; i < x.size(); ++i) {
                if (i > 0) out_ += ',';
                number(x[i]);
            }
            out_ += ']';
        }
    }
    void begin_object(std::string_view name) {
        key(name);
        out_ += '{';
        first_.push_back(true);
    }
    void end_object() {
        out_ += '}';
        first_.pop_back();
    }
    template <typename O>
    void optional(std::string_view name, const O& o) {
        if (o) return;  // the value follows under the same name
        key(name);
        out_ += "null";
    }
    template <typename R>
    void begin_array(std::string_view name, const R&) {
        key(name);
        out_ += '[';
        first_.push_back(true);
    }
    void end_array() {
        out_ += ']';
        first_.pop_back();
    }

    [[nodiscard]] std::string take() { return std::move(out_); }

   private:
    // Inside an object every value has a name; inside an array none has.
    void key(std::string_view name) {
        if (first_.empty()) return;
        if (!first_.back()) out_ += ',';
        first_.back() = false;
        if (!name.empty()) {
            string(name);
            out_ += ':';
        }
    }
    void number(double x) {
        if (std::isfinite(x)) {
            chars(x);  // the shortest text that reads back to the same double
        } else {
            out_ += "null";  // JSON has no NaN or infinity
        }
    }
    template <typename N>
    void chars(N x) {
        std::array<char, 32> buf{};
        const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), x).ptr;
        out_.append(buf.data(), end);
    }
    void string(std::string_view s) {
        out_ += '"';
        for (std::size_t i = 0; i < s.size();) {
            std::size_t plain = i;  // a run of characters that go out as they are
            while (plain < s.size() && needs_no_escape(s[plain])) ++plain;
            out_.append(s.substr(i, plain - i));
            i = plain;
            if (i == s.size()) break;
            const char c = s[i];
            const std::size_t n = utf8_length(s, i);
            if (n == 0) {
                out_ += "\\ufffd";  // not UTF-8: the replacement character
                ++i;
            } else if (n > 1) {
                out_.append(s.substr(i, n));
                i += n;
            } else {
                if (c == '"' || c == '\\') {
                    out_ += '\\';
                    out_ += c;
                } else {
                    fmt::format_to(std::back_inserter(out_), "\\u{:04x}", static_cast<unsigned>(c));
                }
                ++i;
            }
        }
        out_ += '"';
    }
    static bool needs_no_escape(char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u < 0x80 && c != '"' && c != '\\';
    }

    std::string out_;
    std::vector<bool> first_;
};

}  // namespace rd::world
