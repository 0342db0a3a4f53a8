#pragma once
// The interactive console: readline's callback interface fed by a Tcl file handler on stdin,
// so Tcl's event loop is the only loop and keeps serving sockets and timers while the user
// types. Only used when stdin is a terminal.
#include <tcl.h>

namespace asna {

class History;

// Runs the console until Ctrl-D on an empty line; returns the exit status (0).
int run_console(Tcl_Interp* interp, History& history);

}  // namespace asna
