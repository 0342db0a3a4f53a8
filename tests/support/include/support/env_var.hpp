// Sets (or, with nullptr, unsets) an environment variable for the life of the object; child
// processes started meanwhile inherit it.
#pragma once

#include <cstdlib>
#include <string>

namespace asn::test {

struct EnvVar {
  std::string name;
  bool had = false;
  std::string old;
  EnvVar(const char* n, const char* value) : name(n) {
    const char* o = std::getenv(n);
    had = o != nullptr;
    if (had) old = o;
    if (value != nullptr) setenv(n, value, 1);
    else unsetenv(n);
  }
  ~EnvVar() {
    if (had) setenv(name.c_str(), old.c_str(), 1);
    else unsetenv(name.c_str());
  }
  EnvVar(const EnvVar&) = delete;
  EnvVar& operator=(const EnvVar&) = delete;
};

}  // namespace asn::test
