// Output names and early checks.
#include "output.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli.hpp"

namespace asn::logtool {

Format format_of(const std::string& path, bool allow_dot) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.ends_with(".png")) return Format::png;
  if (lower.ends_with(".svg")) return Format::svg;
  if (allow_dot && lower.ends_with(".dot")) return Format::dot;
  throw UsageError("-o " + path + ": the file name must end in .png" +
                   std::string(allow_dot ? ", .svg or .dot" : " or .svg"));
}

void check_writable(const std::string& path) {
  std::error_code ec;
  bool existed = std::filesystem::exists(path, ec);
  {
    std::ofstream out(path, std::ios::app);
    if (!out) throw Failure("cannot write " + path + ": " + std::strerror(errno));
  }
  if (!existed) std::filesystem::remove(path, ec);
}

void check_written(const std::string& path, const std::string& program) {
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  if (ec || size == 0) throw Failure(program + " wrote nothing to " + path);
}

}  // namespace asn::logtool
