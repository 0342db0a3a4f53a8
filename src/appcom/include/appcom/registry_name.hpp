// Registry names: what asnd locates and spawns, what asnr registers under.
// They travel in requests and end up in argument vectors and file names, so
// the rule is strict, and one rule for every program.
#pragma once

#include <cstddef>
#include <string>

namespace appcom {

inline constexpr std::size_t kMaxRegistryNameLength = 64;

// A plain identifier: letters, digits, '-', '_' and '.', 1 to 64 characters,
// not starting with '-' (it would read as an option of the spawned registry)
// or '.' (it would name a hidden log file). On refusal why says what is wrong.
bool valid_registry_name(const std::string& name, std::string& why);

}  // namespace appcom
