// poll(2) for a wait whose answer usually comes within microseconds: first
// without sleeping, for up to `spin`, yielding the core between polls to
// any process with work to do; then asleep for up to timeout_ms (-1: no
// limit). Waking a sleeping process costs about as much as a loopback reply
// takes on a virtual machine. Returns what poll(2) returns.
#pragma once

#include <poll.h>

#include <chrono>
#include <cstddef>

namespace appcom {

int poll_awake(pollfd* fds, std::size_t count, std::chrono::microseconds spin, int timeout_ms);

}  // namespace appcom
