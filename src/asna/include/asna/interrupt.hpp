#pragma once
// Ctrl-C in asna. SIGINT is turned into a Tcl asynchronous event; when it is served, a running
// command (see RunningCommand) is cancelled with TCL_CANCEL_UNWIND, so even `while 1 {}` or a
// `catch` around it stops; with no command running, the idle action runs instead (the console
// discards the line being typed). Without install_interrupt_handler SIGINT keeps its default
// action, which is what scripts run by `asna FILE` want.
#include <functional>

#include <tcl.h>

namespace asna {

// Installs the SIGINT handler for interp, from the interpreter's thread. Calling it again
// installs the handler again (if something replaced it) and moves Ctrl-C to interp.
void install_interrupt_handler(Tcl_Interp* interp);

// What Ctrl-C does when no command is running.
void set_idle_interrupt_action(std::function<void()> action);

// Ctrl-Cs served so far (each one counts once).
unsigned long interrupt_count();

// True when a Ctrl-C arrived since the outermost running command began.
bool interrupt_requested();

// Clears the cancellation a Ctrl-C left on interp, and on every interpreter below it, where no
// script is evaluating any more. Cancelling an interpreter cancels all its children too,
// evaluating or not (an agent's own interpreter is a child of the main one), and on one that
// is not evaluating the cancellation is never taken back: every later script there (a skill's
// body, a timer) failed at once with "eval unwound". Called where nothing is evaluating.
void drop_spent_cancellations(Tcl_Interp* interp);

// Marks a command as running for as long as the object lives (scopes nest).
class RunningCommand {
public:
    RunningCommand();
    ~RunningCommand();
    RunningCommand(const RunningCommand&) = delete;
    RunningCommand& operator=(const RunningCommand&) = delete;
};

// Marks a script that interp runs on its own, outside any command (an agent's -body run when
// its registry says so), for as long as the object lives (scopes nest). A Ctrl-C served by an
// event loop the script entered (vwait, update), where Tcl names no interpreter, interrupts
// the innermost such script, as one served while it computes does.
class RunningScript {
public:
    explicit RunningScript(Tcl_Interp* interp);
    ~RunningScript();
    RunningScript(const RunningScript&) = delete;
    RunningScript& operator=(const RunningScript&) = delete;
};

}  // namespace asna
