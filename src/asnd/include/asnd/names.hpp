// Registry names: what asnd accepts as the name of a registry.
#pragma once

#include <string>

namespace asnd {

inline constexpr std::size_t kMaxNameLength = 64;

// A plain identifier: letters, digits, '-', '_' and '.', 1 to 64 characters,
// not starting with '-' (it would read as an option of the spawned registry)
// or '.' (it would name a hidden log file). On refusal why says what is wrong.
bool valid_registry_name(const std::string& name, std::string& why);

// Text from the network made fit for one log line or one error message:
// non-printable bytes become \xNN, and anything past max bytes becomes "...".
std::string printable(const std::string& text, std::size_t max = 200);

}  // namespace asnd
