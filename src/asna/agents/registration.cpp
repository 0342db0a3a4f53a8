#include "registration.hpp"

#include <tcl.h>

namespace asna {
namespace {

std::string as_list(std::initializer_list<std::string> words) {
    Tcl_Obj* l = Tcl_NewListObj(0, nullptr);
    Tcl_IncrRefCount(l);
    for (const std::string& w : words) Tcl_ListObjAppendElement(nullptr, l, Tcl_NewStringObj(w.c_str(), -1));
    std::string out = Tcl_GetString(l);
    Tcl_DecrRefCount(l);
    return out;
}

}  // namespace

std::string registration_command(const Agent& a) {
    switch (a.role) {
        case Role::sensor: return as_list({"ASNR-register-sensor", a.proposition, a.value});
        case Role::goal: return as_list({"ASNR-register-goal", a.proposition, a.value});
        case Role::skill: {
            std::string c = as_list({"ASNR-register-skill", a.skill, a.lists[0], a.lists[1], a.lists[2]});
            if (a.max_invocations > 0) c += " -max-invocations " + std::to_string(a.max_invocations);
            return c;
        }
        case Role::unregistered: break;
    }
    return "ASNR-register-unregistered-agent";
}

std::vector<std::string> follow_up_commands(const Agent& a) {
    std::vector<std::string> out;
    if (a.ticks) out.push_back("ASNR-subscribe-ticks");
    if (a.role == Role::goal && a.withdrawn) out.push_back("ASNR-withdraw-goal");
    return out;
}

}  // namespace asna
