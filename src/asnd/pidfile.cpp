// Written to a temporary name and renamed, so a reader never sees half a pid.
#include "asnd/pidfile.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace asnd {

bool write_pidfile(const std::string& path, std::string& err) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) {
    err = "cannot write pid file " + path + ": " + std::strerror(errno);
    return false;
  }
  std::fprintf(f, "%d\n", static_cast<int>(getpid()));
  bool ok = std::fclose(f) == 0;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    err = "cannot write pid file " + path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

// Only while it names this process: another asnd given the same file since
// has written its own pid there, and keeps it.
void remove_pidfile(const std::string& path) {
  if (path.empty()) return;
  long pid = 0;
  if (std::FILE* f = std::fopen(path.c_str(), "r")) {
    if (std::fscanf(f, "%ld", &pid) != 1) pid = 0;
    std::fclose(f);
  }
  if (pid == static_cast<long>(getpid())) std::remove(path.c_str());
}

}  // namespace asnd
