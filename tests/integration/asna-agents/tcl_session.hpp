#pragma once
// A Tcl interpreter with asna's agent commands, as asna's main interpreter has them.
#include <cstdlib>
#include <string>

#include <tcl.h>

#include "asna/agents.hpp"
#include "support/env_var.hpp"

using asn::test::EnvVar;

struct TclSession {
    Tcl_Interp* interp;

    TclSession() {
        // asnd is found beside the running executable, as beside asna.
        static const bool found = [] {
            Tcl_FindExecutable(ASN_BIN_DIR "/asna-agents");
            return true;
        }();
        (void)found;
        interp = Tcl_CreateInterp();
        if (asna::register_agent_commands(interp) != TCL_OK) {
            throw std::runtime_error(Tcl_GetStringResult(interp));
        }
    }
    ~TclSession() { Tcl_DeleteInterp(interp); }
    TclSession(const TclSession&) = delete;
    TclSession& operator=(const TclSession&) = delete;

    int run(const std::string& script) { return Tcl_EvalEx(interp, script.c_str(), -1, TCL_EVAL_GLOBAL); }
    std::string result() const { return Tcl_GetStringResult(interp); }

    // The result of a script that must succeed; throws with the error otherwise.
    std::string eval(const std::string& script) {
        if (run(script) != TCL_OK) throw std::runtime_error(script + ": " + result());
        return result();
    }
    // Serves events until the Tcl expression holds (at most about a minute, so a failure ends).
    void wait_for(const std::string& condition) {
        eval("for {set i 0} {![expr {" + condition + "}] && $i < 6000} {incr i} "
             "{after 10 {set ::asna_test_tick 1}; vwait ::asna_test_tick}");
    }
    // The message of a script that must fail.
    std::string error(const std::string& script) {
        if (run(script) == TCL_OK) return "(no error; result: " + result() + ")";
        return result();
    }
};
