// Running the renderers (gnuplot, dot) with a fixed argument vector: no
// shell ever sees a file name or a skill name.
#pragma once

#include <string>
#include <vector>

namespace asn::logtool {

// Runs argv[0] (searched in PATH) with the given arguments, stdin from
// /dev/null, stdout and stderr inherited, and waits for it. Throws Failure
// when it cannot be started or does not exit with status 0; the message
// names the program.
void run_program(const std::vector<std::string>& argv);

// A fresh private directory, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace asn::logtool
