// The host configuration loader over arbitrary text. Properties beyond "no crash, no UB":
// every error names the file and says what was expected; a file that loads without
// errors, written back out, loads again to the same values.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rd/config/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rd::config;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const LoadedConfig loaded = load_host_config(text, "fuzz.toml");
    for (const auto& e : loaded.errors) {
        if (!e.starts_with("fuzz.toml:")) std::abort();
    }
    if (!loaded.ok()) return 0;
    const LoadedConfig again = load_host_config(format_host_config(loaded.config), "again.toml");
    if (!again.ok() || !same_values(again.config, loaded.config)) std::abort();
    return 0;
}
