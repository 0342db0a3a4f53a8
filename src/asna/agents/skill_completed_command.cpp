// ASNA-skill-completed handle: the skill agent tells the registry it has finished, whatever
// the world made of it; returns once the registry has it.
#include <cstdio>

#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"
#include "note.hpp"

namespace asna {

int skill_completed_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 2) {
        Tcl_WrongNumArgs(interp, 1, objv, "handle");
        return TCL_ERROR;
    }
    Agent* a = static_cast<Manager*>(data)->find(interp, objv[1]);
    if (a == nullptr || require_role(interp, *a, Role::skill, "ASNA-skill-completed") != TCL_OK ||
        await_agent(interp, *a) != TCL_OK) {
        return TCL_ERROR;
    }
    // The registry that started it died; the one that replaced it never did, and would
    // refuse the report as "not executing". Completions come in the order of the executions,
    // so this one is the lost execution's even when the new registry has started the skill
    // again meanwhile: that execution's completion is the next one.
    if (a->completions_lost > 0) {
        --a->completions_lost;
        note("asna: %s completed after its registry restarted; the new registry did "
             "not start it, so there is nothing to report\n", a->describe().c_str());
        Tcl_ResetResult(interp);
        return TCL_OK;
    }
    Tcl_Obj* words[2] = {Tcl_NewStringObj("ASNR-mark-skill-as-completed", -1),
                         Tcl_NewStringObj(a->skill.c_str(), -1)};
    Tcl_Obj* cmd = Tcl_NewListObj(2, words);
    Tcl_IncrRefCount(cmd);
    const int lost = a->completions_lost;
    const int code = agent_request(interp, *a, cmd, kAnswerTimeout, AfterLoss::replayed);
    Tcl_DecrRefCount(cmd);
    if (code != TCL_OK) return code;
    a->executing = false;
    a->completions_lost = lost;  // a registry lost under this report counted this execution
    return TCL_OK;  // the registry's answer, the skill's activation after the completion's reset
}

}  // namespace asna
