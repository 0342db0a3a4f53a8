#include "asn/dispatcher/log_watch.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace asn::reg {

void LogWatch::add(std::string path, std::FILE* file) {
  if (!file) return;
  Watched w;
  w.path = std::move(path);
  w.file = file;
  struct stat st {};
  if (fstat(fileno(file), &st) == 0) {
    w.dev = st.st_dev;
    w.ino = st.st_ino;
  }
  files_.push_back(std::move(w));
}

std::vector<std::string> LogWatch::check(std::uint64_t step) {
  std::vector<std::string> out;
  const std::string from = "from step " + std::to_string(step) + " on";
  for (Watched& w : files_) {
    errno = 0;
    if (!w.write_failed && (std::fflush(w.file) != 0 || std::ferror(w.file))) {
      w.write_failed = true;
      // A line written earlier failed and nothing is pending now: one empty
      // line straight to the descriptor (the log already has a hole) finds out why.
      if (errno == 0 && ::write(fileno(w.file), "\n", 1) == 1) errno = EIO;
      out.push_back("cannot write the log " + w.path + ": " + std::strerror(errno ? errno : EIO) + "; " +
                    from + " what it should hold is lost (the registry keeps spreading)");
    }
    struct stat st {};
    bool there = stat(w.path.c_str(), &st) == 0 && st.st_dev == w.dev && st.st_ino == w.ino;
    if (!w.removed && !there) {
      w.removed = true;
      out.push_back("the log " + w.path + " was removed (or its directory was): " + from +
                    " what is logged goes to the removed file and is lost (the registry keeps spreading;"
                    " restart it to log again)");
    }
  }
  return out;
}

}  // namespace asn::reg
