// Where a log writer's lines go: a std::FILE* or a std::ostream the caller
// opened (the writers never open files: the daemon chooses paths). Every
// line is flushed as it is written, so a crash loses nothing logged.
#pragma once

#include <cstdio>
#include <ostream>
#include <string_view>

namespace asn::logs {

class Sink {
 public:
  explicit Sink(std::FILE* file) : file_(file) {}
  explicit Sink(std::ostream& out) : out_(&out) {}

  // Writes `line` plus a newline, then flushes.
  void line(std::string_view line);

 private:
  std::FILE* file_ = nullptr;
  std::ostream* out_ = nullptr;
};

}  // namespace asn::logs
