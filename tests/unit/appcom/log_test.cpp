#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "appcom/log.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
    std::regex line(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d{3} asnd\[)" + pid + R"(\] (\w+): (.*))");
    std::istringstream in(text);
    std::string l;
    std::vector<std::string> levels, messages;
    while (std::getline(in, l)) {
      std::smatch m;
      INFO(l);
      REQUIRE(std::regex_match(l, m, line));
      levels.push_back(m[1]);
      messages.push_back(m[2]);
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
