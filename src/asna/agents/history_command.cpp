// ASNA-history ?handle?: every message sent and received (the last 10,000), oldest first, as
// {time dir handle text} records; with a handle (an agent's, live or gone, or - for asna
// itself), only that one's.
#include <cstdio>

#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int history_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc > 2) {
        Tcl_WrongNumArgs(interp, 1, objv, "?handle?");
        return TCL_ERROR;
    }
    const bool filtered = objc == 2;
    const std::string only = filtered ? Tcl_GetString(objv[1]) : "";
    // "-" is asna itself; any other name ("" too) must be an agent's, live or gone (freed too:
    // the records name it by its handle).
    if (filtered && only != "-" && !static_cast<Manager*>(data)->made(interp, objv[1]))
        return TCL_ERROR;
    Tcl_Obj* out = Tcl_NewListObj(0, nullptr);
    for (const MessageRecord& r : static_cast<Manager*>(data)->history().records()) {
        if (filtered && r.handle != only) continue;
        char when[32];
        std::snprintf(when, sizeof when, "%.3f", r.time);
        Tcl_Obj* fields[4] = {Tcl_NewStringObj(when, -1), Tcl_NewStringObj(r.dir.c_str(), -1),
                              Tcl_NewStringObj(r.handle.c_str(), -1),
                              Tcl_NewStringObj(r.text.c_str(), -1)};
        Tcl_ListObjAppendElement(nullptr, out, Tcl_NewListObj(4, fields));
    }
    Tcl_SetObjResult(interp, out);
    return TCL_OK;
}

}  // namespace asna
