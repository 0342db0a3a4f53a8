// Real child processes for tests: asnr (and other daemons) started with an
// argument vector, their stdout read for the "listening on HOST:PORT" line.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace asn::test {

class ChildProcess {
 public:
  // Starts argv[0] with argv; stderr goes to stderr_file (or is inherited if empty).
  explicit ChildProcess(std::vector<std::string> argv, std::string stderr_file = {});
  ~ChildProcess();  // SIGTERM, then waits
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads stdout until a line containing "listening on HOST:PORT" and
  // returns PORT; throws std::runtime_error if the child exits first.
  std::uint16_t wait_for_port();
  // The next line of stdout without its newline; "" at end of stream.
  std::string read_line();
  pid_t pid() const { return pid_; }
  // Waits for the child to exit; returns its exit status (128+signal if killed).
  int wait();
  void signal(int sig);

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  int status_ = -1;
};

// Runs argv to completion; returns the exit status, with stderr in *err
// and stdout in *out (discarded when out is null).
int run_to_completion(const std::vector<std::string>& argv, std::string* err = nullptr,
                      std::string* out = nullptr);

}  // namespace asn::test
