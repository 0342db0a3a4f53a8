// Becoming a daemon so that a script can start asnd and connect at once: the
// command returns only when the daemon listens (or has failed, with its reason).
#pragma once

#include <string>

namespace asnd {

// Forks. The parent waits until the child calls detach_ready() or
// detach_failed() (or dies), prints what the child reported (the address on
// stdout, or the error on stderr) and exits 0 or 1; it never returns. The
// child returns after setsid(), with stdin and stdout on /dev/null and
// stderr on stderr_fd (or /dev/null when it is -1).
void detach(int stderr_fd);
void detach_ready(const std::string& address);
void detach_failed(const std::string& message);

}  // namespace asnd
