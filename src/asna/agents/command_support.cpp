#include "command_support.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

#include "appcom/frame.hpp"
#include "asna/wait.hpp"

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
    // Decimal, as ASN_DAEMON and asnd --listen read it: to Tcl 010 is port 8, 0x10 port 16.
    const std::string text = Tcl_GetString(port);
    int n = 0;
    auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || r.ec != std::errc() ||
        r.ptr != text.data() + text.size() || n < 1 || n > 65535) {
        return fail(interp, std::string("bad daemon port \"") + Tcl_GetString(port) +
                                "\": expected an integer from 1 to 65535");
    }
    p = static_cast<std::uint16_t>(n);
    return TCL_OK;
}

int gone_error(Tcl_Interp* interp, const Agent& a) {
    const std::string m = "agent " + a.handle + " is gone: " + a.gone;
    Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "GONE", a.handle.c_str(), nullptr);
    return TCL_ERROR;
}

int await_agent(Tcl_Interp* interp, Agent& a) {
    AgentPin pin(a);
    if (a.reconnecting && a.gone.empty()) {
        using namespace std::chrono;
        const auto left = duration_cast<milliseconds>(a.back_by - steady_clock::now());
        const int code = wait_until(interp, [&a] { return !a.reconnecting || !a.gone.empty(); },
                                    std::max(left, milliseconds(0)),
                                    "registry " + a.registry + " to come back for " + a.handle);
        if (code != TCL_OK) return code;
    }
    return a.gone.empty() ? TCL_OK : gone_error(interp, a);
}

int agent_request(Tcl_Interp* interp, Agent& a, Tcl_Obj* command,
                  std::optional<std::chrono::milliseconds> timeout, AfterLoss after) {
    AgentPin pin(a);
    appcom::Frame reply;
    for (bool again = false;; again = true) {
        if (await_agent(interp, a) != TCL_OK) return TCL_ERROR;
        if (again && after == AfterLoss::replayed) {
            Tcl_ResetResult(interp);
            return TCL_OK;
        }
        appcom::Frame f;
        f.source = a.tag;
        f.payload = Tcl_GetString(command);
        auto link = a.link;  // the agent may be retired, or moved to a new link, while we wait
        const std::string what = "registry " + a.registry + " to answer " + a.handle;
        // An agent killed or amputated meanwhile gets no answer: its wait ends with it.
        const auto gone = [&a] { return !a.gone.empty(); };
        if (link->request(interp, f, reply, timeout, what, gone) == TCL_OK) break;
        // Killed, amputated or unregistered meanwhile, even as the last agent of its connection,
        // which closed with it: said as using a gone agent is.
        if (gone() && !a.gone_with_connection) return gone_error(interp, a);
        // The connection broke under the request, and asna is reaching the registry again.
        const bool lost = link->closed() && a.reconnecting && a.gone.empty();
        if (!lost) return TCL_ERROR;
        if (after == AfterLoss::fail || again) {
            const std::string m = std::string(Tcl_GetStringResult(interp)) + "; asna is reconnecting to registry " +
                                  a.registry + " (the command was not sent again)";
            return fail(interp, m, "CONNECTION");
        }
    }
    if (reply.has(appcom::kError)) {
        return fail(interp, "registry " + a.registry + ": " + reply.payload, "REGISTRY");
    }
    Tcl_SetObjResult(interp, Tcl_NewStringObj(reply.payload.c_str(), -1));
    return TCL_OK;
}

int require_role(Tcl_Interp* interp, const Agent& a, Role r, const char* command) {
    if (a.role == r) return TCL_OK;
    auto a_or_an = [](const char* word) { return std::string(word[0] == 'u' ? "an " : "a ") + word; };
    return fail(interp, std::string(command) + ": " + a.handle + " is " + a_or_an(role_name(a.role)) +
                            " agent, not " + a_or_an(role_name(r)) + " agent");
}

}  // namespace asna
