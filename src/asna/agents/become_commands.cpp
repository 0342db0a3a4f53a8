// ASNA-become-*: find the registry through the daemon, register a new agent on the shared
// connection under a fresh tag, give it its interpreter, and return its handle.
#include <charconv>
#include <chrono>
#include <functional>
#include <string>

#include "agent_interp.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "manager.hpp"
#include "pv_lists.hpp"
#include "registration.hpp"

namespace asna {
namespace {

struct Options {
    std::string init;
    std::string body;
    std::string on_tick;
    int max_invocations = -1;  // the registry's default
};

// Options start at objv[first]; allowed lists what this command takes, e.g. "-init -body".
int parse_options(Tcl_Interp* interp, int first, int objc, Tcl_Obj* const objv[],
                  const std::string& allowed, Options& o) {
    for (int i = first; i < objc; i += 2) {
        const std::string opt = Tcl_GetString(objv[i]);
        const bool known = opt.size() > 1 && opt[0] == '-' &&
                           (" " + allowed + " ").find(" " + opt + " ") != std::string::npos;
        if (!known) return fail(interp, "bad option \"" + opt + "\": must be one of " + allowed);
        if (i + 1 >= objc) return fail(interp, "option \"" + opt + "\" needs a value");
        Tcl_Obj* v = objv[i + 1];
        if (opt == "-init") o.init = Tcl_GetString(v);
        if (opt == "-body") o.body = Tcl_GetString(v);
        if (opt == "-on-tick") o.on_tick = Tcl_GetString(v);
        if (opt == "-max-invocations") {
            // Decimal, as the registry reads it: to Tcl 010 is 8 and 08 no number at all.
            const std::string text = Tcl_GetString(v);
            const char* b = text.c_str() + (text.rfind('+', 0) == 0 ? 1 : 0);
            const char* e = text.c_str() + text.size();
            auto r = std::from_chars(b, e, o.max_invocations);
            if (text.empty() || r.ec != std::errc() || r.ptr != e || o.max_invocations < 1) {
                return fail(interp, std::string("bad -max-invocations \"") + Tcl_GetString(v) +
                                        "\": expected a whole number from 1 to 2147483647");
            }
        }
    }
    return TCL_OK;
}

// What the command says the agent is: role, proposition and value, or skill and lists.
using Describe = std::function<void(Agent&)>;

// The common part: connect and register (the interpreter comes when first needed). The registration is sent as
// registration_command() builds it, so a restarted registry is sent the same.
int become(Manager& m, Tcl_Interp* interp, Tcl_Obj* const objv[], Role role,
           const Describe& describe, const Options& o, Agent** out) {
    std::string host;
    std::uint16_t port = 0;
    const std::string registry = Tcl_GetString(objv[3]);
    int code = parse_daemon_address(interp, objv[1], objv[2], host, port);
    if (code == TCL_OK && registry.empty()) code = fail(interp, "empty registry name");
    std::shared_ptr<Link> link;
    if (code == TCL_OK) {
        link = m.registry_link(host, port, registry);
        if (!link) code = TCL_ERROR;
    }
    if (code != TCL_OK) return code;
    Agent& a = m.add(role, registry, link);
    a.body = o.body;
    a.on_tick = o.on_tick;
    describe(a);
    Tcl_Obj* registration = Tcl_NewStringObj(registration_command(a).c_str(), -1);
    Tcl_IncrRefCount(registration);
    // Lost in flight, the registration is sent again with the agent's others.
    code = agent_request(interp, a, registration, kAnswerTimeout, AfterLoss::replayed);
    Tcl_DecrRefCount(registration);
    if (code != TCL_OK) {
        const std::string why = Tcl_GetStringResult(interp);
        m.discard(a);
        return fail(interp, "cannot register " + std::string(role_name(role)) + " agent: " + why,
                    "REGISTRY");
    }
    *out = &a;
    return TCL_OK;
}

// After registration: tick subscription and the -init script.
int finish(Tcl_Interp* interp, Manager& m, Agent& a, const Options& o) {
    if (!a.on_tick.empty()) {
        Tcl_Obj* sub = Tcl_NewStringObj("ASNR-subscribe-ticks", -1);
        Tcl_IncrRefCount(sub);
        const int code = agent_request(interp, a, sub, kAnswerTimeout, AfterLoss::replayed);
        Tcl_DecrRefCount(sub);
        if (code != TCL_OK) {
            const std::string why = Tcl_GetStringResult(interp);
            m.kill(a, "its tick subscription failed");
            return fail(interp, "cannot subscribe " + a.handle + " to ticks, so it was unregistered: " + why,
                        "REGISTRY");
        }
        a.ticks = true;
    }
    std::string error;
    if (!o.init.empty() && run_agent_script(a, "-init", o.init, -1, error) != TCL_OK) {
        // Nothing half-made stays behind: the same command, mended, can be run again.
        m.kill(a, "its -init script failed");
        return fail(interp, a.handle + "'s -init script failed, so it was unregistered: " + error, "INIT");
    }
    Tcl_SetObjResult(interp, Tcl_NewStringObj(a.handle.c_str(), -1));
    return TCL_OK;
}

int become_pv(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], Role role) {
    if (objc < 6 || objc % 2 != 0) {
        Tcl_WrongNumArgs(interp, 1, objv, "host port registry proposition value ?-init script?");
        return TCL_ERROR;
    }
    Options o;
    if (parse_options(interp, 6, objc, objv, "-init", o) != TCL_OK) return TCL_ERROR;
    Agent* a = nullptr;
    const Describe describe = [objv](Agent& ag) {
        ag.proposition = Tcl_GetString(objv[4]);
        ag.value = Tcl_GetString(objv[5]);
    };
    if (become(*static_cast<Manager*>(data), interp, objv, role, describe, o, &a) != TCL_OK) {
        return TCL_ERROR;
    }
    return finish(interp, *static_cast<Manager*>(data), *a, o);
}

}  // namespace

