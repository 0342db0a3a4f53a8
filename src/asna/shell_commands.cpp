// The shell's own Tcl commands.
#include "asna/commands.hpp"
#include "asna/completion.hpp"
#include "evaluate.hpp"

namespace asna {
namespace {

// asna::errorinfo -- the errorInfo (message and Tcl stack) of the last command that failed.
int errorinfo_cmd(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 1) {
        Tcl_WrongNumArgs(interp, 1, objv, nullptr);
        return TCL_ERROR;
    }
    const std::string& info = last_error_info();
    Tcl_SetObjResult(interp, Tcl_NewStringObj(info.data(), static_cast<int>(info.size())));
    return TCL_OK;
}

}  // namespace

int register_shell_commands(Tcl_Interp* interp) {
    if (Tcl_FindNamespace(interp, "::asna", nullptr, TCL_GLOBAL_ONLY) == nullptr &&
        Tcl_CreateNamespace(interp, "::asna", nullptr, nullptr) == nullptr) {
        return TCL_ERROR;
    }
    Tcl_CreateObjCommand(interp, "::asna::errorinfo", errorinfo_cmd, nullptr, nullptr);
    if (Tcl_SetVar2Ex(interp, kCompletionVariable, nullptr, Tcl_NewListObj(0, nullptr),
                      TCL_GLOBAL_ONLY | TCL_LEAVE_ERR_MSG) == nullptr) {
        return TCL_ERROR;
    }
    return TCL_OK;
}

}  // namespace asna
