// The line logger every daemon shares:
//   2026-12-13 13:45:01.123 asnd[1234] info: message
// to stderr or a file opened for appending; each line is flushed as written.
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

namespace appcom {

class Log {
 public:
  enum class Level { debug = 0, info = 1, warn = 2, error = 3 };

  explicit Log(std::string program);  // writes to stderr until open()
  ~Log();
  Log(const Log&) = delete;
  Log& operator=(const Log&) = delete;

  // Appends to path from now on. On failure keeps the current output,
  // returns false and sets err ("cannot open log file X: reason").
  bool open(const std::string& path, std::string& err);

  void set_level(Level l) { level_ = l; }
  Level level() const { return level_; }
  // True until open() succeeds: lines go to stderr.
  bool to_stderr() const { return !owned_; }
  // "debug", "info", "warn", "error" -> level; false for anything else.
  static bool parse_level(const std::string& name, Level& out);

  void write(Level l, const std::string& message);
  void debug(const std::string& m) { write(Level::debug, m); }
  void info(const std::string& m) { write(Level::info, m); }
  void warn(const std::string& m) { write(Level::warn, m); }
  void error(const std::string& m) { write(Level::error, m); }
  // printf-style.
  void logf(Level l, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

 private:
  std::mutex mu_;  // lines stay whole even if a helper thread logs
  std::string program_;
  std::FILE* out_;
  bool owned_ = false;
  Level level_ = Level::info;
};

}  // namespace appcom
