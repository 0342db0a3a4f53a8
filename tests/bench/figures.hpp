// What the library benchmarks share: process CPU time (so the figures stay meaningful on a
// shared machine), a median, and the "result KEY VALUE" lines scripts/bench reads.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace asn::bench {

inline double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Wall-clock seconds, for work shared by threads (CPU time adds theirs up).
inline double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

inline void result(const std::string& key, double value) {
  std::printf("result %s %.6g\n", key.c_str(), value);
}

}  // namespace asn::bench
