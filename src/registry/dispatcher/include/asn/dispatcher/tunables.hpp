// The registry's own settings (as opposed to the network's parameters):
// pacing, lockstep, logging and the disabled-agent checks. ASNR-set and
// ASNR-get reach them by name; docs/asnr.md lists names and defaults.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace asn::reg {

enum class Logging { all, jsonl, off };

// The machine's cores (at least 1, at most 64).
unsigned default_threads();

struct Tunables {
  double rate = 0.0;             // steps per second while spreading; 0 = as fast as possible
  bool lockstep = false;         // a step waits for every answer the previous one asked for
  Logging logging = Logging::all;
  // A step with more flows than this lists none of them in either log (one
  // line and a "flows_omitted" count instead); 0 = every flow is listed.
  std::uint64_t log_flow_limit = 10000;
  double ping_interval = 2.0;    // seconds between checks for disabled agents
  double ping_timeout = 10.0;    // seconds an agent has to answer a message
  int ping_misses = 3;           // unanswered messages before an agent is amputated
  double eval_time_limit = 1.0;  // seconds one message's evaluation may take
  // Threads sharing the step of a network of 2,048 skills or more while no
  // log lists flows: the machine's cores, at most 64.
  unsigned threads = default_threads();
};

// Sets a tunable by name. Returns false if `name` is not a tunable; sets
// err (and changes nothing) if the value is refused.
bool set_tunable(Tunables& t, std::string_view name, std::string_view value, std::string& err);
// The tunable's value as text; false if `name` is not a tunable.
bool get_tunable(const Tunables& t, std::string_view name, std::string& out);
// Every tunable's name, for error messages and ASNR-show-network.
const char* const* tunable_names();

// The time a paced step due at `due` and taken at `now` counts as taken, for the next one's due
// time at `rate`: a step less than one period late keeps the schedule (waking up late does not
// slow the rate down), a later one (spreading just started, or the registry fell behind) starts
// it again from `now`, with no burst of steps to catch up. At rate 0 it is `now`.
std::chrono::steady_clock::time_point step_taken(std::chrono::steady_clock::time_point due,
                                                 std::chrono::steady_clock::time_point now,
                                                 double rate);

}  // namespace asn::reg
