#pragma once
// Waiting inside a Tcl command without freezing asna: the wait serves Tcl's event loop (sockets,
// timers, the console) and gives up on Ctrl-C. Use it for every command that waits, e.g. for a
// registry's reply.
#include <chrono>
#include <functional>
#include <string_view>

#include <tcl.h>

namespace asna {

// Serves Tcl events until done() is true. Returns TCL_OK then; or TCL_ERROR with the result
// "interrupted" (errorCode TCL CANCEL ... or ASNA INTERRUPTED) when Ctrl-C arrives or the
// interpreter's script is cancelled, or "timed out after N ms waiting for WHAT" (errorCode
// ASNA TIMEOUT) when the timeout passes first.
int wait_until(Tcl_Interp* interp, const std::function<bool()>& done,
               std::chrono::milliseconds timeout, std::string_view what);

// The same with no timeout.
int wait_until(Tcl_Interp* interp, const std::function<bool()>& done);

}  // namespace asna
