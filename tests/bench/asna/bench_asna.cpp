// bench-asna: what one real asna achieves through the daemons on loopback,
// running bench_asna.tcl: 10,000 agents registered one by one, and closed
// loops (sensor update, one step, the skill's body run on ASNA-execute, its
// completion) with the default logging and with logging off. Medians of 3
// runs. Prints figures, asserts nothing.
#include <csignal>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "../command_line.hpp"
#include "daemons.hpp"

using namespace asn::bench;

namespace {

// Runs the script in a fresh asna and returns the value of its "result KEY"; stops the
// registry asnd spawned for it (registries outlive the agents that used them).
double run(Asnd& asnd, const std::vector<std::string>& args, const std::string& key) {
  std::vector<std::string> argv = {std::string(ASN_BIN_DIR) + "/asna", ASN_SCRIPT,
                                   std::to_string(asnd.port())};
  argv.insert(argv.end(), args.begin(), args.end());
  asn::test::ChildProcess asna(argv, asnd.dir() + "/asna-stderr.txt");
  double value = -1;
  for (std::string line = asna.read_line(); !line.empty(); line = asna.read_line()) {
    std::istringstream in(line);
    std::string word, k;
    if (in >> word >> k && word == "result" && k == key) in >> value;
  }
  if (asna.wait() != 0 || value < 0)
    die("asna " + args[0] + " failed (see its stderr in " + asnd.dir() + ")");
  if (pid_t pid = asnd.pid_of(args[1]); pid > 0) ::kill(pid, SIGTERM);
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-asna", "One real asna through asnd and asnr on loopback: 10,000 agents registered one by one,\nand closed loops with the default logging and with logging off. Medians of 3 runs.");
  Asnd asnd;
  std::printf("bench-asna: one real asna through asnd and asnr on loopback, medians of 3 runs\n");
  std::vector<double> reg;
  for (int r = 0; r < 3; ++r)
    reg.push_back(run(asnd, {"register", "reg" + std::to_string(r), "10000"}, "seconds"));
  std::printf("register 10,000 agents (5,000 sensors, 5,000 skills) one by one: %.3f s\n",
              median(reg));
  result("asna.register_10000_s", median(reg));
  for (const char* logging : {"all", "off"}) {
    std::vector<double> l;
    for (int r = 0; r < 3; ++r)
      l.push_back(run(asnd, {"loop", std::string("loop-") + logging + std::to_string(r), logging},
                      "loops_per_s"));
    std::printf("closed loops/s, logging %s: %.0f\n", logging, median(l));
    result(std::string("asna.loops_") + logging, median(l));
  }
}
