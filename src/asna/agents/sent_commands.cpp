#include "sent_commands.hpp"

#include <string>

namespace asna {
namespace {

// A {proposition value} pair, or nothing.
bool pair_of(Tcl_Obj* pair, std::string& p, std::string& v) {
    Tcl_Obj** w = nullptr;
    int n = 0;
    if (Tcl_ListObjGetElements(nullptr, pair, &n, &w) != TCL_OK || n != 2) return false;
    p = Tcl_GetString(w[0]);
    v = Tcl_GetString(w[1]);
    return true;
}

void set_sensor(Manager& m, const Agent& from, const std::string& p, const std::string& v) {
    for (Agent* s : m.on_link(from.link.get())) {
        if (s->role == Role::sensor && s->proposition == p) s->value = v;
    }
}

}  // namespace

void note_sent(Manager& m, Agent& from, Tcl_Obj* command) {
    Tcl_Obj** w = nullptr;
    int n = 0;
    if (Tcl_ListObjGetElements(nullptr, command, &n, &w) != TCL_OK || n == 0) return;
    const std::string what = Tcl_GetString(w[0]);
    std::string p;
    std::string v;
    if (what == "ASNR-update-sensor-value" && n == 3) {
        set_sensor(m, from, Tcl_GetString(w[1]), Tcl_GetString(w[2]));
    } else if ((what == "ASNR-update-sensor-value" && n == 2) || what == "ASNR-update-sensors-values") {
        for (int i = 1; i < n; ++i) {
            if (pair_of(w[i], p, v)) set_sensor(m, from, p, v);
        }
    } else if (what == "ASNR-update-goal-value" && n == 2 && from.role == Role::goal) {
        from.value = Tcl_GetString(w[1]);
        from.withdrawn = false;
    } else if (what == "ASNR-withdraw-goal" && n == 1 && from.role == Role::goal) {
        from.withdrawn = true;
    } else if (what == "ASNR-subscribe-ticks" && n == 1) {
        from.ticks = true;
    } else if (what == "ASNR-unsubscribe-ticks" && n == 1) {
        from.ticks = false;
    }
}

}  // namespace asna
