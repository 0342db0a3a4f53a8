#pragma once
// Running one command the user typed (console or stdin) and showing what came of it.
#include <string>

#include <tcl.h>

namespace asna {

// Evaluates a complete command at global level as a running command (Ctrl-C cancels it).
// A non-empty result goes to stdout when print_result is set; an error goes to stderr as
// "error: MESSAGE" and its errorInfo is kept for asna::errorinfo. Returns the Tcl code.
int evaluate(Tcl_Interp* interp, const std::string& command, bool print_result);

// Writes the error in the interpreter result to stderr: "error: MESSAGE", or with trace set,
// "error: " followed by the whole errorInfo. Also keeps the errorInfo for asna::errorinfo.
void print_error(Tcl_Interp* interp, int code, bool trace);

// The errorInfo of the last command that failed ("" before any failure).
const std::string& last_error_info();

}  // namespace asna
