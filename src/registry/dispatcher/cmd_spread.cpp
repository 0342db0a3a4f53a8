// Spreading control and the per-step tick.
#include "asn/dispatcher/pv_list.hpp"
#include "commands.hpp"
#include "safe_interp.hpp"

namespace asn::reg {

namespace {

Registry& reg_of(ClientData cd) { return *static_cast<Registry*>(cd); }

constexpr Tcl_WideInt kMaxScriptSteps = 10000000;

}  // namespace

int SpreadForCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "steps");
    return TCL_ERROR;
  }
  Tcl_WideInt n = 0;
  if (!whole_arg(objv[1], 0, 1000000000000000, n)) {
    return cmd_error(interp, objv[0],
                     std::string("steps must be a whole number >= 0, not \"") +
                         named(Tcl_GetString(objv[1])) + "\"");
  }
  if (reg.script_mode() && n > kMaxScriptSteps) {
    // They run inside this one command, where no time limit can reach.
    return cmd_error(interp, objv[0],
                     "a script runs at most 10000000 steps per command, not " + std::to_string(n));
  }
  if (reg.script_mode()) {
    // No clock and no agents to wait for: the steps run now, and the time
    // they take is not the script's evaluation time.
    for (Tcl_WideInt i = 0; i < n && !reg.stopping(); ++i) reg.step();
    restart_time_limit(interp, reg.tunables().eval_time_limit);
  } else if (n > 0) {
    reg.spread_for(static_cast<std::uint64_t>(n));
    reg.defer_reply(reg.steps() + static_cast<std::uint64_t>(n));
  }
  return cmd_result(interp, std::to_string(reg.steps()));
}

int StartSpreadingCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc > 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "?steps-per-second?");
    return TCL_ERROR;
  }
  if (reg.script_mode()) {
    return cmd_error(interp, objv[0],
                     "a script has no clock to spread by: use ASNR-spread-for n");
  }
  if (objc == 2) {
    std::string err;
    set_tunable(reg.tunables(), "rate", Tcl_GetString(objv[1]), err);
    if (!err.empty()) return cmd_error(interp, objv[0], err);
    // The trace tells the rate taken, as ASNR-set rate's does.
    std::string took;
    get_tunable(reg.tunables(), "rate", took);
    reg.record("tunable", json_field("name", "rate") + json_field("value", took));
  }
  reg.start_spreading();
  return cmd_result(interp, std::to_string(reg.steps()));
}

int StopSpreadingCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  reg.stop_spreading();
  return cmd_result(interp, std::to_string(reg.steps()));
}

namespace {

int ticks(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], bool on) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  Agent* self = reg.agent(reg.caller().agent);
  if (!self) return cmd_error(interp, objv[0], "only an agent can subscribe to ticks");
  self->ticks = on;
  return cmd_result(interp, "ok");
}

}  // namespace

int SubscribeTicksCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  return ticks(cd, interp, objc, objv, true);
}

int UnsubscribeTicksCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  return ticks(cd, interp, objc, objv, false);
}

}  // namespace asn::reg
