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

// Makes done() known, while the scope lives, to whatever runs inside the wait: asna has one
// thread, so a wait whose end has come still returns only once the handlers it is serving
// have. wait_until opens one; a wait that serves events some other way first opens its own.
class WaitScope {
public:
    explicit WaitScope(const std::function<bool()>& done);
    ~WaitScope();
    WaitScope(const WaitScope&) = delete;
    WaitScope& operator=(const WaitScope&) = delete;
};

// True when a wait further up the stack is done: work that can be left for later (the next
// of many queued messages) should be, so that wait can return.
bool a_wait_is_over();

}  // namespace asna
