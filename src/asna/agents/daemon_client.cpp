// ASND-registry-info over a short-lived connection: registries move (asnd respawns a dead one),
// so each new registry connection asks afresh.
#include <chrono>
#include <string>

#include "appcom/endpoint.hpp"
#include "appcom/frame.hpp"
#include "client_secret.hpp"
#include "daemon_client.hpp"
#include "link.hpp"

namespace asna {
namespace {

constexpr std::chrono::milliseconds kConnectTimeout{3000};
// asnd may have to spawn the registry and wait for its call-back.
constexpr std::chrono::milliseconds kLocateTimeout{15000};

std::shared_ptr<Link> open_daemon(Tcl_Interp* interp, const std::string& host, std::uint16_t port) {
    const std::string where = appcom::format_endpoint(host, port);
    std::string why;
    bool refused = false;
    auto link = Link::open(host, port, client_secret(), kConnectTimeout, why, &refused);
    if (link) return link;
    if (refused && is_local_address(host)) {
        std::string start_why;
        if (!start_daemon(host, port, start_why)) {
            const std::string m = "no daemon at " + where + " (" + why + "), and " + start_why;
            Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
            return nullptr;
        }
        link = Link::open(host, port, client_secret(), kConnectTimeout, why);
        if (link) return link;
    }
    const std::string m = "cannot reach the daemon at " + where + ": " + why;
    Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "DAEMON", nullptr);
    return nullptr;
}

}  // namespace

int locate_registry(Tcl_Interp* interp, const std::string& host, std::uint16_t port,
                    const std::string& name, std::string& registry_host,
                    std::uint16_t& registry_port) {
    auto link = open_daemon(interp, host, port);
    if (!link) return TCL_ERROR;
    const std::string where = appcom::format_endpoint(host, port);

    Tcl_Obj* cmd = Tcl_NewListObj(0, nullptr);
    Tcl_IncrRefCount(cmd);
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj("ASND-registry-info", -1));
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj(name.c_str(), -1));
    appcom::Frame f;
    f.payload = Tcl_GetString(cmd);
    Tcl_DecrRefCount(cmd);
    appcom::Frame reply;
    const int code = link->request(interp, f, reply, kLocateTimeout,
                                   "the daemon at " + where + " to locate registry " + name);
    link->close("done");
    if (code != TCL_OK) return code;
    if (reply.has(appcom::kError)) {
        const std::string m = "daemon at " + where + " cannot provide registry " + name + ": " +
                              reply.payload;
        Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
        Tcl_SetErrorCode(interp, "ASNA", "DAEMON", nullptr);
        return TCL_ERROR;
    }
    // The answer is "HOST PORT".
    Tcl_Obj* answer = Tcl_NewStringObj(reply.payload.c_str(), -1);
    Tcl_IncrRefCount(answer);
    Tcl_Obj** words = nullptr;
    int n = 0;
    int p = 0;
    const bool ok = Tcl_ListObjGetElements(nullptr, answer, &n, &words) == TCL_OK && n == 2 &&
                    Tcl_GetIntFromObj(nullptr, words[1], &p) == TCL_OK && p > 0 && p < 65536;
    if (ok) {
        registry_host = Tcl_GetString(words[0]);
        registry_port = static_cast<std::uint16_t>(p);
    }
    Tcl_DecrRefCount(answer);
    if (!ok) {
        const std::string m = "daemon at " + where + " gave a malformed address for registry " +
                              name + ": \"" + reply.payload + "\"";
        Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
        return TCL_ERROR;
    }
    return TCL_OK;
}

}  // namespace asna
