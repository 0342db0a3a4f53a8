// Tcl_SplitList and Tcl_Merge need no interpreter beyond one for the error
// message; it is created once, evaluates nothing, and lives as long as asnd.
#include "asnd/request.hpp"

#include <tcl.h>

namespace asnd {
namespace {

Tcl_Interp* message_interp() {
  static Tcl_Interp* interp = [] {
    Tcl_FindExecutable(nullptr);
    return Tcl_CreateInterp();
  }();
  return interp;
}

}  // namespace

bool split_request(const std::string& payload, std::vector<std::string>& words, std::string& err) {
  words.clear();
  if (payload.find('\0') != std::string::npos) {
    err = "a request cannot contain a NUL byte";
    return false;
  }
  Tcl_Interp* interp = message_interp();
  int argc = 0;
  const char** argv = nullptr;
  if (Tcl_SplitList(interp, payload.c_str(), &argc, &argv) != TCL_OK) {
    err = std::string("a request must be a Tcl command: ") + Tcl_GetStringResult(interp);
    Tcl_ResetResult(interp);
    return false;
  }
  for (int i = 0; i < argc; ++i) words.emplace_back(argv[i]);
  Tcl_Free(reinterpret_cast<char*>(argv));
  if (words.empty()) {
    err = "empty request";
    return false;
  }
  return true;
}

std::string merge_list(const std::vector<std::string>& words) {
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  char* merged = Tcl_Merge(static_cast<int>(argv.size()), argv.data());
  std::string out(merged);
  Tcl_Free(merged);
  return out;
}

}  // namespace asnd
