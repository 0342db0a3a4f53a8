// Parameter names, their checks, and the number text both ways.
#include "asn/network/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

#include "quoted.hpp"

namespace asn::net {

std::string_view to_string(Semantics s) {
  return s == Semantics::thesis ? "thesis" : "effects";
}

Result<Semantics> parse_semantics(std::string_view text) {
  if (text == "thesis") return Result<Semantics>::success(Semantics::thesis);
  if (text == "effects") return Result<Semantics>::success(Semantics::effects);
  return Result<Semantics>::fail("semantics must be thesis or effects, not " +
                                 quoted(text));
}

const char* const* param_names() {
  static const char* const names[] = {"gamma", "phi",       "delta",           "pi", "theta",
                                      "theta-decay", "semantics", "max-invocations", nullptr};
  return names;
}

Status check_param(std::string_view name, double v) {
  std::string n(name);
  if (!std::isfinite(v)) return Status::fail(n + " must be a finite number");
  // theta-decay and max-invocations have ranges of their own, which their errors give whole.
  if (name != "max-invocations" && name != "theta-decay" && v > kMaxMagnitude)
    return Status::fail(n + " must be at most 1e15, not " + format_number(v));
  if (name == "gamma" || name == "pi" || name == "theta") {
    if (!(v > 0)) return Status::fail(n + " must be > 0, not " + format_number(v));
    if (name == "gamma" && v < kMinGamma)
      return Status::fail("gamma must be at least 1e-15, not " + format_number(v) +
                          " (phi/gamma and delta/gamma would overflow)");
  } else if (name == "phi" || name == "delta") {
    if (!(v >= 0)) return Status::fail(n + " must be >= 0, not " + format_number(v));
  } else if (name == "theta-decay") {
    if (!(v > 0 && v <= 1))
      return Status::fail("theta-decay must be in (0, 1], not " + format_number(v));
  } else if (name == "max-invocations") {
    if (!(v >= 1) || v != std::floor(v) || v > 2147483647)
      return Status::fail("max-invocations must be an integer >= 1 and at most 2147483647, not " +
                          format_number(v));
  } else {
    return Status::fail("unknown parameter \"" + n + "\"");
  }
  return Status::success();
}

std::string format_number(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Result<double> parse_number(std::string_view text) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  // from_chars refuses a leading '+'; one sign only ("+-5" is not -5).
  if (b != e && *b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  // Out of range is an overflow (not finite, below) or an underflow: say which.
  if (r.ec == std::errc::result_out_of_range && r.ptr == e &&
      !(b != text.data() && *b == '-') && std::fabs(std::strtod(std::string(text).c_str(), nullptr)) < 1)
    return Result<double>::fail(quoted(text) + " is too small to hold: the least number above 0 is 5e-324 (write 0 for 0)");
  if (text.empty() || (b != text.data() && b != e && *b == '-') || r.ec != std::errc() || r.ptr != e ||
      !std::isfinite(v))
    return Result<double>::fail(quoted(text) + " is not a finite number");
  // "-0" is 0: a parameter or a weight of -0 would send flows of -0 and log them so.
  return Result<double>::success(v + 0.0);
}

}  // namespace asn::net
