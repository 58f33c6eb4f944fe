#include "rd/config/load.hpp"

#include <fstream>
#include <sstream>

#include "rd/config/apply.hpp"

namespace rd::config {

LoadedConfig load_host_config(std::string_view text, std::string_view file_name) {
    LoadedConfig out;
    const ApplyResult r = apply(read_toml(text, file_name), host_sections(), out.config);
    for (const auto& e : r.errors) out.errors.push_back(format_error(file_name, e));
    out.keys_set = r.keys_set;
    return out;
}

LoadedConfig load_host_config_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        LoadedConfig out;
        out.errors.push_back(path + ": cannot open the configuration file");
        return out;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        LoadedConfig out;
        out.errors.push_back(path + ": cannot read the configuration file");
        return out;
    }
    return load_host_config(text.str(), path);
}

std::string format_host_config(const HostConfig& config) { return format_toml(host_sections(), config); }

bool same_values(const HostConfig& a, const HostConfig& b) {
    HostConfig x = a;
    HostConfig y = b;
    for (const auto& s : host_sections()) {
        for (const auto& k : s.keys) {
            if (k.get(x) != k.get(y)) return false;
        }
    }
    return true;
}

}  // namespace rd::config