int become_sensor_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    return become_pv(data, interp, objc, objv, Role::sensor);
}

int become_goal_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    return become_pv(data, interp, objc, objv, Role::goal);
}

int become_skill_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc < 7) {
        Tcl_WrongNumArgs(interp, 1, objv,
                         "host port registry name condition-list add-list ?delete-list? "
                         "?-body script? ?-max-invocations n? ?-init script?");
        return TCL_ERROR;
    }
    // The delete list is optional: the options begin at the first word after the add list that
    // looks like one (a dash and no space; a list of one bare pair "-p v" has a space).
    int first_option = 7;
    if (first_option < objc) {
        const std::string w = Tcl_GetString(objv[7]);
        if (w.empty() || w[0] != '-' || w.find_first_of(" \t\n") != std::string::npos) first_option = 8;
    }
    if (first_option < objc && Tcl_GetString(objv[first_option])[0] != '-') {
        return fail(interp, std::string("unexpected \"") + Tcl_GetString(objv[first_option]) +
                                "\" after the condition, add and delete lists: options are -body, -max-invocations, -init");
    }
    Options o;
    if (parse_options(interp, first_option, objc, objv, "-body -max-invocations -init", o) != TCL_OK) {
        return TCL_ERROR;
    }
    std::string lists[3];
    const char* names[3] = {"condition list", "add list", "delete list"};
    for (int i = 0; i < 3 && 5 + i < first_option; ++i) {
        Tcl_Obj* l = normalize_pv_list(interp, objv[5 + i], names[i]);
        if (l == nullptr) return TCL_ERROR;
        Tcl_IncrRefCount(l);
        lists[i] = Tcl_GetString(l);
        Tcl_DecrRefCount(l);
    }
    Agent* a = nullptr;
    const Describe describe = [&](Agent& ag) {
        ag.skill = Tcl_GetString(objv[4]);
        for (int i = 0; i < 3; ++i) ag.lists[i] = lists[i];
        ag.max_invocations = o.max_invocations;
    };
    if (become(*static_cast<Manager*>(data), interp, objv, Role::skill, describe, o, &a) != TCL_OK) {
        return TCL_ERROR;
    }
    return finish(interp, *static_cast<Manager*>(data), *a, o);
}

int become_unregistered_cmd(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
    if (objc < 4 || objc % 2 != 0) {
        Tcl_WrongNumArgs(interp, 1, objv, "host port registry ?-on-tick script? ?-init script?");
        return TCL_ERROR;
    }
    Options o;
    if (parse_options(interp, 4, objc, objv, "-on-tick -init", o) != TCL_OK) return TCL_ERROR;
    Agent* a = nullptr;
    if (become(*static_cast<Manager*>(data), interp, objv, Role::unregistered, [](Agent&) {}, o, &a) != TCL_OK) {
        return TCL_ERROR;
    }
    return finish(interp, *static_cast<Manager*>(data), *a, o);
}

}  // namespace asna
