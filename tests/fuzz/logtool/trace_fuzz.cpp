// Fuzzes asn-log's trace reader and every subcommand that replays a trace
// (summary, steps, flows, graph to .dot, diff) on a JSONL file made of the
// input. Beyond "does not crash" it checks that each command ends with one
// of asn-log's exit statuses or one of the failures main reports, never
// another exception. The input's first NUL byte, when it has one, splits
// it into the two runs diff compares; else diff compares the run with
// itself less its last line.
#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "../scratch_dir.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace {

using namespace asn::logtool;

void check(bool ok) {
  if (!ok) std::abort();
}

std::string dir;

void put(const std::string& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary | std::ios::trunc);
  o << text;
  check(static_cast<bool>(o.flush()));
}

// diff calls a run with unreadable lines trouble (2); the others fail with 1.
void run(int (*cmd)(const Words&), const Words& words) {
  try {
    int status = cmd(words);
    check(status == kOk || status == kFailure || (cmd == cmd_diff && status == kUsage));
  } catch (const UsageError&) {
    check(false);  // every command line here is a good one
  } catch (const Failure&) {
  } catch (const std::bad_alloc&) {
    check(false);
  } catch (const std::exception&) {
    // main says "asn-log CMD: what" and exits 1, as for a Failure.
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  dir = asn::fuzz::scratch_dir("fuzz-asn-log");
  check(!dir.empty());
  // What the commands print is not looked at; libFuzzer and the sanitizers write to fd 2.
  check(std::freopen("/dev/null", "w", stdout) != nullptr);
  static std::ofstream null("/dev/null");
  std::cout.rdbuf(null.rdbuf());
  std::cerr.rdbuf(null.rdbuf());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string a = text, b;
  if (auto nul = text.find('\0'); nul != std::string::npos) {
    a = text.substr(0, nul);
    b = text.substr(nul + 1);
  } else {
    std::size_t cut = a.size() > 1 ? a.rfind('\n', a.size() - 2) : std::string::npos;
    b = cut == std::string::npos ? std::string() : a.substr(0, cut + 1);
  }
  const std::string one = dir + "/one.jsonl", two = dir + "/two.jsonl", dot = dir + "/net.dot";
  put(one, a);
  put(two, b);
  run(cmd_summary, {one});
  run(cmd_steps, {one});
  run(cmd_steps, {one, "--from", "2", "--to", "3", "--skill", "s"});
  run(cmd_flows, {one, "--step", "1"});
  run(cmd_flows, {one, "--step", "2", "--to", "s"});
  run(cmd_graph, {one, "-o", dot});
  run(cmd_graph, {one, "-o", dot, "--step", "1"});
  run(cmd_diff, {one, two});
  return 0;
}
