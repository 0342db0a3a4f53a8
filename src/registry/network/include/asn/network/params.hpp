// The global parameters of a skill network (Maes' gamma, phi, delta, pi,
// theta) and the semantics the step follows.
#pragma once

#include <string>
#include <string_view>

#include "asn/network/result.hpp"

namespace asn::net {

// thesis: links go through propositions only, as the 1991 registry did
// (algorithm.md B). effects: add and delete entries are effects "p := v"
// (algorithm.md C).
enum class Semantics { thesis, effects };

std::string_view to_string(Semantics s);
Result<Semantics> parse_semantics(std::string_view text);

struct Params {
  double gamma = 70.0;        // activation injected by each goal
  double phi = 20.0;          // activation injected by the state per true proposition
  double delta = 50.0;        // activation taken away by each protected goal
  double pi = 20.0;           // mean activation level: decay keeps the total at n * pi
  double theta = 45.0;        // initial threshold (the value it resets to)
  double theta_decay = 0.9;   // threshold factor in a step where nothing is selected
  Semantics semantics = Semantics::thesis;
  int max_invocations = 3;    // default for skills registered without their own
};

// Names accepted by Network::set / Network::get, in the order `describe`
// prints them: gamma phi delta pi theta theta-decay semantics max-invocations.
// (get also answers the read-only names threshold, n and step.)
const char* const* param_names();

// Checks one numeric parameter by name; empty error when acceptable.
// gamma, pi, theta > 0 (gamma at least kMinGamma); phi, delta >= 0;
// theta-decay in (0, 1]; max-invocations an integer >= 1; NaN, infinities
// and values above kMaxMagnitude always refused.
Status check_param(std::string_view name, double value);

// The largest parameter (gamma, phi, delta, pi, theta) or weight taken:
// products of a few of them stay far from overflowing a double, so every
// activation stays a finite number that the logs can write.
inline constexpr double kMaxMagnitude = 1e15;

// The smallest gamma taken. gamma divides phi and delta in the forward and
// conflicter flows; at 1e-15 those ratios stay at most 1e30, where a smaller
// gamma (1e-300, with phi 1e15) made them infinite and the decay then NaN.
inline constexpr double kMinGamma = 1e-15;

// Shortest text that reads back to exactly the same double.
std::string format_number(double value);

// Parses a whole string as a finite double ("70", "0.9", "1e3"); refuses
// anything else with an error naming the text.
Result<double> parse_number(std::string_view text);

}  // namespace asn::net
