#include "rd/world/digest.hpp"

#include <bit>
#include <string>
#include <type_traits>

#include "rd/world/snapshot_walk.hpp"

namespace rd::world {

namespace {

// FNV-1a over 64-bit words (every field, presence bit of every optional, length of every
// array), so a snapshot that differs in any field or in its shape hashes differently.
// Word by word rather than byte by byte: 8 times fewer multiplications; the xor-shift
// carries high bits down, which a multiplication alone never does.
class FnvVisitor {
   public:
    explicit FnvVisitor(std::uint64_t seed) : h_(seed) {}

    template <typename T>
    void leaf(std::string_view, const T& x) {
        if constexpr (std::is_same_v<T, double>) {
            u64(std::bit_cast<std::uint64_t>(x));
        } else if constexpr (std::is_same_v<T, bool>) {
            u64(x ? 1u : 0u);
        } else if constexpr (std::is_enum_v<T>) {
            u64(static_cast<std::uint64_t>(x));
        } else if constexpr (std::is_integral_v<T>) {
            u64(static_cast<std::uint64_t>(x));
        } else if constexpr (std::is_same_v<T, std::string>) {
            u64(x.size());
            for (const char c : x) u64(static_cast<unsigned char>(c));
        } else {
            static_assert(std::is_same_v<T, Eigen::Vector2d> || std::is_same_v<T, Eigen::Vector3d>,
                          "a leaf type the digest does not know");
            for (Eigen::Index i = 0; i < x.size(); ++i) u64(std::bit_cast<std::uint64_t>(x[i]));
        }
    }
    void begin_object(std::string_view) {}
    void end_object() {}
    template <typename O>
    void optional(std::string_view, const O& o) {
        u64(o ? 1u : 0u);
    }
    template <typename R>
    void begin_array(std::string_view, const R& r) {
        u64(r.size());
    }
    void end_array() {}

    [[nodiscard]] std::uint64_t value() const { return h_; }

   private:
    void u64(std::uint64_t v) {
        h_ ^= v;
        h_ *= 0x100000001b3ull;
        h_ ^= h_ >> 29;
    }
    std::uint64_t h_;
};

}  // namespace

std::uint64_t digest(const Snapshot& s, std::uint64_t seed) {
    FnvVisitor f(seed);
    walk(f, s);
    return f.value();
}

}  // namespace rd::world
