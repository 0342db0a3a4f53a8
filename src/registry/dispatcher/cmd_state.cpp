// What agents report: sensor values, goal changes, skill completions.
#include "asn/dispatcher/pv_list.hpp"
#include "asn/network/params.hpp"
#include "commands.hpp"

namespace asn::reg {

namespace {

Registry& reg_of(ClientData cd) { return *static_cast<Registry*>(cd); }

// A sensor agent may report its own proposition only.
bool may_update(Registry& reg, const std::string& p, std::string& err) {
  if (reg.caller().role != Role::sensor) return true;
  Agent* self = reg.agent(reg.caller().agent);
  if (self && self->name == p) return true;
  err = "sensor <" + (self ? self->name : std::string("?")) +
        "> may only update its own value, not <" + named(p) + ">";
  return false;
}

int update_one(Registry& reg, Tcl_Interp* interp, Tcl_Obj* cmd, const asn::net::PvPair& pv) {
  std::string err;
  // The values registration takes, no others: a restarted registry must take it again.
  if (!may_update(reg, pv.proposition, err) || !check_name(pv.value, "value", err))
    return cmd_error(interp, cmd, err);
  auto st = reg.net().update_sensor(pv.proposition, pv.value);
  if (!st.ok()) return cmd_error(interp, cmd, st.error);
  return TCL_OK;
}

}  // namespace

int UpdateSensorCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  asn::net::PvPair pv;
  std::string err;
  if (objc == 3) {
    pv = {Tcl_GetString(objv[1]), Tcl_GetString(objv[2])};
  } else if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "{proposition value}");
    return TCL_ERROR;
  } else if (!parse_pv_pair(interp, objv[1], pv, err)) {
    return cmd_error(interp, objv[0], err);
  }
  if (update_one(reg, interp, objv[0], pv) != TCL_OK) return TCL_ERROR;
  return cmd_result(interp, "ok");
}

int UpdateSensorsCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc < 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "{proposition value} ?{proposition value} ...?");
    return TCL_ERROR;
  }
  // Check every pair before applying any, so a refusal changes nothing.
  std::vector<asn::net::PvPair> pvs;
  std::string err;
  for (int i = 1; i < objc; ++i) {
    asn::net::PvPair pv;
    if (!parse_pv_pair(interp, objv[i], pv, err) || !may_update(reg, pv.proposition, err) ||
        !check_name(pv.value, "value", err)) {
      return cmd_error(interp, objv[0], err);
    }
    if (!reg.net().sensor_value(pv.proposition)) {
      return cmd_error(interp, objv[0], "no sensor for proposition <" + named(pv.proposition) + ">");
    }
    pvs.push_back(std::move(pv));
  }
  for (const auto& pv : pvs) {
    if (update_one(reg, interp, objv[0], pv) != TCL_OK) return TCL_ERROR;
  }
  return cmd_result(interp, "ok");
}

int UpdateGoalCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "value");
    return TCL_ERROR;
  }
  Agent* self = reg.agent(reg.caller().agent);
  if (!self) return cmd_error(interp, objv[0], "no goal agent sent this");
  std::string v = Tcl_GetString(objv[1]), err;
  if (!check_name(v, "value", err)) return cmd_error(interp, objv[0], err);
  if (v == self->value) return cmd_result(interp, "ok");
  reg.release_goal(*self);
  self->value.clear();
  auto st = reg.net().register_goal(self->name, v);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  self->value = v;
  return cmd_result(interp, "ok");
}

int WithdrawGoalCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  Agent* self = reg.agent(reg.caller().agent);
  if (!self) return cmd_error(interp, objv[0], "no goal agent sent this");
  if (self->value.empty()) return cmd_error(interp, objv[0], "the goal is already withdrawn");
  reg.release_goal(*self);
  self->value.clear();
  return cmd_result(interp, "ok");
}

int CompletedCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  std::string name;
  Agent* self = reg.caller().role == Role::skill ? reg.agent(reg.caller().agent) : nullptr;
  if (objc == 2) {
    name = Tcl_GetString(objv[1]);
  } else if (objc == 1 && self) {
    name = self->name;
  } else {
    Tcl_WrongNumArgs(interp, 1, objv, "skill-name");
    return TCL_ERROR;
  }
  if (reg.caller().role == Role::skill && (!self || self->name != name)) {
    return cmd_error(interp, objv[0],
                     "skill <" + (self ? self->name : std::string("?")) +
                         "> may only report its own completion, not <" + named(name) + ">");
  }
  Agent* skill = reg.agent_named(Role::skill, name);
  auto r = reg.net().complete(name);
  if (!r.ok()) {
    // A body slower than the ping-timeout, or one whose execution another agent completed,
    // used to be told only that its skill is not executing.
    const std::string how = skill ? reg.how_ended(*skill) : "";
    const std::string why = how.empty() ? "" : " (its last execution " + how + ")";
    return cmd_error(interp, objv[0], r.error + why);
  }
  if (skill) {
    const Agent* by = reg.agent(reg.caller().agent);
    reg.execution_ended(*skill, "was completed at step " + std::to_string(reg.steps()) + " by " +
                                    (by == skill ? std::string("its agent") : by ? by->label() : std::string("the script")));
  }
  return cmd_result(interp, asn::net::format_number(*r.value));
}

}  // namespace asn::reg
