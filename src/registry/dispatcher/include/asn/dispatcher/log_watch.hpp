// Notices when the registry's logs stop reaching the disk: a write error
// (disk full) or a log removed under a running registry (the file lives on,
// unlinked, and whatever goes into it is lost). A removed log is opened
// again at its path through the reopen function; a fault that stays is
// reported once per file, naming the step from which nothing is kept; the
// registry goes on spreading either way.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace asn::reg {

class LogWatch {
 public:
  // Opens a removed log again at its path: the new file, or null with why.
  using Reopen = std::function<std::FILE*(std::string& why)>;

  // Watches `file`, opened at `path`. Files may be null (nothing watched).
  void add(std::string path, std::FILE* file, Reopen reopen);
  // What the process log should say: a fault not reported before, or a log
  // opened again (not a fault: nothing more is lost).
  struct Finding {
    bool fault = true;
    std::string text;
  };
  // Flushes each file and checks it.
  std::vector<Finding> check(std::uint64_t step);

 private:
  struct Watched {
    std::string path;
    std::FILE* file = nullptr;
    Reopen reopen;
    dev_t dev = 0;
    ino_t ino = 0;
    std::uint64_t seen = 0;     // the step at the last check that found the file in place
    bool write_failed = false;  // reported
    bool removed = false;       // reported as lost (it could not be opened again)
  };
  static void identify(Watched& w);
  std::vector<Watched> files_;
};

}  // namespace asn::reg
