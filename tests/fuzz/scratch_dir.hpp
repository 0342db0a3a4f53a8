// A fuzz target's scratch folder in $TMPDIR (default /tmp), made once and
// removed when the target exits (libFuzzer ends with exit()). Empty if it
// cannot be made.
#pragma once

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace asn::fuzz {

inline std::string scratch_dir(const std::string& prefix) {
  static std::string dir;
  const char* tmp = std::getenv("TMPDIR");
  std::string t = std::string(tmp && *tmp ? tmp : "/tmp") + "/" + prefix + "-XXXXXX";
  std::vector<char> name(t.begin(), t.end());
  name.push_back('\0');
  if (mkdtemp(name.data()) == nullptr) return "";
  dir = name.data();
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  });
  return dir;
}

}  // namespace asn::fuzz
