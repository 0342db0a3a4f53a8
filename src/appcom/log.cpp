// Timestamped log lines, one fprintf + fflush per line so a crash loses nothing.
#include "appcom/log.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdarg>
#include <cstring>
#include <ctime>
#include <vector>

namespace appcom {
namespace {

const char* level_name(Log::Level l) {
  switch (l) {
    case Log::Level::debug: return "debug";
    case Log::Level::info: return "info";
    case Log::Level::warn: return "warn";
    case Log::Level::error: return "error";
  }
  return "?";
}

}  // namespace

Log::Log(std::string program) : program_(std::move(program)), out_(stderr) {}

Log::~Log() {
  if (owned_) std::fclose(out_);
}

bool Log::open(const std::string& path, std::string& err) {
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (f == nullptr) {
    err = "cannot open log file " + path + ": " + std::strerror(errno);
    return false;
  }
  std::setvbuf(f, nullptr, _IOLBF, 0);
  std::lock_guard<std::mutex> lock(mu_);
  if (owned_) std::fclose(out_);
  out_ = f;
  owned_ = true;
  return true;
}

bool Log::parse_level(const std::string& name, Level& out) {
  for (Level l : {Level::debug, Level::info, Level::warn, Level::error}) {
    if (name == level_name(l)) {
      out = l;
      return true;
    }
  }
  return false;
}

void Log::write(Level l, const std::string& message) {
  if (l < level_) return;
  auto now = std::chrono::system_clock::now();
  std::time_t secs = std::chrono::system_clock::to_time_t(now);
  auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  localtime_r(&secs, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", &tm);
  std::lock_guard<std::mutex> lock(mu_);
  std::fprintf(out_, "%s.%03d %s[%d] %s: %s\n", stamp, static_cast<int>(ms), program_.c_str(),
               static_cast<int>(getpid()), level_name(l), message.c_str());
  std::fflush(out_);
}

void Log::logf(Level l, const char* fmt, ...) {
  if (l < level_) return;
  va_list ap;
  va_start(ap, fmt);
  va_list copy;
  va_copy(copy, ap);
  int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::vector<char> buf(n > 0 ? static_cast<std::size_t>(n) + 1 : 1);
  std::vsnprintf(buf.data(), buf.size(), fmt, ap);
  va_end(ap);
  write(l, buf.data());
}

}  // namespace appcom
