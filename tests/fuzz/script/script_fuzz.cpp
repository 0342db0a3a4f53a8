// Fuzzes asnr --script with the input as the whole script file: its byte-order
// mark and line endings, its split into commands (unclosed braces, comments,
// huge lines), every command evaluated against a network of its own making,
// and both logs written. Beyond "does not crash" it checks the exit status
// is 0 or 1. A first line sets a short eval-time-limit, so runaway loops end
// fast; it goes after a byte-order mark, which must stay first. A script
// that steps for more than a second (ASNR-spread-for 10000000) is stopped
// as SIGINT stops asnr, so one input cannot hold the fuzzer for minutes.
#include <stdlib.h>
#include <unistd.h>

#include <csignal>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "appcom/log.hpp"
#include "asn/dispatcher/script.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

std::string dir;
std::FILE* null_err = nullptr;
volatile bool stop = false;

void on_alarm(int) { stop = true; }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  dir = asn::fuzz::scratch_dir("fuzz-asnr-script");
  check(!dir.empty());
  // The script's answers are not looked at; libFuzzer and the sanitizers write to fd 2.
  check(std::freopen("/dev/null", "w", stdout) != nullptr);
  null_err = std::fopen("/dev/null", "w");
  check(null_err != nullptr);
  std::signal(SIGALRM, on_alarm);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::string limit = "ASNR-set eval-time-limit 0.01\n";
  text.insert(text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0, limit);
  const std::string file = dir + "/fuzz.tcl";
  {
    std::ofstream o(file, std::ios::binary | std::ios::trunc);
    o << text;
    check(static_cast<bool>(o.flush()));
  }
  std::remove((dir + "/asnr.log").c_str());  // appended to: one run's lines at a time
  appcom::Log plog("asnr");
  std::string why;
  check(plog.open(dir + "/asnr.log", why));
  asn::reg::ScriptOptions opt{file, "fuzz", dir, (size & 1) != 0, &stop};
  stop = false;
  alarm(1);
  int status = asn::reg::run_script(opt, plog, null_err);
  alarm(0);
  check(status == 0 || status == 1);
  return 0;
}
