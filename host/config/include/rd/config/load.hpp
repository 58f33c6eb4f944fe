#pragma once
// The host configuration file (TOML; every `rd` subcommand reads it with --config FILE).
// host/config/rd.toml documents every key with the built-in defaults. A key left out of
// a file keeps its default; a bad file is refused with every error at once, each as
// "file:line:column: what was expected".
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rd/config/host_config.hpp"
#include "rd/config/schema.hpp"

namespace rd::config {

struct LoadedConfig {
    HostConfig config;                  // defaults where the file is silent or wrong
    std::vector<std::string> errors;    // "file:line:column: message", in file order
    std::vector<std::string> keys_set;  // dotted paths the file set
    [[nodiscard]] bool ok() const { return errors.empty(); }
};

// Every section of the host configuration, in file order.
[[nodiscard]] std::span<const Section<HostConfig>> host_sections();

[[nodiscard]] LoadedConfig load_host_config(std::string_view text, std::string_view file_name);
[[nodiscard]] LoadedConfig load_host_config_file(const std::string& path);
// A complete file: every key, with its value, unit, range and help.
[[nodiscard]] std::string format_host_config(const HostConfig& config);
// Both configs hold the same value for every key of the schema.
[[nodiscard]] bool same_values(const HostConfig& a, const HostConfig& b);

}  // namespace rd::config
