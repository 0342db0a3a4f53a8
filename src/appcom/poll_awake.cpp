#include "appcom/poll_awake.hpp"

#include <sched.h>

namespace appcom {

int poll_awake(pollfd* fds, std::size_t count, std::chrono::microseconds spin, int timeout_ms) {
  const auto n = static_cast<nfds_t>(count);
  int ready = 0;
  if (spin.count() > 0 && timeout_ms != 0) {
    const auto until = std::chrono::steady_clock::now() + spin;
    while ((ready = ::poll(fds, n, 0)) == 0 && std::chrono::steady_clock::now() < until)
      sched_yield();
    if (ready != 0) return ready;
  }
  return ::poll(fds, n, timeout_ms);
}

}  // namespace appcom
