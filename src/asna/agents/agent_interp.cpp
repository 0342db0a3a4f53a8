#include "agent_interp.hpp"

#include <string>

#include "asna/interrupt.hpp"
#include "note.hpp"

namespace asna {
namespace {

// Every ASNA- command; an agent's scripts reach them under the same names.
constexpr const char* kAliased[] = {
    "ASNA-become-goal", "ASNA-become-sensor", "ASNA-become-skill",
    "ASNA-become-unregistered-agent", "ASNA-send", "ASNA-set-sensor", "ASNA-skill-completed",
    "ASNA-disable", "ASNA-enable", "ASNA-kill", "ASNA-agents", "ASNA-history", "ASNA-interp",
};

int self_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 1) {
        Tcl_WrongNumArgs(interp, 1, objv, nullptr);
        return TCL_ERROR;
    }
    Tcl_SetObjResult(interp, static_cast<Tcl_Obj*>(data));
    return TCL_OK;
}

void drop_obj(ClientData data) { Tcl_DecrRefCount(static_cast<Tcl_Obj*>(data)); }

// The interpreter's background error handler (interp bgerror): an error in a timer or a
// fileevent script of the agent's is printed naming the agent, as a failed body is.
int background_error_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc != 3) {
        Tcl_WrongNumArgs(interp, 1, objv, "message options");
        return TCL_ERROR;
    }
    Tcl_Obj* key = Tcl_NewStringObj("-errorinfo", -1);
    Tcl_IncrRefCount(key);
    Tcl_Obj* info = nullptr;
    if (Tcl_DictObjGet(nullptr, objv[2], key, &info) != TCL_OK) info = nullptr;
    Tcl_DecrRefCount(key);
    note("asna: %s: background error: %s\n", Tcl_GetString(static_cast<Tcl_Obj*>(data)),
         Tcl_GetString(info != nullptr ? info : objv[1]));
    return TCL_OK;
}

}  // namespace

Tcl_Interp* agent_interp(Agent& a, std::string& why) {
    if (!a.gone.empty()) {
        why = "the agent is gone";
        return nullptr;
    }
    if (a.interp != nullptr && Tcl_InterpDeleted(a.interp)) {
        // A script deleted it (interp delete [ASNA-interp agent3]): the agent gets a new one.
        Tcl_Release(a.interp);
        a.interp = nullptr;
    }
    if (a.interp != nullptr) return a.interp;
    Tcl_Interp* main = a.owner;
    Tcl_Interp* child = Tcl_CreateSlave(main, a.handle.c_str(), 0);
    if (child == nullptr) {
        why = std::string("cannot create its interpreter: ") + Tcl_GetStringResult(main);
        return nullptr;
    }
    Tcl_Preserve(child);
    a.interp = child;  // released with the agent, whatever happens below
    bool ok = true;
    for (const char* name : kAliased)
        ok = ok && Tcl_CreateAlias(child, name, main, name, 0, nullptr) == TCL_OK;
    const char* level[] = {"#0"};
    ok = ok && Tcl_CreateAlias(child, "::asna::main", main, "uplevel", 1, level) == TCL_OK;
    // A proc in front of the alias, so a call without a script names main's own arguments.
    ok = ok && Tcl_Eval(child, "proc main {script args} {tailcall ::asna::main $script {*}$args}") == TCL_OK;
    if (!ok) {
        why = std::string("cannot set up its interpreter: ") + Tcl_GetStringResult(child);
        return nullptr;
    }
    Tcl_Obj* handle = Tcl_NewStringObj(a.handle.c_str(), -1);
    Tcl_IncrRefCount(handle);
    Tcl_CreateObjCommand(child, "self", self_cmd, handle, drop_obj);
    Tcl_Obj* described = Tcl_NewStringObj(a.describe().c_str(), -1);
    Tcl_IncrRefCount(described);
    Tcl_CreateObjCommand(child, "::asna::background_error", background_error_cmd, described, drop_obj);
    if (Tcl_Eval(child, "interp bgerror {} ::asna::background_error") != TCL_OK) {
        why = std::string("cannot set up its interpreter: ") + Tcl_GetStringResult(child);
        return nullptr;
    }
    return child;
}

int run_agent_script(Agent& a, const char* what, const std::string& script, long step,
                     std::string& error) {
    Tcl_Interp* interp = agent_interp(a, error);
    if (interp == nullptr) return TCL_ERROR;
    AgentPin pin(a);
    Tcl_Preserve(interp);
    if (step >= 0) Tcl_SetVar2Ex(interp, "step", nullptr, Tcl_NewLongObj(step), TCL_GLOBAL_ONLY);
    Tcl_Obj* code = Tcl_NewStringObj(script.c_str(), -1);
    Tcl_IncrRefCount(code);
    int rc;
    {
        const RunningScript running(interp);  // Ctrl-C reaches it in a vwait too
        rc = Tcl_EvalObjEx(interp, code, TCL_EVAL_GLOBAL);
    }
    Tcl_DecrRefCount(code);
    if (rc != TCL_OK && rc != TCL_RETURN) {
        // Which line of the script, as Tcl says for a proc's body or a sourced file: the
        // script was given as a word, so nothing else in the trace names the line.
        const std::string where = "\n    (\"" + std::string(what) + "\" script of " + a.handle +
                                  " line " + std::to_string(Tcl_GetErrorLine(interp)) + ")";
        if (!Tcl_InterpDeleted(interp)) Tcl_AddErrorInfo(interp, where.c_str());
        const char* info = Tcl_GetVar(interp, "errorInfo", TCL_GLOBAL_ONLY);
        error = info != nullptr ? info : Tcl_GetStringResult(interp);
        Tcl_Release(interp);
        return TCL_ERROR;
    }
    Tcl_Release(interp);
    return TCL_OK;
}

}  // namespace asna
