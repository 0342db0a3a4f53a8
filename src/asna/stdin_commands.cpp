// Stdin is read through Tcl's channel in non-blocking mode, so timers and sockets are served
// while the writer at the other end of the pipe takes its time.
#include "stdin_commands.hpp"

#include <string>

#include "evaluate.hpp"

namespace asna {
namespace {

struct Reader {
    Tcl_Interp* interp = nullptr;
    Tcl_Channel in = nullptr;
    std::string pending;
    int last_code = TCL_OK;
    bool done = false;
};

void on_readable(ClientData data, int);

void listen(Reader& r, bool on) {
    if (on) {
        Tcl_CreateChannelHandler(r.in, TCL_READABLE, on_readable, &r);
    } else {
        Tcl_DeleteChannelHandler(r.in, on_readable, &r);
    }
}

// The handler is off while a command runs, so a vwait in it does not read the next line. A
// command that reads stdin itself waits for its line, as in tclsh (non-blocking, it got
// nothing when the line was still to come); one that closes stdin ends the input.
void run_pending(Reader& r) {
    const std::string command = std::move(r.pending);
    r.pending.clear();
    if (command.find_first_not_of(" \t\r\n") == std::string::npos) return;
    listen(r, false);
    Tcl_SetChannelOption(nullptr, r.in, "-blocking", "1");
    r.last_code = evaluate(r.interp, command, false);
    if (Tcl_GetStdChannel(TCL_STDIN) != r.in) {  // closed: nothing more to read
        r.in = nullptr;
        r.done = true;
        return;
    }
    Tcl_SetChannelOption(nullptr, r.in, "-blocking", "0");
    listen(r, true);
}

void on_readable(ClientData data, int) {
    Reader& r = *static_cast<Reader*>(data);
    Tcl_Obj* line = Tcl_NewObj();
    Tcl_IncrRefCount(line);
    while (!r.done) {
        Tcl_SetObjLength(line, 0);
        if (Tcl_GetsObj(r.in, line) < 0) {
            if (Tcl_Eof(r.in)) {
                run_pending(r);  // an unfinished command still runs, and reports its error
                r.done = true;
            }
            break;  // otherwise: no whole line yet
        }
        r.pending += Tcl_GetString(line);
        r.pending += '\n';
        if (Tcl_CommandComplete(r.pending.c_str())) run_pending(r);
    }
    Tcl_DecrRefCount(line);
}

}  // namespace

int run_stdin_commands(Tcl_Interp* interp) {
    Reader r;
    r.interp = interp;
    r.in = Tcl_GetStdChannel(TCL_STDIN);
    if (r.in == nullptr) return 0;
    Tcl_SetChannelOption(nullptr, r.in, "-blocking", "0");
    listen(r, true);
    while (!r.done) Tcl_DoOneEvent(TCL_ALL_EVENTS);
    if (r.in != nullptr) listen(r, false);
    return r.last_code == TCL_OK ? 0 : 1;
}

}  // namespace asna
