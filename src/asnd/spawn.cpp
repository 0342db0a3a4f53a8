// fork + exec with the exec's errno carried back over a pipe. Between fork and
// exec the child only calls async-signal-safe functions.
#include "asnd/spawn.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace asnd {

pid_t spawn_process(const std::vector<std::string>& argv, bool search_path, const sigset_t& child_mask,
                    std::string& err, bool quiet_stdout) {
  if (argv.empty() || argv[0].empty()) {
    err = "empty command";
    return -1;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    err = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  pid_t pid = fork();
  if (pid < 0) {
    err = std::string("fork: ") + std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return -1;
  }
  if (pid == 0) {
    close(report[0]);
    setsid();
    int null = open("/dev/null", O_RDWR);
    if (null >= 0) {
      dup2(null, 0);
      if (quiet_stdout) dup2(null, 1);
      if (null > 1) close(null);
    }
    if (!quiet_stdout || null < 0) dup2(2, 1);
    signal(SIGPIPE, SIG_DFL);
    sigprocmask(SIG_SETMASK, &child_mask, nullptr);
    if (search_path) {
      execvp(args[0], args.data());
    } else {
      execv(args[0], args.data());
    }
    int e = errno;
    ssize_t ignored = write(report[1], &e, sizeof e);
    (void)ignored;
    _exit(127);
  }
  close(report[1]);
  int e = 0;
  ssize_t n;
  do {
    n = read(report[0], &e, sizeof e);
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof e)) {
    int status;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    err = "cannot execute " + argv[0] + ": " + std::strerror(e);
    return -1;
  }
  return pid;
}

void signal_group(pid_t pid, int sig) { kill(-pid, sig); }

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    const char* what = strsignal(sig);
    return "killed by signal " + std::to_string(sig) + (what ? std::string(" (") + what + ")" : "");
  }
  return "status " + std::to_string(status);
}

std::string format_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) {
    if (!out.empty()) out += ' ';
    bool plain = !a.empty() && a.find_first_of(" \t\"'\\$") == std::string::npos;
    out += plain ? a : "'" + a + "'";
  }
  return out;
}

}  // namespace asnd
