// register_agent_commands: the ASNA- commands, the default daemon address, how long to
// reconnect, and the shared secret.
#include <cstdlib>
#include <string>

#include "appcom/endpoint.hpp"
#include "asna/agents.hpp"
#include "client_secret.hpp"
#include "commands.hpp"
#include "manager.hpp"

namespace asna {
namespace {

struct Entry {
    const char* name;
    Tcl_ObjCmdProc* proc;
};

constexpr Entry kCommands[] = {
    {"ASNA-become-goal", become_goal_cmd},
    {"ASNA-become-sensor", become_sensor_cmd},
    {"ASNA-become-skill", become_skill_cmd},
    {"ASNA-become-unregistered-agent", become_unregistered_cmd},
    {"ASNA-send", send_cmd},
    {"ASNA-set-sensor", set_sensor_cmd},
    {"ASNA-skill-completed", skill_completed_cmd},
    {"ASNA-disable", disable_cmd},
    {"ASNA-enable", enable_cmd},
    {"ASNA-kill", kill_cmd},
    {"ASNA-agents", agents_cmd},
    {"ASNA-history", history_cmd},
    {"ASNA-interp", interp_cmd},
};

constexpr const char* kDefaultHost = "127.0.0.1";
constexpr int kDefaultPort = 9500;

// ::asna::daemon_host / ::asna::daemon_port, from ASN_DAEMON=host:port.
int set_daemon_address(Tcl_Interp* interp) {
    std::string host = kDefaultHost;
    int port = kDefaultPort;
    const char* env = std::getenv("ASN_DAEMON");
    if (env != nullptr && *env != 0) {
        appcom::Endpoint e;
        std::string err;
        if (!appcom::parse_endpoint(env, e, err) || e.port == 0) {
            const std::string m = std::string("ASN_DAEMON=") + env + " is not a daemon address (" +
                                  (err.empty() ? "port 0" : err) + "): expected host:port, the port from 1 to 65535";
            Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
            return TCL_ERROR;
        }
        host = e.host;
        port = e.port;
    }
    Tcl_Eval(interp, "namespace eval ::asna {}");
    Tcl_SetVar2Ex(interp, "::asna::daemon_host", nullptr, Tcl_NewStringObj(host.c_str(), -1), 0);
    Tcl_SetVar2Ex(interp, "::asna::daemon_port", nullptr, Tcl_NewIntObj(port), 0);
    Tcl_SetVar2Ex(interp, "::asna::reconnect_seconds", nullptr, Tcl_NewDoubleObj(kDefaultReconnectSeconds), 0);
    return TCL_OK;
}

}  // namespace

int register_agent_commands(Tcl_Interp* interp) {
    if (set_daemon_address(interp) != TCL_OK || load_client_secret(interp) != TCL_OK) return TCL_ERROR;
    Manager* m = Manager::of(interp);
    if (m == nullptr) m = new Manager(interp);
    for (const Entry& e : kCommands) Tcl_CreateObjCommand(interp, e.name, e.proc, m, nullptr);
    return TCL_OK;
}

}  // namespace asna
