#pragma once
// How command sets reach asna's interpreter. Each part of asna that offers Tcl commands
// exposes one installer; main.cpp lists them in one table and runs them in order on the
// interpreter before any script or console input is evaluated.
#include <tcl.h>

namespace asna {

// Creates a set of commands in interp. Returns TCL_OK, or TCL_ERROR with the reason in the
// interpreter result (asna then stops with that message and exit status 1).
using CommandInstaller = int (*)(Tcl_Interp* interp);

// The shell's own commands: asna::errorinfo, and the ::asna::completions word list.
int register_shell_commands(Tcl_Interp* interp);

}  // namespace asna
