// asnr --script: the registry with no network. The file's commands are
// evaluated in order, each in an interpreter holding every role's
// registry-side commands (still safe), and the logs are written as in a
// networked run.
#pragma once

#include <cstdio>
#include <string>

namespace appcom {
class Log;
}

namespace asn::reg {

struct ScriptOptions {
  std::string file;
  std::string name;     // default: the file's base name without extension
  std::string log_dir;
  bool keep_going = false;
  // Set (by a signal handler) to stop the run: between two commands, or
  // between two steps of one ASNR-spread-for.
  const volatile bool* stop = nullptr;
};

// Exit status: 0 when every command succeeded; 1 when one failed (the first
// stops the run unless keep_going) or the file or logs could not be opened.
// Errors are written to `err` as "FILE:LINE: message". Stopped by `stop`: 1,
// with the line and the step it stopped at.
int run_script(const ScriptOptions& opt, appcom::Log& plog, std::FILE* err);

}  // namespace asn::reg
