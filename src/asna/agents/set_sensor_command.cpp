// ASNA-set-sensor handle value: the sensor agent reports a new value for its proposition and
// returns once the registry has it.
#include <string>

#include "asna/error_code.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {

int set_sensor_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 3) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle value");
        return TCL_ERROR;
    }
    Agent* a = static_cast<Manager*>(data)->find(interp, objv[1]);
    if (a == nullptr || require_role(interp, *a, Role::sensor, "ASNA-set-sensor") != TCL_OK) {
        return TCL_ERROR;
    }
    const std::string value = Tcl_GetString(objv[2]);
    if (value.empty()) return fail(interp, "ASNA-set-sensor: empty value for " + a->proposition);
    Tcl_Obj* pv[2] = {Tcl_NewStringObj(a->proposition.c_str(), -1), objv[2]};
    Tcl_Obj* words[2] = {Tcl_NewStringObj("ASNR-update-sensor-value", -1), Tcl_NewListObj(2, pv)};
    Tcl_Obj* cmd = Tcl_NewListObj(2, words);
    Tcl_IncrRefCount(cmd);
    // Setting a value twice does no harm: lost in flight, it is sent again.
    const std::uint64_t order = ++a->values_sent;
    const int code = agent_request(interp, *a, cmd, kAnswerTimeout, AfterLoss::resend);
    Tcl_DecrRefCount(cmd);
    // A wait that timed out or was interrupted ends the call, not the registry's work: a
    // registry that was only slow (stopped, swapping) takes the value when it gets to it.
    const std::string why = code == TCL_OK ? "" : error_code(interp);
    const bool unanswered = why == "ASNA TIMEOUT" || why == "ASNA INTERRUPTED";
    // Calls made while another waits (from timers) return last sent first; the registry holds
    // the value sent last.
    if ((code == TCL_OK || unanswered) && order > a->value_sent) {
        a->value = value;
        a->value_sent = order;
    }
    if (code != TCL_OK) return code;
    Tcl_ResetResult(interp);
    return TCL_OK;
}

}  // namespace asna
