#pragma once
// The radio a --radio URI names (uri.hpp): its transport opened, the Futaba modem
// protocol on it. Errors say what failed and what to check.
#include <memory>

#include "rd/radio/modem_radio.hpp"
#include "rd/radio/uri.hpp"

namespace rd::radio {

[[nodiscard]] Result<std::unique_ptr<Radio>, PortError> open_radio(const RadioUri& uri);
[[nodiscard]] Result<std::unique_ptr<Radio>, PortError> open_radio(std::string_view uri);

}  // namespace rd::radio
