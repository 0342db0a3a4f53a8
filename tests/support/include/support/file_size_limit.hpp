// A disk that fills, without root: the file-size limit (RLIMIT_FSIZE, what
// `ulimit -f` sets). A write past it fails (EFBIG, "File too large") as a
// write to a full disk fails (ENOSPC), and lifting it gives the room back.
// The hard limit is left alone, so any process may lift its soft limit again.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <catch2/catch.hpp>
#include <cstdint>

namespace asn::test {

// Files of process pid take no byte past `bytes`; lift_file_size_limit undoes it.
inline void limit_file_size(pid_t pid, std::uint64_t bytes) {
  rlimit now{};
  REQUIRE(prlimit(pid, RLIMIT_FSIZE, nullptr, &now) == 0);
  now.rlim_cur = static_cast<rlim_t>(bytes);
  REQUIRE(prlimit(pid, RLIMIT_FSIZE, &now, nullptr) == 0);
}

inline void lift_file_size_limit(pid_t pid) {
  rlimit now{};
  REQUIRE(prlimit(pid, RLIMIT_FSIZE, nullptr, &now) == 0);
  now.rlim_cur = now.rlim_max;
  REQUIRE(prlimit(pid, RLIMIT_FSIZE, &now, nullptr) == 0);
}

// This process's limit for as long as it lives, so the children it starts
// meanwhile inherit it (the test itself writes no file meanwhile).
struct FileSizeLimit {
  explicit FileSizeLimit(std::uint64_t bytes) {
    REQUIRE(getrlimit(RLIMIT_FSIZE, &before) == 0);
    limit_file_size(0, bytes);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &before); }
  rlimit before{};
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
};

}  // namespace asn::test
