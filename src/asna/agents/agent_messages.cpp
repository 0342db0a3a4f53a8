// What a registry may tell an agent. The message is parsed as a list and dispatched on its
// first word among the fixed set; nothing a registry sends is ever evaluated as Tcl, so a
// hostile registry cannot make asna run code of its choosing.
#include <cstdio>
#include <string>

#include "agent_interp.hpp"
#include "appcom/frame.hpp"
#include "manager.hpp"
#include "note.hpp"

namespace asna {
namespace {

void answer(Link& link, const appcom::Frame& request, const std::string& text, bool error) {
    if (!request.has(appcom::kReplyExpected)) return;
    std::string why;
    link.post(appcom::make_reply(request, text, error), why);  // a lost link reports itself
}

void refuse(Link& link, const appcom::Frame& f, const std::string& why) {
    note("asna: refused a message from %s: %s\n", link.peer().c_str(), why.c_str());
    answer(link, f, "asna: " + why, true);
}

bool parse_step(Tcl_Obj* word, long& step) {
    return Tcl_GetLongFromObj(nullptr, word, &step) == TCL_OK && step >= 0;
}

void execute(Agent& a, Link& link, const appcom::Frame& f, long step) {
    if (a.role != Role::skill) return refuse(link, f, a.handle + " is not a skill: ASNA-execute");
    std::string error;
    // Set first: the body may report completion before it returns.
    a.executing = true;
    if (!a.body.empty() && run_agent_script(a, "-body", a.body, step, error) != TCL_OK) {
        a.executing = false;
        // ASNA-kill [self] in the body took its interpreter: the body ended there, as asked.
        if (!a.gone.empty()) return;
        note("asna: %s: body failed at step %ld: %s\n", a.describe().c_str(), step,
             error.c_str());
        return answer(link, f, "body of " + a.skill + " failed: " + error, true);
    }
    answer(link, f, "ok", false);
}

void tick(Agent& a, Link& link, const appcom::Frame& f, long step) {
    std::string error;
    if (!a.on_tick.empty() && run_agent_script(a, "-on-tick", a.on_tick, step, error) != TCL_OK) {
        if (!a.gone.empty()) return;  // the script killed its agent
        note("asna: %s: tick script failed at step %ld: %s\n", a.describe().c_str(),
             step, error.c_str());
        return answer(link, f, "tick script failed: " + error, true);
    }
    answer(link, f, "ok", false);
}

}  // namespace

void send_unawaited(Link& link, std::uint32_t tag, const std::string& command) {
    appcom::Frame f;
    f.source = tag;
    f.payload = command;
    std::string why;
    link.request_async(f, [](const appcom::Frame*, const std::string&) {}, why);  // a lost link reports itself
}

void handle_agent_message(Manager& m, Agent* a, Link& link, const appcom::Frame& f) {
    if (a == nullptr) {
        // Killed here, or registered by a request asna gave up waiting for: the registry is
        // told the agent is gone (its ASNA-amputated answer needs nothing more). A message it
        // sent an agent before it read that agent's ASNR-unregister is dropped: the registry
        // forgets what it waits for from the agent as it lets it go, and a second
        // ASNR-unregister, from a tag it no longer knows, was refused and logged as an error.
        if (f.payload.rfind("ASNA-amputated", 0) == 0 || m.let_go(&link, f.destination)) return;
        refuse(link, f, "no agent with tag " + std::to_string(f.destination) + " for \"" +
                            f.payload.substr(0, 80) + "\"");
        return send_unawaited(link, f.destination, "ASNR-unregister");
    }
    Tcl_Obj* msg = Tcl_NewStringObj(f.payload.c_str(), static_cast<int>(f.payload.size()));
    Tcl_IncrRefCount(msg);
    Tcl_Obj** w = nullptr;
    int n = 0;
    if (Tcl_ListObjGetElements(nullptr, msg, &n, &w) != TCL_OK || n == 0) {
        Tcl_DecrRefCount(msg);
        return refuse(link, f, "malformed message for " + a->handle + ": \"" + f.payload.substr(0, 80) + "\"");
    }
    const std::string what = Tcl_GetString(w[0]);
    long step = 0;
    std::string bad;
    if (what == "ASNA-amputated") {
        // Not answered: the registry forgets the tag.
        const std::string reason = n > 1 ? Tcl_GetString(w[1]) : "no reason given";
        note("asna: %s amputated: %s\n", a->describe().c_str(), reason.c_str());
        a->let_go = true;
        m.retire(*a, "amputated by registry " + a->registry + ": " + reason);
    } else if (a->leaving) {
        // Its ASNR-unregister is on its way (ASNA-send): a body run now would report to a
        // registry that has let the skill go.
    } else if (a->disabled) {
        // A disabled agent ignores the registry, as a broken one would.
        ++a->ignored;
    } else if (what == "ASNA-ping") {
        if (n != 1) bad = "ASNA-ping takes no arguments";
        else answer(link, f, "pong", false);
    } else if (what == "ASNA-execute") {
        if (n != 2 || !parse_step(w[1], step)) bad = "should be \"ASNA-execute step\"";
        else execute(*a, link, f, step);
    } else if (what == "ASNA-tick") {
        if (n != 2 || !parse_step(w[1], step)) bad = "should be \"ASNA-tick step\"";
        else tick(*a, link, f, step);
    } else {
        bad = "unknown message \"" + what.substr(0, 60) + "\" for " + a->handle;
    }
    Tcl_DecrRefCount(msg);
    if (!bad.empty()) refuse(link, f, bad);
}

}  // namespace asna
