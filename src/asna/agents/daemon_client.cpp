// ASND-registry-info over a short-lived connection: registries move (asnd respawns a dead one),
// so each new registry connection asks afresh.
#include <chrono>
#include <string>

#include <unistd.h>

#include "appcom/endpoint.hpp"
#include "client_secret.hpp"
#include "daemon_client.hpp"

namespace asna {
namespace {

constexpr std::chrono::milliseconds kConnectTimeout{3000};

int fail_with(Tcl_Interp* interp, const std::string& m) {
    Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "DAEMON", nullptr);
    return TCL_ERROR;
}

}  // namespace

std::shared_ptr<Link> open_daemon(const std::string& host, std::uint16_t port, std::string& why) {
    const std::string where = appcom::format_endpoint(host, port);
    bool refused = false;
    auto link = Link::open(host, port, client_secret(), kConnectTimeout, why, &refused);
    if (link) return link;
    if (refused && is_local_address(host)) {
        std::string start_why;
        if (!start_daemon(host, port, start_why)) {
            // Another asna started at the same moment may have won the port: use its daemon.
            for (int i = 0; i < 40 && start_why.find("already in use") != std::string::npos; ++i) {
                std::string again;
                link = Link::open(host, port, client_secret(), kConnectTimeout, again);
                if (link) return link;
                usleep(50000);
            }
            why = "no daemon at " + where + " (" + why + "), and " + start_why;
            return nullptr;
        }
        link = Link::open(host, port, client_secret(), kConnectTimeout, why);
        if (link) return link;
    }
    why = "cannot reach the daemon at " + where + ": " + why;
    return nullptr;
}

appcom::Frame registry_info_request(const std::string& name) {
    Tcl_Obj* cmd = Tcl_NewListObj(0, nullptr);
    Tcl_IncrRefCount(cmd);
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj("ASND-registry-info", -1));
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj(name.c_str(), -1));
    appcom::Frame f;
    f.payload = Tcl_GetString(cmd);
    Tcl_DecrRefCount(cmd);
    return f;
}

bool parse_registry_address(const std::string& where, const std::string& name,
                            const appcom::Frame& reply, std::string& host, std::uint16_t& port,
                            std::string& why) {
    if (reply.has(appcom::kError)) {
        why = "daemon at " + where + " cannot provide registry " + name + ": " + reply.payload;
        return false;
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
        host = Tcl_GetString(words[0]);
        port = static_cast<std::uint16_t>(p);
    }
    Tcl_DecrRefCount(answer);
    if (!ok) {
        why = "daemon at " + where + " gave a malformed address for registry " + name + ": \"" +
              reply.payload + "\"";
    }
    return ok;
}

int locate_registry(Tcl_Interp* interp, const std::string& host, std::uint16_t port,
                    const std::string& name, std::string& registry_host,
                    std::uint16_t& registry_port) {
    std::string why;
    auto link = open_daemon(host, port, why);
    if (!link) return fail_with(interp, why);
    const std::string where = appcom::format_endpoint(host, port);
    appcom::Frame reply;
    const int code = link->request(interp, registry_info_request(name), reply, kLocateTimeout,
                                   "the daemon at " + where + " to locate registry " + name);
    link->close("done");
    if (code != TCL_OK) return code;
    if (!parse_registry_address(where, name, reply, registry_host, registry_port, why)) {
        return fail_with(interp, why);
    }
    return TCL_OK;
}

}  // namespace asna
