#pragma once
// Commands read from stdin when it is not a terminal (a pipe, a file): each complete command
// is evaluated as soon as it has been read, with Tcl's event loop running in between. No
// readline. Results are not printed; errors go to stderr as "error: MESSAGE".
#include <tcl.h>

namespace asna {

// Runs until end of input; returns 0, or 1 when the last command failed.
int run_stdin_commands(Tcl_Interp* interp);

}  // namespace asna
