#pragma once
// A real Tcl interpreter with the shell's commands, deleted at the end of the test.
#include <tcl.h>

#include "asna/commands.hpp"

struct Interp {
    Tcl_Interp* tcl;

    Interp() {
        Tcl_FindExecutable(nullptr);
        tcl = Tcl_CreateInterp();
        Tcl_Init(tcl);
        asna::register_shell_commands(tcl);
    }
    ~Interp() { Tcl_DeleteInterp(tcl); }
    Interp(const Interp&) = delete;
    Interp& operator=(const Interp&) = delete;

    int eval(const char* script) {
        Tcl_Obj* obj = Tcl_NewStringObj(script, -1);
        Tcl_IncrRefCount(obj);
        const int code = Tcl_EvalObjEx(tcl, obj, TCL_EVAL_GLOBAL);
        Tcl_DecrRefCount(obj);
        return code;
    }
    std::string result() const { return Tcl_GetStringResult(tcl); }
};
