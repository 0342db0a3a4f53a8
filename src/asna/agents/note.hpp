#pragma once
// What asna itself has to say while it serves its agents (a body that failed, a registry back
// after a restart, a message refused) goes to Tcl's stderr channel rather than straight to the
// file: in the console, the layer stacked on that channel prints it above the line being typed
// and draws the line again (console_output.hpp).

namespace asna {

// printf-style; one line, the newline included in fmt.
void note(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace asna
