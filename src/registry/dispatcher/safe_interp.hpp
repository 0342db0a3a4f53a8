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

// Called from inside a command: the line of `script` (the message under
// evaluation) the running command is on, bodies of loops included; 0 when
// Tcl cannot say (a command in a script built at run time).
int running_line(Tcl_Interp* interp, std::string_view script);

// Gives the evaluation under way in interp `seconds` more from now: for work
// that runs inside one command and is not the script's own (a script's steps).
void restart_time_limit(Tcl_Interp* interp, double seconds);

// Evaluates `script` at global level with a time limit of `seconds`, then
// unsets every variable the script left, so nothing carries over to the
// next message (unless keep_variables: a script's commands share theirs).
// The result or error message goes to `result`. With `returned`, the script is a script's
// command: *returned tells whether it ended in a `return` at the top level (in the body of an
// `if` or a loop there too), which Tcl turns into a plain result that tells nothing.
bool eval_bounded(Tcl_Interp* interp, std::string_view script, double seconds, std::string& result,
                  bool keep_variables = false, bool* returned = nullptr);

}  // namespace asn::reg
