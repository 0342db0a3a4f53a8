// A real disk that fills up: a tmpfs of a few hundred KiB mounted on a
// folder of its own, unmounted when it goes. Only root may mount one;
// elsewhere `mounted` is false and the test says so and checks nothing.
#pragma once

#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace asn::test {

// Mounted on FOLDER/disk; the caller's FOLDER outlives it.
struct SmallDisk {
  std::filesystem::path path;
  bool mounted = false;
  SmallDisk(const std::filesystem::path& folder, const std::string& size) : path(folder / "disk") {
    std::filesystem::create_directories(path);
    mounted = geteuid() == 0 && ::mount("tmpfs", path.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) ::umount2(path.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  // A file of `bytes` bytes on the disk, to take room that removing it gives back.
  void fill(const std::string& name, std::size_t bytes) const {
    std::ofstream(path / name) << std::string(bytes, 'x');
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

}  // namespace asn::test
