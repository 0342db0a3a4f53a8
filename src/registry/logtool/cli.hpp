// Command-line parsing shared by the subcommands: options with or without a
// value, repeatable options, positional arguments. Bad usage throws
// UsageError, which main turns into exit status 2.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace asn::logtool {

inline constexpr int kOk = 0;
inline constexpr int kFailure = 1;  // also "the runs differ" for diff
inline constexpr int kUsage = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Any other failure (unreadable file, renderer failed): exit status 1.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string_view name;  // "--from"
  bool takes_value;
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>, std::less<>> options;
  bool help = false;

  bool has(std::string_view name) const { return options.find(name) != options.end(); }
  // The last value given for `name`, or `fallback`.
  std::string value(std::string_view name, std::string fallback = {}) const;
  const std::vector<std::string>& values(std::string_view name) const;
  // The option as a whole unsigned number, or `fallback` when absent.
  std::uint64_t number(std::string_view name, std::uint64_t fallback) const;
  double real(std::string_view name, double fallback) const;
};

// Parses `argv` (the words after the subcommand). "--opt value" and
// "--opt=value" are both accepted; "--help"/"-h" sets help.
Args parse_args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs);

// Exactly `n` positional arguments, or a UsageError naming what is missing.
void expect_positional(const Args& args, std::size_t n, std::string_view what);

}  // namespace asn::logtool
