#include "asn/dispatcher/tunables.hpp"

#include <cmath>
#include <thread>

#include "asn/dispatcher/pv_list.hpp"
#include "asn/network/params.hpp"

namespace asn::reg {

namespace {

const char* const kNames[] = {"rate",         "lockstep",    "logging",         "log-flow-limit",
                              "ping-interval", "ping-timeout", "ping-misses", "eval-time-limit",
                              "threads",      nullptr};

bool positive(std::string_view name, std::string_view text, bool allow_zero, double& out,
              std::string& err) {
  auto r = asn::net::parse_number(text);
  if (!r.ok() || *r.value < 0 || (!allow_zero && *r.value == 0)) {
    err = std::string(name) + " must be a number " + (allow_zero ? ">= 0" : "> 0") + ", not \"" +
          named(text) + "\"";
    return false;
  }
  out = *r.value;
  return true;
}

// A whole number: first as positive() has it, then at most `most`; `range`
// is how every error about it puts it ("from 1 to 64"), so a user learns
// the whole range whichever end was missed.
bool whole(std::string_view name, std::string_view text, bool allow_zero, double most,
           const char* range, double& out, std::string& err) {
  if (positive(name, text, allow_zero, out, err) && out == std::floor(out) && out <= most) return true;
  err = std::string(name) + " must be a whole number " + range + ", not \"" + named(text) + "\"";
  return false;
}

// Seconds become clock durations and timer deadlines: past a day they would
// overflow the clock's arithmetic, and nobody means them.
constexpr double kMinSeconds = 0.001;
constexpr double kMaxSeconds = 86400;

bool seconds(std::string_view name, std::string_view text, double& out, std::string& err) {
  if (!positive(name, text, false, out, err)) return false;
  // Below a millisecond a check or a time limit would take the registry's
  // whole core, or stop every command before it starts.
  if (out >= kMinSeconds && out <= kMaxSeconds) return true;
  err = std::string(name) + " must be from 0.001 seconds (a millisecond) to 86400 (a day), not \"" +
        named(text) + "\"";
  return false;
}

}  // namespace

const char* const* tunable_names() { return kNames; }

unsigned default_threads() {
  const unsigned n = std::thread::hardware_concurrency();  // 0 when unknown
  return n < 1 ? 1 : n > 64 ? 64 : n;
}

bool set_tunable(Tunables& t, std::string_view name, std::string_view value, std::string& err) {
  double d = 0;
  if (name == "rate") {
    if (positive(name, value, true, d, err)) {
      if (d > 0 && 1 / d > kMaxSeconds)
        err = "rate must be 0 or at least one step a day (1/86400), not \"" + named(value) + "\"";
      else
        t.rate = d;
    }
  } else if (name == "lockstep") {
    if (value == "on" || value == "1" || value == "true") {
      t.lockstep = true;
    } else if (value == "off" || value == "0" || value == "false") {
      t.lockstep = false;
    } else {
      err = "lockstep must be on or off, not \"" + named(value) + "\"";
    }
  } else if (name == "logging") {
    if (value == "all") {
      t.logging = Logging::all;
    } else if (value == "jsonl") {
      t.logging = Logging::jsonl;
    } else if (value == "off") {
      t.logging = Logging::off;
    } else {
      err = "logging must be all, jsonl or off, not \"" + named(value) + "\"";
    }
  } else if (name == "log-flow-limit") {
    // Whole numbers up to a billion: more flows than that in one step would
    // not fit in memory anyway.
    if (whole(name, value, true, 1e9, "from 0 (no limit) to 1000000000", d, err))
      t.log_flow_limit = static_cast<std::uint64_t>(d);
  } else if (name == "threads") {
    if (whole(name, value, false, 64, "from 1 to 64", d, err)) t.threads = static_cast<unsigned>(d);
  } else if (name == "ping-interval") {
    if (seconds(name, value, d, err)) t.ping_interval = d;
  } else if (name == "ping-timeout") {
    if (seconds(name, value, d, err)) t.ping_timeout = d;
  } else if (name == "eval-time-limit") {
    if (seconds(name, value, d, err)) t.eval_time_limit = d;
  } else if (name == "ping-misses") {
    if (whole(name, value, false, 1000000, "from 1 to 1000000", d, err)) t.ping_misses = static_cast<int>(d);
  } else {
    return false;
  }
  return true;
}

bool get_tunable(const Tunables& t, std::string_view name, std::string& out) {
  using asn::net::format_number;
  if (name == "rate") {
    out = format_number(t.rate);
  } else if (name == "lockstep") {
    out = t.lockstep ? "on" : "off";
  } else if (name == "logging") {
    out = t.logging == Logging::all ? "all" : t.logging == Logging::jsonl ? "jsonl" : "off";
  } else if (name == "log-flow-limit") {
    out = std::to_string(t.log_flow_limit);
  } else if (name == "threads") {
    out = std::to_string(t.threads);
  } else if (name == "ping-interval") {
    out = format_number(t.ping_interval);
  } else if (name == "ping-timeout") {
    out = format_number(t.ping_timeout);
  } else if (name == "ping-misses") {
    out = std::to_string(t.ping_misses);
  } else if (name == "eval-time-limit") {
    out = format_number(t.eval_time_limit);
  } else {
    return false;
  }
  return true;
}

std::chrono::steady_clock::time_point step_taken(std::chrono::steady_clock::time_point due,
                                                 std::chrono::steady_clock::time_point now,
                                                 double rate) {
  if (rate <= 0) return now;
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate));
  return now < due + period ? due : now;
}

}  // namespace asn::reg
