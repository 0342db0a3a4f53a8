// The one way asna's commands wait: Tcl's event loop keeps running, Ctrl-C ends the wait.
#include "asna/wait.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "asna/interrupt.hpp"

namespace asna {
namespace {

std::vector<const std::function<bool()>*> open_waits;  // innermost last

void mark_expired(ClientData expired) { *static_cast<bool*>(expired) = true; }

int interrupted(Tcl_Interp* interp) {
    // A cancelled script leaves Tcl's own message ("interrupted", from the SIGINT handler).
    if (Tcl_Canceled(interp, TCL_LEAVE_ERR_MSG) == TCL_ERROR) return TCL_ERROR;
    Tcl_SetObjResult(interp, Tcl_NewStringObj("interrupted", -1));
    Tcl_SetErrorCode(interp, "ASNA", "INTERRUPTED", nullptr);
    return TCL_ERROR;
}

int wait_loop(Tcl_Interp* interp, const std::function<bool()>& done, const bool* expired) {
    const WaitScope scope(done);
    const unsigned long seen = interrupt_count();
    while (!done()) {
        if (expired != nullptr && *expired) return TCL_BREAK;
        // A Ctrl-C served before this wait began (by a body that ran while the answer was
        // read straight from the connection, say) ends it before it sleeps.
        if (Tcl_Canceled(interp, TCL_LEAVE_ERR_MSG) == TCL_ERROR) return TCL_ERROR;
        Tcl_DoOneEvent(TCL_ALL_EVENTS);
        if (done()) break;
        if (interrupt_count() != seen) return interrupted(interp);
        if (Tcl_Canceled(interp, TCL_LEAVE_ERR_MSG) == TCL_ERROR) return TCL_ERROR;
    }
    return TCL_OK;
}

}  // namespace

WaitScope::WaitScope(const std::function<bool()>& done) { open_waits.push_back(&done); }

WaitScope::~WaitScope() { open_waits.pop_back(); }

bool a_wait_is_over() {
    return std::any_of(open_waits.begin(), open_waits.end(), [](auto* done) { return (*done)(); });
}

int wait_until(Tcl_Interp* interp, const std::function<bool()>& done,
               std::chrono::milliseconds timeout, std::string_view what) {
    bool expired = false;
    const auto ms = static_cast<int>(std::max<long long>(0, timeout.count()));
    Tcl_TimerToken timer = Tcl_CreateTimerHandler(ms, mark_expired, &expired);
    const int code = wait_loop(interp, done, &expired);
    Tcl_DeleteTimerHandler(timer);
    if (code != TCL_BREAK) return code;
    std::string message = "timed out after " + std::to_string(ms) + " ms waiting for ";
    message += what;
    Tcl_SetObjResult(interp, Tcl_NewStringObj(message.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "TIMEOUT", nullptr);
    return TCL_ERROR;
}

int wait_until(Tcl_Interp* interp, const std::function<bool()>& done) {
    return wait_loop(interp, done, nullptr);
}

}  // namespace asna
