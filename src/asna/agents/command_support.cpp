#include "command_support.hpp"

#include "appcom/frame.hpp"

namespace asna {

int fail(Tcl_Interp* interp, const std::string& message, const char* code) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj(message.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", code, nullptr);
    return TCL_ERROR;
}

int parse_daemon_address(Tcl_Interp* interp, Tcl_Obj* host, Tcl_Obj* port, std::string& h,
                         std::uint16_t& p) {
    h = Tcl_GetString(host);
    if (h.empty()) return fail(interp, "empty daemon host");
    int n = 0;
    if (Tcl_GetIntFromObj(nullptr, port, &n) != TCL_OK || n < 1 || n > 65535) {
        return fail(interp, std::string("bad daemon port \"") + Tcl_GetString(port) +
                                "\": expected an integer from 1 to 65535");
    }
    p = static_cast<std::uint16_t>(n);
    return TCL_OK;
}

int agent_request(Tcl_Interp* interp, Agent& a, Tcl_Obj* command,
                  std::optional<std::chrono::milliseconds> timeout) {
    appcom::Frame f;
    f.source = a.tag;
    f.payload = Tcl_GetString(command);
    appcom::Frame reply;
    auto link = a.link;  // the agent may be retired while we wait
    const std::string what = "registry " + a.registry + " to answer " + a.handle;
    if (link->request(interp, f, reply, timeout, what) != TCL_OK) return TCL_ERROR;
    if (reply.has(appcom::kError)) {
        return fail(interp, "registry " + a.registry + ": " + reply.payload, "REGISTRY");
    }
    Tcl_SetObjResult(interp, Tcl_NewStringObj(reply.payload.c_str(), -1));
    return TCL_OK;
}

int require_role(Tcl_Interp* interp, const Agent& a, Role r, const char* command) {
    if (a.role == r) return TCL_OK;
    return fail(interp, std::string(command) + ": " + a.handle + " is a " + role_name(a.role) +
                            " agent, not a " + role_name(r) + " agent");
}

}  // namespace asna
