#pragma once
// The page's files (host/view/web), embedded in the binary at build time: no files to
// install, no build step for the page.
#include <optional>
#include <span>
#include <string_view>

namespace rd::view {

struct Asset {
    std::string_view content_type;
    std::span<const unsigned char> bytes;
};

// By URL path: "/" is the page; nullopt for anything else.
[[nodiscard]] std::optional<Asset> find_asset(std::string_view path);

}  // namespace rd::view
