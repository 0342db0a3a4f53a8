#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "appcom/log.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits "YYYY-MM-DD HH:MM:SS.mmm PROG[PID] LEVEL: MESSAGE"; false if the
// stamp or the prefix is off. (No std::regex: GCC 12 warns inside it under ASan.)
bool split_line(const std::string& l, const std::string& prefix, std::string& level, std::string& msg) {
  const std::string stamp = "dddd-dd-dd dd:dd:dd.ddd ";
  if (l.size() < stamp.size()) return false;
  for (std::size_t i = 0; i < stamp.size(); ++i) {
    bool digit = l[i] >= '0' && l[i] <= '9';
    if (stamp[i] == 'd' ? !digit : l[i] != stamp[i]) return false;
  }
  if (l.compare(stamp.size(), prefix.size(), prefix) != 0) return false;
  auto rest = l.substr(stamp.size() + prefix.size());
  auto colon = rest.find(": ");
  if (colon == std::string::npos) return false;
  level = rest.substr(0, colon);
  msg = rest.substr(colon + 2);
  return true;
}

std::string temp_path() {
  char tmpl[] = "/tmp/appcom-log-XXXXXX";
  int fd = mkstemp(tmpl);
  REQUIRE(fd >= 0);
  ::close(fd);
  return tmpl;
}

}  // namespace

TEST_CASE("log: lines carry time, program, pid and level, filtered by level") {
  std::string path = temp_path();
  {
    appcom::Log log("asnd");
    std::string err;
    REQUIRE(log.open(path, err));
    log.debug("hidden at the default level");
    log.info("listening on 127.0.0.1:9500");
    log.logf(appcom::Log::Level::warn, "%d agents, %s", 3, "ok");
    log.set_level(appcom::Log::Level::debug);
    log.debug("now shown");
    // Flushed per line: readable before the log is closed.
    std::string text = read_file(path);
    std::string pid = std::to_string(getpid());
    std::istringstream in(text);
    std::string l;
    std::vector<std::string> levels, messages;
    while (std::getline(in, l)) {
      std::string level, msg;
      INFO(l);
      REQUIRE(split_line(l, "asnd[" + pid + "] ", level, msg));
      levels.push_back(level);
      messages.push_back(msg);
    }
    REQUIRE(levels == std::vector<std::string>{"info", "warn", "debug"});
    REQUIRE(messages == std::vector<std::string>{"listening on 127.0.0.1:9500", "3 agents, ok", "now shown"});
  }
  {
    appcom::Log again("asnd");
    std::string err;
    REQUIRE(again.open(path, err));
    again.error("appended");
  }
  std::string text = read_file(path);
  REQUIRE(text.find("now shown") != std::string::npos);
  REQUIRE(text.find("error: appended\n") != std::string::npos);
  ::unlink(path.c_str());
}

TEST_CASE("log: an unopenable file is a clear error") {
  appcom::Log log("asnr");
  std::string err;
  REQUIRE_FALSE(log.open("/nonexistent-dir/x.log", err));
  REQUIRE(err == "cannot open log file /nonexistent-dir/x.log: No such file or directory");
}

TEST_CASE("log: level names parse") {
  appcom::Log::Level l;
  REQUIRE(appcom::Log::parse_level("warn", l));
  REQUIRE(l == appcom::Log::Level::warn);
  REQUIRE_FALSE(appcom::Log::parse_level("loud", l));
}
