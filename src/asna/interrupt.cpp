// SIGINT -> self-pipe -> watcher thread -> Tcl_AsyncMark -> on_async on the main thread.
// Tcl_AsyncMark takes mutexes, so it is not called from the signal handler itself: the
// handler only writes one byte, which is async-signal-safe.
#include "asna/interrupt.hpp"

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <thread>
#include <vector>
#include <unistd.h>

// Tcl's own, exported for extensions (tclIntDecls.h): with force 0, the first clears the
// cancellation of an interpreter that is not evaluating, the second does so for every
// interpreter below the one it is given.
extern "C" int TclResetCancellation(Tcl_Interp* interp, int force);
extern "C" void TclSetSlaveCancelFlags(Tcl_Interp* interp, int flags, int force);

namespace asna {
namespace {

int g_pipe[2] = {-1, -1};
Tcl_AsyncHandler g_async = nullptr;
Tcl_Interp* g_interp = nullptr;
int g_running = 0;
unsigned long g_count = 0;
unsigned long g_count_at_start = 0;
std::vector<Tcl_Interp*> g_scripts;  // RunningScript's, innermost last

std::function<void()>& idle_action() {
    static std::function<void()> action;
    return action;
}

void on_sigint(int) {
    const int saved = errno;
    const char byte = 1;
    // A full pipe means a Ctrl-C is already pending: dropping this one is fine.
    [[maybe_unused]] ssize_t n = write(g_pipe[1], &byte, 1);
    errno = saved;
}

void watch(int fd) {
    char byte;
    for (;;) {
        const ssize_t n = read(fd, &byte, 1);
        if (n == 1) {
            Tcl_AsyncMark(g_async);
        } else if (n < 0 && errno == EINTR) {
            continue;
        } else {
            return;
        }
    }
}

void cancel(Tcl_Interp* interp) {
    Tcl_Obj* message = Tcl_NewStringObj("interrupted", -1);
    Tcl_IncrRefCount(message);
    Tcl_CancelEval(interp, message, nullptr, TCL_CANCEL_UNWIND);  // releases message
}

// Tcl gives the interpreter that is evaluating, or none when it is only waiting for events
// (the console idle at its prompt). Code that runs outside a console command, a timer's
// script or a skill's body started by a registry message, is cancelled too: it may be the
// very loop that keeps the console from reading the next line. Only an interpreter that is
// evaluating is cancelled: on an idle one (the main interpreter while an agent's body runs in
// its own) the cancellation would stay, and end whatever that interpreter ran next. A body
// that runs inside a script of the main interpreter's (a timer's ASNA-send, whose answer was
// read straight from the connection) belongs to that script, which is cancelled with it.
//
// Served by an event loop (Tcl names no interpreter then), the Ctrl-C may have come at the
// console's prompt, or while code that runs outside the console's commands waits in a loop of
// its own: a timer's script or a body in vwait or update. That code is interrupted, as it would
// be while it computes (its vwait used to wait on, Ctrl-C only discarding the typed line), and
// the line is discarded as at the prompt.
int on_async(ClientData, Tcl_Interp* busy, int code) {
    ++g_count;
    if (g_running > 0 || busy != nullptr) {
        if (g_running > 0 || busy == g_interp || Tcl_InterpActive(g_interp)) cancel(g_interp);
        if (busy != nullptr && busy != g_interp) cancel(busy);
        return code;
    }
    if (Tcl_InterpActive(g_interp)) cancel(g_interp);
    if (!g_scripts.empty() && !Tcl_InterpDeleted(g_scripts.back())) cancel(g_scripts.back());
    if (idle_action()) idle_action()();
    return code;
}

}  // namespace

void install_interrupt_handler(Tcl_Interp* interp) {
    g_interp = interp;
    if (g_async == nullptr) {
        if (pipe2(g_pipe, O_CLOEXEC) != 0) return;  // no pipe: Ctrl-C keeps its default action
        fcntl(g_pipe[1], F_SETFL, O_NONBLOCK);
        g_async = Tcl_AsyncCreate(on_async, nullptr);
        std::thread([fd = g_pipe[0]] {
            sigset_t all;
            sigfillset(&all);
            pthread_sigmask(SIG_BLOCK, &all, nullptr);  // signals belong to the main thread
            watch(fd);
        }).detach();
    }

    struct sigaction action = {};
    action.sa_handler = on_sigint;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
}

void drop_spent_cancellations(Tcl_Interp* interp) {
    TclResetCancellation(interp, 0);
    TclSetSlaveCancelFlags(interp, 0, 0);
}

void set_idle_interrupt_action(std::function<void()> action) { idle_action() = std::move(action); }

unsigned long interrupt_count() { return g_count; }

bool interrupt_requested() { return g_running > 0 && g_count != g_count_at_start; }

RunningCommand::RunningCommand() {
    if (g_running++ == 0) g_count_at_start = g_count;
}

RunningCommand::~RunningCommand() { --g_running; }

RunningScript::RunningScript(Tcl_Interp* interp) { g_scripts.push_back(interp); }

RunningScript::~RunningScript() { g_scripts.pop_back(); }

}  // namespace asna
