// Running asn-log (and asnr) as real child processes, and the traces the
// tests read: written by asnr --script when asnr is built, else by the
// thesis replay through the real network and JSONL writer.
#pragma once

#include <string>
#include <vector>

namespace asnlog_test {

struct Outcome {
  int status = -1;  // exit status
  std::string out, err;
};

// Runs ASN_BIN_DIR/<program> with `args`, stdout and stderr captured (stdout written to
// `stdout_to` instead, /dev/full say, when one is given).
Outcome run(const std::string& program, const std::vector<std::string>& args, const std::string& stdout_to = {});

// A fresh directory for one test case, removed afterwards.
struct Scratch {
  Scratch();
  ~Scratch();
  std::string path;
  std::string file(const std::string& name) const { return path + "/" + name; }
};

// Writes the thesis example `name` as DIR/NAME.jsonl and returns the path.
std::string make_trace(const std::string& name, const Scratch& dir);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);
std::vector<std::string> lines(const std::string& text);

}  // namespace asnlog_test
