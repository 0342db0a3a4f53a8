#include "asn/dispatcher/log_watch.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace asn::reg {

void LogWatch::identify(Watched& w) {
  struct stat st {};
  if (fstat(fileno(w.file), &st) == 0) {
    w.dev = st.st_dev;
    w.ino = st.st_ino;
  }
}

void LogWatch::add(std::string path, std::FILE* file, Reopen reopen) {
  if (!file) return;
  Watched w;
  w.path = std::move(path);
  w.file = file;
  w.reopen = std::move(reopen);
  identify(w);
  files_.push_back(std::move(w));
}

std::vector<LogWatch::Finding> LogWatch::check(std::uint64_t step) {
  std::vector<Finding> out;
  const std::string from = "from step " + std::to_string(step) + " on";
  for (Watched& w : files_) {
    errno = 0;
    if (!w.write_failed && (std::fflush(w.file) != 0 || std::ferror(w.file))) {
      w.write_failed = true;
      // A line written earlier failed and nothing is pending now: one empty
      // line straight to the descriptor (the log already has a hole) finds out why.
      if (errno == 0 && ::write(fileno(w.file), "\n", 1) == 1) errno = EIO;
      out.push_back({true, "cannot write the log " + w.path + ": " + std::strerror(errno ? errno : EIO) + "; " +
                    from + " what it should hold is lost (the registry keeps spreading)"});
    }
    struct stat st {};
    if (stat(w.path.c_str(), &st) == 0 && st.st_dev == w.dev && st.st_ino == w.ino) {
      w.seen = step;
      continue;
    }
    // Removed (or replaced by another file): a user who clears the log
    // directory between runs wants the next run's log, so open it again.
    std::string why;
    if (std::FILE* f = w.reopen ? w.reopen(why) : nullptr) {
      w.file = f;
      w.write_failed = false;
      w.removed = false;
      identify(w);
      out.push_back({false, "the log " + w.path + " was removed or renamed (or its directory was); it is open again, from step " +
                    std::to_string(step) + ", beginning with the network as it is now (what was logged after step " +
                    std::to_string(w.seen) + " went to the old file, and is lost if that was removed)"});
      w.seen = step;
    } else if (!w.removed) {
      w.removed = true;
      out.push_back({true, "the log " + w.path + " was removed or renamed (or its directory was) and cannot be opened again" +
                    (why.empty() ? std::string() : ": " + why) + "; " + from +
                    " what is logged goes to the old file, and is lost if that was removed (the registry keeps spreading, and"
                    " tries to open it again at every check)"});
    }
  }
  return out;
}

}  // namespace asn::reg
