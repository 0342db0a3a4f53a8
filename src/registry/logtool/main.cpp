// asn-log: reads the JSONL traces registries write and tells their story,
// prints steps and flows, draws plots and network pictures, compares runs.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <asn/version.hpp>

#include "cli.hpp"
#include "commands.hpp"

namespace {

using namespace asn::logtool;

const char* kUsageText =
    "usage: asn-log COMMAND RUN [options]\n"
    "Inspects a registry's JSONL trace. RUN is a .jsonl file or a registry name,\n"
    "read as $ASN_LOG_DIR/NAME.jsonl (default ./asn-logs/NAME.jsonl).\n"
    "\n"
    "commands:\n"
    "  summary RUN                              the story of the run, per-skill figures\n"
    "  steps RUN [--from N] [--to M] [--skill S]  thesis-style text of some steps\n"
    "  flows RUN --step N [--to S]              every flow of one step, by kind\n"
    "  plot RUN -o FILE.png|.svg [--skill S]    activation over time (gnuplot)\n"
    "  graph RUN -o FILE.png|.svg|.dot [--step N]  the skill network (Graphviz)\n"
    "  diff RUN1 RUN2                           first step where two runs diverge\n"
    "\n"
    "'asn-log COMMAND --help' (or 'asn-log help COMMAND') describes each. Exit status:\n"
    "0 ok, 1 failure (diff: the runs differ), 2 usage error (diff: trouble). A malformed\n"
    "line is reported as FILE:LINE on stderr and skipped; the command finishes with the\n"
    "rest, then exits 1.\n"
    "  --version   print the version\n";

struct Command {
  const char* name;
  int (*run)(const Words&);
};

const Command kCommands[] = {{"summary", cmd_summary}, {"steps", cmd_steps}, {"flows", cmd_flows},
                             {"plot", cmd_plot},       {"graph", cmd_graph}, {"diff", cmd_diff}};

// What a command printed must have reached stdout: output lost to a full disk (or a reader
// that has gone) is a failure, said on stderr, not an answer cut short with exit status 0.
// diff, which follows cmp, calls that trouble (2).
int written(int status, bool diff) {
  errno = 0;
  std::cout.flush();  // cout writes through stdout's buffer (sync_with_stdio): this flushes it
  const bool flush_failed = !std::cout || std::fflush(stdout) != 0;
  const int e = errno;
  if (!flush_failed && !std::ferror(stdout) && std::cout) return status;
  // A write that failed earlier (stdio keeps no reason) is told without one, as cat says it.
  std::cerr << "asn-log: write error on stdout" << (flush_failed && e ? std::string(": ") + std::strerror(e) : "")
            << ": the output is incomplete\n";
  return diff ? kUsage : kFailure;
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(true);
  if (argc < 2) {
    std::cerr << kUsageText;
    return kUsage;
  }
  std::string first = argv[1];
  const bool help = first == "--help" || first == "-h" || first == "help";
  if ((help || first == "--version") && argc > 2) {
    // "asn-log help steps" is "asn-log steps --help"; other words after these are mistakes.
    for (const auto& c : kCommands)
      if (first == "help" && argc == 3 && c.name == std::string(argv[2])) return c.run({"--help"});
    std::cerr << "asn-log: unexpected argument '" << argv[2] << "' after " << first << '\n'
              << kUsageText;
    return kUsage;
  }
  if (help) {
    std::cout << kUsageText;
    return kOk;
  }
  if (first == "--version") {
    std::cout << "asn-log " << asn::kVersion << '\n';
    return kOk;
  }
  for (const auto& c : kCommands) {
    if (first != c.name) continue;
    Words words(argv + 2, argv + argc);
    try {
      return written(c.run(words), first == "diff");
    } catch (const UsageError& e) {
      std::cerr << "asn-log " << c.name << ": " << e.what() << "\nTry 'asn-log " << c.name
                << " --help'.\n";
      return kUsage;
    } catch (const Failure& e) {
      std::cerr << "asn-log: " << e.what() << '\n';
      return kFailure;
    } catch (const std::exception& e) {
      std::cerr << "asn-log " << c.name << ": " << e.what() << '\n';
      return kFailure;
    }
  }
  std::cerr << "asn-log: unknown command '" << first << "'\n" << kUsageText;
  return kUsage;
}
