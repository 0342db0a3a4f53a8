// Starting a registry process: fork and exec of a fixed argument vector,
// never through a shell.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace asnd {

// Starts argv[0] with argv: execv(), or execvp() (a PATH search, still no
// shell) when search_path is set. The child gets /dev/null as stdin, asnd's
// stderr as stderr and as stdout (/dev/null instead with quiet_stdout), a
// session of its own (so a Ctrl-C meant for a foreground asnd does not reach
// its registries), and child_mask as its signal mask. Returns the pid, or -1 with err set when fork or exec failed (an exec
// failure is reported back through a close-on-exec pipe, so "no such file" is
// an error here, not a mysterious exit status later).
pid_t spawn_process(const std::vector<std::string>& argv, bool search_path, const sigset_t& child_mask,
                    std::string& err, bool quiet_stdout = false);

// Sends sig to the process group of a process spawn_process() started. The
// child leads a session of its own, so its group is everything it started
// (a wrapper script's children too) unless they moved out on purpose; pid
// must not have been reaped yet, or the group could be someone else's.
void signal_group(pid_t pid, int sig);

// "exit status 1", "killed by signal 9 (Killed)".
std::string describe_status(int status);

// The argument vector as one line for messages; words with blanks are quoted.
std::string format_command(const std::vector<std::string>& argv);

}  // namespace asnd
