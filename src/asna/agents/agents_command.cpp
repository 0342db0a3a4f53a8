// ASNA-agents ?-long?: the live agents' handles, oldest first; -long gives one
// {handle role registry what state ignored} record each (ignored: registry messages left
// unanswered while disabled).
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int agents_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    const bool long_form = objc == 2 && std::string(Tcl_GetString(objv[1])) == "-long";
    if (objc > 2 || (objc == 2 && !long_form)) {
        Tcl_WrongNumArgs(interp, 1, objv, "?-long?");
        return TCL_ERROR;
    }
    Tcl_Obj* out = Tcl_NewListObj(0, nullptr);
    for (const Agent* a : static_cast<Manager*>(data)->live()) {
        Tcl_Obj* h = Tcl_NewStringObj(a->handle.c_str(), -1);
        if (!long_form) {
            Tcl_ListObjAppendElement(nullptr, out, h);
            continue;
        }
        std::string what = a->skill;
        if (a->role == Role::sensor || a->role == Role::goal) what = a->proposition + " " + a->value;
        Tcl_Obj* fields[6] = {h, Tcl_NewStringObj(role_name(a->role), -1),
                              Tcl_NewStringObj(a->registry.c_str(), -1),
                              Tcl_NewStringObj(what.c_str(), -1),
                              Tcl_NewStringObj(a->disabled ? "disabled" : "enabled", -1),
                              Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(a->ignored))};
        Tcl_ListObjAppendElement(nullptr, out, Tcl_NewListObj(6, fields));
    }
    Tcl_SetObjResult(interp, out);
    return TCL_OK;
}

}  // namespace asna
