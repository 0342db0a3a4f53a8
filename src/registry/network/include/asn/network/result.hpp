// Small result types for refusals that are expected (bad input, unknown
// names): the network never throws for them; the error text says what was
// wrong so the dispatcher can send it back verbatim.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace asn::net {

// Empty error = success.
struct Status {
  std::string error;

  bool ok() const { return error.empty(); }
  static Status success() { return {}; }
  static Status fail(std::string why) { return Status{std::move(why)}; }
};

// A value or an error (exactly one of them is set).
template <class T>
struct Result {
  std::optional<T> value;
  std::string error;

  bool ok() const { return value.has_value(); }
  static Result success(T v) { return Result{std::move(v), {}}; }
  static Result fail(std::string why) { return Result{std::nullopt, std::move(why)}; }
};

}  // namespace asn::net
