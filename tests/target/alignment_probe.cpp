// Loads a 32-bit word from buf + argc - 1: aligned without arguments, misaligned with
// one. The SH2A raises an address error on a misaligned access and the GNU SH
// simulator stops the program with SIGBUS, so every target program that runs to its end
// made no misaligned access (its "misaligned load/store" statistic counts memory-access
// stalls, not misaligned accesses).
#include <cstdint>

namespace {

alignas(4) volatile std::uint8_t buf[8] = {1, 2, 3, 4, 5, 6, 7, 8};
volatile std::uint32_t sink;

}  // namespace

int main(int argc, char**) {
    const auto* word = reinterpret_cast<const volatile std::uint32_t*>(buf + (argc - 1));
    sink = *word;
    return 0;
}
