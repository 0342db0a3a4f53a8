// fork + setsid with a pipe back to the parent, which stays until the child
// has said "listening on ..." or why it could not.
#include "asnd/detach.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace asnd {
namespace {

int report_fd = -1;  // the child's end of the pipe

void tell_parent(char kind, const std::string& text) {
  if (report_fd < 0) return;
  std::string msg = kind + text;
  const char* p = msg.data();
  std::size_t left = msg.size();
  while (left > 0) {
    ssize_t n = write(report_fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  close(report_fd);
  report_fd = -1;
}

}  // namespace

void detach(int stderr_fd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    std::fprintf(stderr, "asnd: cannot create a pipe: %s\n", std::strerror(errno));
    std::exit(1);
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) {
    std::fprintf(stderr, "asnd: cannot fork: %s\n", std::strerror(errno));
    std::exit(1);
  }
  if (pid > 0) {
    close(fds[1]);
    std::string got;
    char buf[512];
    for (;;) {
      ssize_t n = read(fds[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got.append(buf, static_cast<std::size_t>(n));
    }
    if (!got.empty() && got[0] == 'A') {
      // "A" ADDRESS, then a newline and a warning when there is one.
      auto nl = got.find('\n');
      std::printf("%s\n", got.substr(1, nl == std::string::npos ? std::string::npos : nl - 1).c_str());
      std::fflush(stdout);
      if (nl != std::string::npos) std::fprintf(stderr, "%s\n", got.c_str() + nl + 1);
      _exit(0);
    }
    if (!got.empty() && got[0] == 'E') {
      std::fprintf(stderr, "%s\n", got.c_str() + 1);
    } else {
      std::fprintf(stderr, "asnd: the daemon exited before it was listening\n");
    }
    _exit(1);
  }
  close(fds[0]);
  report_fd = fds[1];
  setsid();
  int null = open("/dev/null", O_RDWR);
  if (null >= 0) {
    dup2(null, 0);
    dup2(null, 1);
    dup2(stderr_fd >= 0 ? stderr_fd : null, 2);
    if (null > 2) close(null);
  }
}

void detach_ready(const std::string& address, const std::string& warning) {
  tell_parent('A', warning.empty() ? address : address + "\n" + warning);
}
void detach_failed(const std::string& message) { tell_parent('E', message); }

}  // namespace asnd
