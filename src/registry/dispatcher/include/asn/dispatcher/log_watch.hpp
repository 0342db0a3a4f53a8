// Notices when the registry's logs stop reaching the disk: a write error
// (disk full) or a log removed under a running registry (the file lives on,
// unlinked, and whatever goes into it is lost). A removed log is opened
// again at its path, a log that failed goes on once it takes writes again
// (Registry::resume_log); a fault is reported once per file, naming the
// step after which nothing is kept; the registry goes on spreading either way.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace asn::reg {

class Registry;

class LogWatch {
 public:
  // Watches the registry's text log (or its trace), at `path`; a removed
  // one is opened again only if `reopen`.
  void add(std::string path, Registry& reg, bool jsonl, bool reopen);
  // What the process log should say: a fault not reported before, or a log
  // opened again or taking writes again (not a fault: nothing more is lost).
  struct Finding {
    bool fault = true;
    std::string text;
  };
  // Flushes each file and checks it.
  std::vector<Finding> check(std::uint64_t step);

 private:
  struct Watched {
    std::string path;
    Registry* reg = nullptr;
    bool jsonl = false;
    bool reopen = false;
    dev_t dev = 0;
    ino_t ino = 0;
    std::uint64_t seen = 0;     // the step at the last check that found the file in place
    bool write_failed = false;  // reported
    bool removed = false;       // reported as lost (it could not be opened again)
  };
  static std::FILE* file_of(const Watched& w);
  static void identify(Watched& w);
  std::vector<Watched> files_;
};

}  // namespace asn::reg
