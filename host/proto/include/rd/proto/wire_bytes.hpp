#pragma once
// A generated message's bytes on the wire, as every encoder of ours sends or writes them.
#include <cstdint>
#include <vector>

namespace rd::proto {

template <typename Message>
[[nodiscard]] std::vector<std::uint8_t> bytes_of(const Message& m) {
    std::vector<std::uint8_t> out(m.ByteSizeLong());
    (void)m.SerializeToArray(out.data(), static_cast<int>(out.size()));
    return out;
}

}  // namespace rd::proto
