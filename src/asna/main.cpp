// asna: the agent manager. One Tcl interpreter, its commands, and then a script, the
// console, or commands from stdin; Tcl's event loop serves all of them.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include <tcl.h>

#include <asn/version.hpp>

#include "asna/agents.hpp"
#include "asna/commands.hpp"
#include "asna/interrupt.hpp"
#include "console.hpp"
#include "evaluate.hpp"
#include "history.hpp"
#include "options.hpp"
#include "stdin_commands.hpp"

namespace {

// Every command set asna offers, installed in this order. Other parts of asna add their
// installer here (see asna/commands.hpp).
constexpr asna::CommandInstaller kCommandSets[] = {
    asna::register_shell_commands,
    asna::register_agent_commands,
};

constexpr std::size_t kHistoryLimit = 1000;

void set_global(Tcl_Interp* interp, const char* name, Tcl_Obj* value) {
    Tcl_SetVar2Ex(interp, name, nullptr, value, TCL_GLOBAL_ONLY);
}

// argv0, argv and argc as tclsh sets them.
void set_arguments(Tcl_Interp* interp, const char* argv0, const asna::Options& o) {
    Tcl_Obj* args = Tcl_NewListObj(0, nullptr);
    for (const auto& a : o.args) {
        Tcl_ListObjAppendElement(nullptr, args, Tcl_NewStringObj(a.c_str(), -1));
    }
    set_global(interp, "argv0", Tcl_NewStringObj(o.file.empty() ? argv0 : o.file.c_str(), -1));
    set_global(interp, "argv", args);
    set_global(interp, "argc", Tcl_NewIntObj(static_cast<int>(o.args.size())));
}

// Tcl writes CRLF to terminals, which already turn LF into CRLF themselves.
void plain_newlines(int which, int fd) {
    Tcl_Channel chan = Tcl_GetStdChannel(which);
    if (chan != nullptr && isatty(fd)) Tcl_SetChannelOption(nullptr, chan, "-translation", "lf");
}

}  // namespace

int main(int argc, char** argv) {
    const asna::Options o = asna::parse_options(argc, argv);
    switch (o.action) {
        case asna::Options::Action::help:
            std::fputs(asna::usage(), stdout);
            return 0;
        case asna::Options::Action::version:
            std::printf("asna %s\n", asn::kVersion);
            return 0;
        case asna::Options::Action::bad:
            std::fprintf(stderr, "asna: %s (try 'asna --help')\n", o.error.c_str());
            return 2;
        case asna::Options::Action::run:
            break;
    }

    // Through the environment, so the agent commands, and any asna or asnd this one starts,
    // use the same secret.
    if (!o.secret_file.empty()) setenv("ASN_SECRET_FILE", o.secret_file.c_str(), 1);

    Tcl_FindExecutable(argv[0]);
    Tcl_Interp* interp = Tcl_CreateInterp();
    if (Tcl_Init(interp) != TCL_OK) {
        std::fprintf(stderr, "asna: warning: Tcl's library did not load: %s\n",
                     Tcl_GetStringResult(interp));
    }
    for (asna::CommandInstaller install : kCommandSets) {
        if (install(interp) != TCL_OK) {
            std::fprintf(stderr, "asna: %s\n", Tcl_GetStringResult(interp));
            return 1;
        }
    }

    const bool console = (o.file.empty() || o.interactive) && isatty(STDIN_FILENO);
    set_arguments(interp, argv[0], o);
    set_global(interp, "tcl_interactive", Tcl_NewIntObj(console ? 1 : 0));
    if (console) {
        asna::install_interrupt_handler(interp);
        plain_newlines(TCL_STDOUT, STDOUT_FILENO);
        plain_newlines(TCL_STDERR, STDERR_FILENO);
    }

    if (!o.file.empty()) {
        // As a `source` command: a top-level evaluation clears a Ctrl-C's cancellation
        // when it ends, so the console after -i starts clean.
        Tcl_Obj* source = Tcl_NewListObj(0, nullptr);
        Tcl_IncrRefCount(source);
        Tcl_ListObjAppendElement(nullptr, source, Tcl_NewStringObj("source", -1));
        Tcl_ListObjAppendElement(nullptr, source, Tcl_NewStringObj(o.file.c_str(), -1));
        int code;
        {
            asna::RunningCommand running;
            code = Tcl_EvalObjEx(interp, source, TCL_EVAL_GLOBAL);
        }
        asna::drop_spent_cancellations(interp);
        Tcl_DecrRefCount(source);
        if (code != TCL_OK) asna::print_error(interp, code, true);
        if (!o.interactive) Tcl_Exit(code == TCL_OK ? 0 : 1);
    }

    int status;
    if (console) {
        asna::History history(asna::History::default_path(), kHistoryLimit);
        status = asna::run_console(interp, history);
    } else {
        status = asna::run_stdin_commands(interp);
    }
    Tcl_Exit(status);
}
