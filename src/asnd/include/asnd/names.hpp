// Registry names as asnd takes them, and text from the network made printable.
#pragma once

#include <string>

#include "appcom/registry_name.hpp"

namespace asnd {

using appcom::valid_registry_name;  // the rule every program shares

// Text from the network made fit for one log line or one error message:
// non-printable bytes become \xNN, and anything past max bytes becomes "...".
std::string printable(const std::string& text, std::size_t max = 200);

}  // namespace asnd
