// Looking at the network and acting on agents by name.
#include "asn/dispatcher/pv_list.hpp"
#include "commands.hpp"

namespace asn::reg {

namespace {

Registry& reg_of(ClientData cd) { return *static_cast<Registry*>(cd); }

}  // namespace

int ShowAgentCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "name");
    return TCL_ERROR;
  }
  auto r = reg.net().describe_agent(Tcl_GetString(objv[1]));
  if (!r.ok()) return cmd_error(interp, objv[0], r.error);
  reg.show(*r.value);
  return cmd_result(interp, *r.value);
}

int ShowNetworkCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  std::string text = reg.net().describe();
  reg.show(text);
  return cmd_result(interp, text);
}

int AmputateCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "name");
    return TCL_ERROR;
  }
  std::string name = Tcl_GetString(objv[1]);
  for (Role r : {Role::skill, Role::sensor}) {
    if (Agent* a = reg.agent_named(r, name)) {
      reg.amputate_agent(a->id, "amputated by request");
      return cmd_result(interp, "ok");
    }
  }
  // A goal is named by its pair, and may be held by several agents: all go.
  asn::net::PvPair goal;
  std::string ignored;
  if (parse_pv_pair(interp, objv[1], goal, ignored)) {
    std::vector<std::uint64_t> ids;
    for (const Agent* a : reg.goal_agents(goal.proposition, goal.value)) ids.push_back(a->id);
    for (std::uint64_t id : ids) reg.amputate_agent(id, "amputated by request");
    if (!ids.empty()) return cmd_result(interp, "ok");
  }
  // Declared without an agent (a script, or a goal named by its pair).
  if (reg.net().has_skill(name)) {
    auto st = reg.net().amputate(name);
    if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  } else if (reg.net().sensor_value(name)) {
    auto st = reg.net().amputate_sensor(name);
    if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  } else {
    asn::net::PvPair pv;
    std::string err;
    if (!parse_pv_pair(interp, objv[1], pv, err) || !reg.net().remove_goal(pv.proposition, pv.value).ok()) {
      return cmd_error(interp, objv[0], "no skill, sensor or goal named <" + named(name) + ">");
    }
  }
  return cmd_result(interp, "ok");
}

// An agent leaving on its own while its connection stays (asna's ASNA-kill
// of one of several agents on a connection): amputated at once.
int UnregisterCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  reg.amputate_agent(reg.caller().agent, "unregistered by its agent", false);
  return cmd_result(interp, "ok");
}

int DisableCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "skill-name");
    return TCL_ERROR;
  }
  const std::string name = Tcl_GetString(objv[1]);
  // A skill whose agent missed checks is disabled for that already: this holds it disabled
  // once the agent answers again (the answer used to enable it, as if it had not been asked).
  if (Agent* a = reg.agent_named(Role::skill, name); a && a->disabled) {
    if (!a->held_disabled) reg.note("skill <" + name + "> stays disabled when its agent answers again (ASNR-disable)");
    a->held_disabled = true;
    return cmd_result(interp, "ok");
  }
  auto st = reg.net().disable(name);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  return cmd_result(interp, "ok");
}

int EnableCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "skill-name");
    return TCL_ERROR;
  }
  const std::string name = Tcl_GetString(objv[1]);
  // Only the agent's answer enables a skill whose agent missed checks: this lifts an
  // ASNR-disable's hold (it used to enable the skill at once, and the dude selected a skill
  // whose agent did not answer).
  if (Agent* a = reg.agent_named(Role::skill, name); a && a->disabled) {
    a->held_disabled = false;
    reg.note("skill <" + name + "> stays disabled until its agent answers again: it missed " +
             std::to_string(a->misses) + (a->misses == 1 ? " check" : " checks"));
    return cmd_result(interp, "ok");
  }
  auto st = reg.net().enable(name);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  return cmd_result(interp, "ok");
}

int ListAgentsCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  // One {role name tag disabled} element per agent, in registration order;
  // disabled for missed checks, or (a skill) by ASNR-disable.
  Tcl_Obj* out = Tcl_NewListObj(0, nullptr);
  for (const Agent* a : reg.agents_in_order()) {
    bool disabled = a->disabled;
    if (!disabled && a->role == Role::skill) {
      const auto info = reg.net().skill(a->name);
      disabled = info && info->disabled;
    }
    Tcl_Obj* e[4] = {Tcl_NewStringObj(std::string(to_string(a->role)).c_str(), -1),
                     Tcl_NewStringObj(a->name.c_str(), -1), Tcl_NewWideIntObj(a->tag),
                     Tcl_NewBooleanObj(disabled)};
    Tcl_ListObjAppendElement(nullptr, out, Tcl_NewListObj(4, e));
  }
  Tcl_SetObjResult(interp, out);
  return TCL_OK;
}

}  // namespace asn::reg
