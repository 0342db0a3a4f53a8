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

// "a b c" for the words w[from..to), as a Tcl list.
std::string words(Tcl_Obj* const w[], int from, int to) {
    Tcl_Obj* l = Tcl_NewListObj(to - from, w + from);
    Tcl_IncrRefCount(l);
    std::string out = Tcl_GetString(l);
    Tcl_DecrRefCount(l);
    return out;
}

// A registry setting: what a later one replaces (its key; empty for a command that sets
// nothing), and whether it only undoes one (an agent enabled, spreading stopped: what a new
// registry does anyway).
struct Setting {
    std::string key;
    bool undo = false;
};

Setting setting_of(const std::string& what, Tcl_Obj* const w[], int n) {
    const bool undo = what == "ASNR-stop-spreading" || what == "ASNR-enable";
    if (what == "ASNR-set" && n == 3) return {"set " + words(w, 1, 2), undo};
    if ((what == "ASNR-start-spreading" && n <= 2) || (what == "ASNR-stop-spreading" && n == 1))
        return {"spreading", undo};
    if ((what == "ASNR-disable" || what == "ASNR-enable") && n == 2) return {"disabled " + words(w, 1, 2), undo};
    if (what == "ASNR-set-weight" && n == 4) return {"weight " + words(w, 1, 3), undo};
    if (what == "ASNR-add-follower" && (n == 3 || n == 4)) return {"follower " + words(w, 1, 3), undo};
    return {};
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
    } else if (const Setting s = setting_of(what, w, n); !s.key.empty()) {
        // As it was written: the registry evaluates it again as it did the first time.
        m.remember_setting(from, s.key, s.undo ? std::string() : std::string(Tcl_GetString(command)));
    }
}

}  // namespace asna
