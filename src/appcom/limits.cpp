#include "appcom/limits.hpp"

#include <sys/resource.h>

namespace appcom {

std::size_t connection_budget(std::size_t wanted, std::string* note) {
  rlimit rl{};
  if (getrlimit(RLIMIT_NOFILE, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return wanted;
  std::size_t fds = static_cast<std::size_t>(rl.rlim_cur);
  std::size_t room = fds > kReservedDescriptors + 1 ? fds - kReservedDescriptors : 1;
  if (wanted <= room) return wanted;
  if (note)
    *note = "connection limit lowered from " + std::to_string(wanted) + " to " + std::to_string(room) +
            ": the descriptor limit is " + std::to_string(fds) + " and " +
            std::to_string(kReservedDescriptors) + " are kept for logs and children";
  return room;
}

}  // namespace appcom
