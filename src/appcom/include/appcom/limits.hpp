// How many connections a daemon may hold open: what it was asked for, less
// what the process' descriptor limit cannot cover. A daemon that hit the
// system's fd limit could no longer open its logs or accept its own channel.
#pragma once

#include <cstddef>
#include <string>

namespace appcom {

inline constexpr std::size_t kDefaultMaxConnections = 1024;
// Descriptors kept back for logs, listeners, spawned children's pipes.
inline constexpr std::size_t kReservedDescriptors = 64;

// min(wanted, RLIMIT_NOFILE - kReservedDescriptors), at least 1. When the
// limit lowers the number, note (if given) receives a sentence saying so.
std::size_t connection_budget(std::size_t wanted, std::string* note = nullptr);

}  // namespace appcom
