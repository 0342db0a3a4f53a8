// Notices when the registry's logs stop reaching the disk: a write error
// (disk full) or the log directory removed under a running registry (the
// files live on, unlinked, and whatever goes into them is lost). Each is
// reported once per file, naming the step from which nothing is kept; the
// registry goes on spreading either way.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace asn::reg {

class LogWatch {
 public:
  // Watches `file`, opened at `path`. Files may be null (nothing watched).
  void add(std::string path, std::FILE* file);
  // Flushes each file and checks it; returns a sentence for each fault not
  // reported before.
  std::vector<std::string> check(std::uint64_t step);

 private:
  struct Watched {
    std::string path;
    std::FILE* file = nullptr;
    dev_t dev = 0;
    ino_t ino = 0;
    bool write_failed = false;  // reported
    bool removed = false;       // reported
  };
  std::vector<Watched> files_;
};

}  // namespace asn::reg
