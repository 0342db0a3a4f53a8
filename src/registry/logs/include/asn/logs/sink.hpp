// Where a log writer's lines go: a std::FILE* or a std::ostream the caller
// opened (the writers never open files: the daemon chooses paths). By
// default every line is flushed as it is written, so a crash loses nothing
// logged; an owner that flushes at moments of its own (the registry: before
// every message it sends and once per turn of its loop) turns that off and
// saves a write(2) per line.
#pragma once

#include <cstdio>
#include <ostream>
#include <string_view>

namespace asn::logs {

class Sink {
 public:
  explicit Sink(std::FILE* file) : file_(file) {}
  explicit Sink(std::ostream& out) : out_(&out) {}

  // Writes `line` plus a newline, then flushes unless told not to.
  void line(std::string_view line);
  void flush_each_line(bool on) { flush_each_line_ = on; }

 private:
  std::FILE* file_ = nullptr;
  std::ostream* out_ = nullptr;
  bool flush_each_line_ = true;
};

}  // namespace asn::logs
