#include "support/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace asn::test {

namespace {

std::vector<char*> c_argv(std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (auto& a : argv) out.push_back(a.data());
  out.push_back(nullptr);
  return out;
}

int decode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::string stderr_file) {
  int p[2];
  if (pipe(p) != 0) throw std::runtime_error("pipe failed");
  pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    // A daemon must not outlive a test or benchmark that is killed (a ctest
    // timeout, `timeout`): it would hold its port and spin on.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    dup2(p[1], 1);
    close(p[0]);
    close(p[1]);
    if (!stderr_file.empty()) {
      int fd = open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) dup2(fd, 2);
    }
    auto args = c_argv(argv);
    execv(args[0], args.data());
    _exit(127);
  }
  close(p[1]);
  out_ = p[0];
}

ChildProcess::~ChildProcess() {
  if (status_ < 0 && pid_ > 0) {
    kill(pid_, SIGTERM);
    wait();
  }
  if (out_ >= 0) close(out_);
}

std::uint16_t ChildProcess::wait_for_port() {
  std::string line;
  char c;
  while (read(out_, &c, 1) == 1) {
    if (c != '\n') {
      line += c;
      continue;
    }
    auto at = line.find("listening on ");
    if (at != std::string::npos) {
      auto colon = line.rfind(':');
      return static_cast<std::uint16_t>(std::stoi(line.substr(colon + 1)));
    }
    line.clear();
  }
  throw std::runtime_error("the child exited before it printed its port (status " +
                           std::to_string(wait()) + ")");
}

std::string ChildProcess::read_line() {
  std::string line;
  char c;
  while (read(out_, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

int ChildProcess::wait() {
  if (status_ >= 0) return status_;
  int st = 0;
  if (waitpid(pid_, &st, 0) != pid_) return -1;
  status_ = decode(st);
  return status_;
}

void ChildProcess::signal(int sig) {
  if (status_ < 0) kill(pid_, sig);
}

int run_to_completion(const std::vector<std::string>& argv_in, std::string* err, std::string* out) {
  std::vector<std::string> argv = argv_in;
  int p[2];
  if (pipe(p) != 0) return -1;
  // stdout to an unlinked file, read back at the end: two pipes read one
  // after the other could each wait for the other to be drained.
  int out_fd = -1;
  if (out) {
    char name[] = "/tmp/asn-test-out-XXXXXX";
    out_fd = mkstemp(name);
    if (out_fd < 0) return -1;
    unlink(name);
  }
  pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {p[0], p[1], out_fd})
      if (fd >= 0) close(fd);
    return -1;
  }
  if (pid == 0) {
    dup2(p[1], 2);
    int sink = out_fd >= 0 ? out_fd : open("/dev/null", O_WRONLY);
    if (sink >= 0) dup2(sink, 1);
    close(p[0]);
    close(p[1]);
    auto args = c_argv(argv);
    execv(args[0], args.data());
    _exit(127);
  }
  close(p[1]);
  std::string text;
  char buf[4096];
  ssize_t n;
  while ((n = read(p[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  close(p[0]);
  int st = 0;
  waitpid(pid, &st, 0);
  if (err) *err = text;
  if (out) {
    out->clear();
    lseek(out_fd, 0, SEEK_SET);
    while ((n = read(out_fd, buf, sizeof buf)) > 0) out->append(buf, static_cast<std::size_t>(n));
    close(out_fd);
  }
  return decode(st);
}

}  // namespace asn::test
