#include "commands.hpp"

#include <charconv>
#include <string_view>

#include "asn/dispatcher/pv_list.hpp"

namespace asn::reg {

namespace {

enum : unsigned {
  N = 1u << static_cast<int>(Role::newcomer),
  D = 1u << static_cast<int>(Role::daemon),
  C = 1u << static_cast<int>(Role::control),
  G = 1u << static_cast<int>(Role::goal),
  S = 1u << static_cast<int>(Role::sensor),
  K = 1u << static_cast<int>(Role::skill),
  X = 1u << static_cast<int>(Role::script),
  Agents = C | G | S | K,
};

struct CommandDef {
  const char* name;
  Tcl_ObjCmdProc* proc;
  unsigned roles;
};

const CommandDef kCommands[] = {
    {"ASNR-register-sensor", RegisterSensorCmd, N | X},
    {"ASNR-register-goal", RegisterGoalCmd, N | X},
    {"ASNR-register-skill", RegisterSkillCmd, N | X},
    {"ASNR-register-unregistered-agent", RegisterUnregisteredCmd, N},
    {"ASNR-update-sensor-value", UpdateSensorCmd, S | C | X},
    {"ASNR-update-sensors-values", UpdateSensorsCmd, S | C | X},
    {"ASNR-update-goal-value", UpdateGoalCmd, G},
    {"ASNR-withdraw-goal", WithdrawGoalCmd, G},
    {"ASNR-mark-skill-as-completed", CompletedCmd, K | C | X},
    {"ASNR-spread-for", SpreadForCmd, C | X},
    {"ASNR-start-spreading", StartSpreadingCmd, C | X},
    {"ASNR-stop-spreading", StopSpreadingCmd, C | X},
    {"ASNR-subscribe-ticks", SubscribeTicksCmd, Agents},
    {"ASNR-unsubscribe-ticks", UnsubscribeTicksCmd, Agents},
    {"ASNR-unregister", UnregisterCmd, Agents},
    {"ASNR-set", SetCmd, C | X},
    {"ASNR-get", GetCmd, C | X},
    {"ASNR-add-follower", AddFollowerCmd, C | X},
    {"ASNR-set-weight", SetWeightCmd, C | X},
    {"ASNR-show-agent", ShowAgentCmd, C | X},
    {"ASNR-show-network", ShowNetworkCmd, C | X},
    {"ASNR-amputate", AmputateCmd, C | X},
    {"ASNR-disable", DisableCmd, C | X},
    {"ASNR-enable", EnableCmd, C | X},
    {"ASNR-list-agents", ListAgentsCmd, C | X},
    {"ASNR-info", InfoCmd, D | C},
    {"ASNR-shutdown", ShutdownCmd, D},
};

// A script's commands tell the registry where they failed, so that a failure
// in a loop's body is reported at its own line.
struct ScriptCommand {
  Tcl_ObjCmdProc* proc;
  Registry* reg;
};

int ScriptCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  const auto* c = static_cast<const ScriptCommand*>(cd);
  const int code = c->proc(c->reg, interp, objc, objv);
  if (code == TCL_ERROR) c->reg->command_failed(interp);
  return code;
}

void DeleteScriptCmd(ClientData cd) { delete static_cast<ScriptCommand*>(cd); }

// Tcl hands a command the interpreter does not have to `unknown`: in a script
// it fails as Tcl's own lookup would, named by its own line too (a misspelt
// ASNR- command in a loop's body, say).
int UnknownCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  const std::string msg = "invalid command name \"" + named(objc > 1 ? Tcl_GetString(objv[1]) : "") + "\"";
  Tcl_SetObjResult(interp, Tcl_NewStringObj(msg.c_str(), static_cast<int>(msg.size())));
  static_cast<Registry*>(cd)->command_failed(interp);
  return TCL_ERROR;
}

}  // namespace

void add_role_commands(Tcl_Interp* interp, Role role, Registry* reg) {
  unsigned bit = 1u << static_cast<int>(role);
  for (const CommandDef& c : kCommands) {
    if (!(c.roles & bit)) continue;
    if (role == Role::script)
      Tcl_CreateObjCommand(interp, c.name, ScriptCmd, new ScriptCommand{c.proc, reg}, DeleteScriptCmd);
    else
      Tcl_CreateObjCommand(interp, c.name, c.proc, reg, nullptr);
  }
  if (role == Role::script) Tcl_CreateObjCommand(interp, "unknown", UnknownCmd, reg, nullptr);
}

int cmd_error(Tcl_Interp* interp, Tcl_Obj* cmd, const std::string& why) {
  std::string msg = std::string(Tcl_GetString(cmd)) + ": " + why;
  Tcl_SetObjResult(interp, Tcl_NewStringObj(msg.c_str(), static_cast<int>(msg.size())));
  return TCL_ERROR;
}

bool whole_arg(Tcl_Obj* obj, long long least, long long most, Tcl_WideInt& out) {
  std::string_view t = Tcl_GetString(obj);
  const bool plus = !t.empty() && t[0] == '+';
  if (plus) t.remove_prefix(1);
  if (plus && !t.empty() && t[0] == '-') return false;  // one sign only: "+-0" is not a count
  long long v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v < least || v > most) return false;
  out = v;
  return true;
}

int cmd_result(Tcl_Interp* interp, const std::string& text) {
  Tcl_SetObjResult(interp, Tcl_NewStringObj(text.c_str(), static_cast<int>(text.size())));
  return TCL_OK;
}

}  // namespace asn::reg
