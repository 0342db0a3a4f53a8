// Becoming a daemon so that a script can start asnd and connect at once: the
// command returns only when the daemon listens (or has failed, with its reason).
#pragma once

#include <string>

namespace asnd {

// Forks. The parent waits until the child calls detach_ready() or
// detach_failed() (or dies), prints what the child reported (the address on
// stdout and any warning on stderr, or the error on stderr) and exits 0 or
// 1; it never returns. The child returns after setsid(), with stdin and
// stdout on /dev/null and stderr on stderr_fd (or /dev/null when it is -1).
void detach(int stderr_fd);
// warning (one line, if any) is for the user who started asnd: the daemon's
// own stderr is its log file, or /dev/null.
void detach_ready(const std::string& address, const std::string& warning = {});
void detach_failed(const std::string& message);

}  // namespace asnd
