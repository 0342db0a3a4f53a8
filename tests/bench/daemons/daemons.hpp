// What the daemon benchmarks share: a real asnd in a scratch folder, the
// registries it spawns, a few requests to it, a median and the
// "result KEY VALUE" lines scripts/bench reads.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace asn::bench {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0);
double median(std::vector<double> v);
void result(const std::string& key, double value);
[[noreturn]] void die(const std::string& what);

// asnd --foreground on a free loopback port, with its log and the logs of
// the registries it spawns in a scratch folder removed on destruction.
class Asnd {
 public:
  Asnd();
  ~Asnd();
  std::uint16_t port() const { return port_; }
  const std::string& dir() const { return dir_; }
  // One request on a fresh connection; dies on an error reply.
  std::string ask(const std::string& request);
  // The registry's port, spawning it if needed; it is stopped with asnd.
  std::uint16_t locate(const std::string& name);
  // The pid ASND-list gives for a live registry.
  pid_t pid_of(const std::string& name);

 private:
  std::string dir_;
  std::uint16_t port_ = 0;
  std::vector<pid_t> registries_;
  std::unique_ptr<asn::test::ChildProcess> proc_;
};

// VmRSS of a process in KiB, from /proc/PID/status.
long rss_kib(pid_t pid);

}  // namespace asn::bench
