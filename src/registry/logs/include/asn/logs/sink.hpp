// Where a log writer's lines go: a std::FILE* or a std::ostream the caller
// opened (the writers never open files: the daemon chooses paths). By
// default every record is flushed as it is written, so a crash loses nothing
// logged; an owner that flushes at moments of its own (the registry: before
// every message it sends and once per turn of its loop) turns that off and
// saves a write(2) per record.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>

namespace asn::logs {

class Sink {
 public:
  explicit Sink(std::FILE* file) : file_(file) {}
  explicit Sink(std::ostream& out) : out_(&out) {}

  // Writes `line` plus a newline, then flushes unless told not to.
  void line(std::string_view line);
  // Writes `text` as it is (whole lines, newlines included), then flushes
  // unless told not to.
  void lines(std::string_view text) {
    put(text);
    end();
  }
  // A record in pieces: put() each piece, end() after the last.
  void put(std::string_view bytes);
  void end();
  void flush_each_line(bool on) { flush_each_line_ = on; }

 private:
  std::FILE* file_ = nullptr;
  std::ostream* out_ = nullptr;
  bool flush_each_line_ = true;
};

// A record longer than this is handed to the sink in pieces of about this
// size, so the writers' buffers do not grow with the network.
inline constexpr std::size_t kSpill = std::size_t{1} << 16;

// A writer's reused buffer, emptied once its record is written; its memory
// is given back when it is over a megabyte and that record used less than a
// quarter of it, so one huge step does not keep its size for the rest of
// the run.
void reset_buffer(std::string& buf);

}  // namespace asn::logs
