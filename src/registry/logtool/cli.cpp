// Options and positional arguments, with errors that say which word was wrong.
#include "cli.hpp"

#include <charconv>
#include <cmath>

namespace asn::logtool {

std::string Args::value(std::string_view name, std::string fallback) const {
  auto it = options.find(name);
  return it == options.end() ? fallback : it->second.back();
}

const std::vector<std::string>& Args::values(std::string_view name) const {
  static const std::vector<std::string> none;
  auto it = options.find(name);
  return it == options.end() ? none : it->second;
}

std::uint64_t Args::number(std::string_view name, std::uint64_t fallback) const {
  if (!has(name)) return fallback;
  std::string text = value(name);
  std::uint64_t n = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw UsageError(std::string(name) + " wants a whole number >= 0, not '" + text + "'");
  return n;
}

double Args::real(std::string_view name, double fallback) const {
  if (!has(name)) return fallback;
  std::string text = value(name);
  double v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() ||
      !std::isfinite(v) || v < 0)
    throw UsageError(std::string(name) + " wants a number >= 0, not '" + text + "'");
  return v;
}

Args parse_args(const std::vector<std::string>& argv, const std::vector<OptionSpec>& specs) {
  Args args;
  bool only_positional = false;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& word = argv[i];
    if (only_positional || word.size() < 2 || word[0] != '-') {
      args.positional.push_back(word);
      continue;
    }
    if (word == "--") {
      only_positional = true;
      continue;
    }
    if (word == "--help" || word == "-h") {
      args.help = true;
      continue;
    }
    std::string name = word, value;
    bool inline_value = false;
    if (auto eq = word.find('='); eq != std::string::npos) {
      name = word.substr(0, eq);
      value = word.substr(eq + 1);
      inline_value = true;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name) spec = &s;
    if (!spec) throw UsageError("unknown option '" + name + "'");
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= argv.size()) throw UsageError(name + " needs a value");
      value = argv[++i];
    } else if (!spec->takes_value && inline_value) {
      throw UsageError(name + " takes no value");
    }
    args.options[name].push_back(value);
  }
  return args;
}

void expect_positional(const Args& args, std::size_t n, std::string_view what) {
  if (args.positional.size() < n) throw UsageError("missing " + std::string(what));
  if (args.positional.size() > n)
    throw UsageError("unexpected argument '" + args.positional[n] + "'");
}

}  // namespace asn::logtool
