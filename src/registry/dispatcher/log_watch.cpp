#include "asn/dispatcher/log_watch.hpp"

#include <sys/stat.h>

#include <cstring>

#include "asn/dispatcher/registry.hpp"

namespace asn::reg {

std::FILE* LogWatch::file_of(const Watched& w) { return w.jsonl ? w.reg->jsonl_file() : w.reg->text_file(); }

void LogWatch::identify(Watched& w) {
  struct stat st {};
  if (std::FILE* f = file_of(w); f && fstat(fileno(f), &st) == 0) {
    w.dev = st.st_dev;
    w.ino = st.st_ino;
  }
}

void LogWatch::add(std::string path, Registry& reg, bool jsonl, bool reopen) {
  Watched w;
  w.path = std::move(path);
  w.reg = &reg;
  w.jsonl = jsonl;
  w.reopen = reopen;
  if (!file_of(w)) return;
  identify(w);
  files_.push_back(std::move(w));
}

std::vector<LogWatch::Finding> LogWatch::check(std::uint64_t step) {
  std::vector<Finding> out;
  const std::string from = "from step " + std::to_string(step) + " on";
  // One flush writes out both logs and notes a failed write in either (every file watched is
  // one registry's).
  if (!files_.empty()) files_.front().reg->flush_logs();
  for (Watched& w : files_) {
    const Registry::WriteFault fault = w.reg->write_fault(w.jsonl);
    if (fault.failed && !w.write_failed) {
      w.write_failed = true;
      out.push_back({true, "cannot write the log " + w.path + ": " + std::strerror(fault.err) +
                    "; what it should hold is lost from the end of step " + std::to_string(fault.whole) +
                    " on (the registry keeps spreading, and goes on with the log once there is room)"});
    }
    struct stat st {};
    if (stat(w.path.c_str(), &st) == 0 && st.st_dev == w.dev && st.st_ino == w.ino) {
      w.seen = step;
      // Room again (a file removed beside it, a bigger quota): the log goes on, cut after its last
      // whole line, so that every line of it reads.
      if (w.write_failed && w.reg->resume_log(w.jsonl)) {
        w.write_failed = false;
        out.push_back({false, "the log " + w.path + " takes writes again: what it should hold after step " +
                      std::to_string(fault.whole) + " is lost; it goes on at step " + std::to_string(step) +
                      ", beginning with the network as it is now"});
      }
      continue;
    }
    // Removed (or replaced by another file): a user who clears the log
    // directory between runs wants the next run's log, so open it again.
    std::string why;
    if (w.reopen && w.reg->reopen_log(w.jsonl, why)) {
      // A log that could not be written kept nothing after its last whole step (it is cut there).
      const std::string old = w.write_failed
                                  ? "the old file holds the run until step " + std::to_string(fault.whole) +
                                        ": it could not be written after that"
                                  : "what was logged after step " + std::to_string(w.seen) +
                                        " went to the old file, and is lost if that was removed";
      w.write_failed = false;
      w.removed = false;
      identify(w);
      out.push_back({false, "the log " + w.path + " was removed or renamed (or its directory was); it is open again, from step " +
                    std::to_string(step) + ", beginning with the network as it is now (" + old + ")"});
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
