// Safe child interpreters: what is left of Tcl once everything that could
// reach the file system, the process, the clock or state shared between
// agents of one role is gone, and a bounded evaluation in them.
#pragma once

#include <string>
#include <string_view>

struct Tcl_Interp;

namespace asn::reg {

// A safe child of `master` named `name`, holding only pure value commands
// (list, lindex, expr, string, dict, format, if, foreach, set, ...).
Tcl_Interp* make_safe_interp(Tcl_Interp* master, const char* name);

// Evaluates `script` at global level with a time limit of `seconds`, then
// unsets every variable the script left, so nothing carries over to the
// next message (unless keep_variables: a script's commands share theirs).
// The result or error message goes to `result`.
bool eval_bounded(Tcl_Interp* interp, std::string_view script, double seconds, std::string& result,
                  bool keep_variables = false);

}  // namespace asn::reg
