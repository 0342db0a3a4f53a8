// bench-logs: what the log writers add to a step of the Dude network and of
// a random 10,000-skill network (also with asnr's default log-flow-limit of
// 10,000 flows per step), written to /dev/null under three flush
// policies: every line flushed (the writers' default: one write(2) per
// record), flushed once per step (what asnr does: it also flushes before
// every message it sends), and never flushed by hand (the 64 KiB stdio
// buffer fills and is written: the formatting alone). Also the cost of one
// shortest round-trip double (std::to_chars) on the values a run produces.
//
// Times are process CPU time (user + system), each the median of five runs.
// Lines starting with "result" are for scripts/bench: result KEY VALUE.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "asn/logs/jsonl_log.hpp"
#include "asn/logs/text_log.hpp"
#include "asn/network/network.hpp"
#include "figures.hpp"
#include "sample_networks.hpp"

using asn::bench::NetworkSpec;
using asn::bench::cpu_now;
using asn::bench::median;
using asn::bench::result;
using asn::net::Network;

namespace {

enum class Flush { line, step, buffer };
enum class Logs { off, jsonl_no_flows, jsonl, text, all };

struct Mode {
  std::string key, label;
  Logs logs;
  Flush flush;
  std::uint64_t flow_limit = 0;  // 0: every flow listed (the writers' default)
};

// Steps for about `budget` seconds of CPU time with the writers the mode
// names; a selected skill completes before the next step, so selection
// keeps happening. Returns steps per second.
double run(const NetworkSpec& spec, const Mode& m, double budget) {
  Network net;
  asn::bench::build(net, spec);
  std::FILE* jf = std::fopen("/dev/null", "w");
  std::FILE* tf = std::fopen("/dev/null", "w");
  // As asnr does: glibc ignores the size when setvbuf is given no buffer.
  std::vector<char> jbuf(1 << 16), tbuf(1 << 16);
  std::setvbuf(jf, jbuf.data(), _IOFBF, jbuf.size());
  std::setvbuf(tf, tbuf.data(), _IOFBF, tbuf.size());
  asn::logs::JsonlLog jsonl(jf, asn::logs::JsonlOptions{m.logs != Logs::jsonl_no_flows});
  asn::logs::TextLog text(tf);
  jsonl.flush_each_line(m.flush == Flush::line);
  text.flush_each_line(m.flush == Flush::line);
  jsonl.set_flow_limit(m.flow_limit);
  text.set_flow_limit(m.flow_limit);
  const bool j = m.logs == Logs::jsonl || m.logs == Logs::jsonl_no_flows || m.logs == Logs::all;
  const bool t = m.logs == Logs::text || m.logs == Logs::all;
  if (j) net.add_observer(&jsonl);
  if (t) net.add_observer(&text);
  std::string pending;
  std::uint64_t steps = 0;
  const double t0 = cpu_now();
  double el = 0;
  do {
    if (!pending.empty()) net.complete(pending);
    pending = net.step().selected;
    if (m.flush == Flush::step) {
      std::fflush(jf);
      std::fflush(tf);
    }
    if ((++steps & 63) == 0 || spec.skills.size() > 1000) el = cpu_now() - t0;
  } while (el < budget);
  el = cpu_now() - t0;
  if (j) net.remove_observer(&jsonl);
  if (t) net.remove_observer(&text);
  std::fclose(jf);
  std::fclose(tf);
  return static_cast<double>(steps) / el;
}

// ns per std::to_chars shortest round-trip of the activations a dude run
// holds (the numbers a step record writes).
double to_chars_ns() {
  Network net;
  asn::bench::build(net, asn::bench::dude_network());
  std::vector<double> values;
  std::string pending;
  for (int i = 0; i < 200; ++i) {
    if (!pending.empty()) net.complete(pending);
    pending = net.step().selected;
    for (const auto& s : net.skills()) values.push_back(*net.activation(s.name));
    values.push_back(net.threshold());
  }
  char buf[32];
  std::size_t sink = 0;
  const int reps = 2000;
  const double t0 = cpu_now();
  for (int r = 0; r < reps; ++r)
    for (double v : values) sink += static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf);
  const double el = cpu_now() - t0;
  if (sink == 0) std::printf("(nothing formatted)\n");
  return el * 1e9 / (static_cast<double>(reps) * static_cast<double>(values.size()));
}

}  // namespace

// bench-logs [--only NET.MODE] (e.g. dude.jsonl_flows.step: one figure, to profile it).
int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-logs [--only NET.MODE]",
                           "What the log writers add to a step of the dude and a 10,000-skill network, per\n"
                           "flush policy. --only NET.MODE (e.g. dude.jsonl_flows.step) runs one figure.",
                           true);
  const std::string only = argc == 3 && std::string(argv[1]) == "--only" ? argv[2] : "";
  if (argc != 1 && only.empty()) {
    std::fprintf(stderr, "usage: bench-logs [--only NET.MODE]\n");
    return 2;
  }
  std::printf("bench-logs: steps/s with the log writers on, to /dev/null; process CPU time,\n"
              "medians of 5 runs. line: every record flushed (write(2) each); step: flushed\n"
              "once per step (as asnr does); buffer: the 64 KiB stdio buffer, never flushed.\n\n");
  const std::vector<Mode> modes = {
      {"off", "logging off", Logs::off, Flush::step},
      {"jsonl.line", "JSONL, no flows, flush per line", Logs::jsonl_no_flows, Flush::line},
      {"jsonl_flows.line", "JSONL with flows, flush per line", Logs::jsonl, Flush::line},
      {"jsonl.step", "JSONL, no flows, flush per step", Logs::jsonl_no_flows, Flush::step},
      {"jsonl_flows.step", "JSONL with flows, flush per step", Logs::jsonl, Flush::step},
      {"jsonl.buffer", "JSONL, no flows, buffered", Logs::jsonl_no_flows, Flush::buffer},
      {"jsonl_flows.buffer", "JSONL with flows, buffered", Logs::jsonl, Flush::buffer},
      {"text.step", "text log, flush per step", Logs::text, Flush::step},
      {"text.buffer", "text log, buffered", Logs::text, Flush::buffer},
      {"all.step", "both logs, flush per step", Logs::all, Flush::step},
      {"all_limited.step", "both logs, flush per step, 10,000-flow limit", Logs::all, Flush::step, 10000},
  };
  struct Net {
    std::string key, label;
    NetworkSpec spec;
    double budget;
  };
  const std::vector<Net> nets = {{"dude", "dude network (8 skills)", asn::bench::dude_network(), 0.2},
                                 {"10000", "random 10,000 skills", asn::bench::random_network(10000, 42), 0.5}};
  for (const Net& n : nets) {
    std::printf("%s\n", n.label.c_str());
    double off = 0;
    for (const Mode& m : modes) {
      if (n.key != "dude" && m.flush != Flush::step) continue;
      if (!only.empty() && only != n.key + "." + m.key) continue;
      std::vector<double> sps;
      for (int i = 0; i < 5; ++i) sps.push_back(run(n.spec, m, n.budget));
      const double s = median(sps);
      if (m.logs == Logs::off) off = s;
      std::printf("  %-46s %12.0f steps/s %10.3f us/step %6.1fx\n", m.label.c_str(), s, 1e6 / s, off / s);
      result("logs." + n.key + "." + m.key, s);
    }
  }
  if (!only.empty()) return 0;
  const double ns = to_chars_ns();
  std::printf("\nstd::to_chars, shortest round-trip, one activation: %.1f ns\n", ns);
  result("logs.to_chars_ns", ns);
  return 0;
}
