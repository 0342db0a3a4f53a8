// ASNR-register-*: a new tag becomes an agent, or (in a script) a sensor,
// goal or skill is declared directly.
#include <cstring>

#include "asn/dispatcher/pv_list.hpp"
#include "asn/network/params.hpp"
#include "commands.hpp"

namespace asn::reg {

namespace {

Registry& reg_of(ClientData cd) { return *static_cast<Registry*>(cd); }

}  // namespace

int RegisterSensorCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 3) {
    Tcl_WrongNumArgs(interp, 1, objv, "proposition value");
    return TCL_ERROR;
  }
  std::string p = Tcl_GetString(objv[1]), v = Tcl_GetString(objv[2]), err;
  if (!check_name(p, "proposition", err) || !check_name(v, "value", err))
    return cmd_error(interp, objv[0], err);
  if (!reg.script_mode() && reg.agent_named(Role::sensor, p)) {
    return cmd_error(interp, objv[0], "a sensor agent for <" + p + "> is already registered");
  }
  // A script declares each sensor once, as agents do; later values are updates.
  if (reg.script_mode() && reg.net().sensor_value(p)) {
    return cmd_error(interp, objv[0], "a sensor for <" + p + "> is already declared: use ASNR-update-sensor-value {" +
                                          p + " " + v + "}");
  }
  auto st = reg.net().register_sensor(p, v);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  reg.add_agent(reg.caller(), Role::sensor, p, v);
  return cmd_result(interp, "ok");
}

int RegisterGoalCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 3) {
    Tcl_WrongNumArgs(interp, 1, objv, "proposition value");
    return TCL_ERROR;
  }
  std::string p = Tcl_GetString(objv[1]), v = Tcl_GetString(objv[2]), err;
  if (!check_name(p, "proposition", err) || !check_name(v, "value", err))
    return cmd_error(interp, objv[0], err);
  auto st = reg.net().register_goal(p, v);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  reg.add_agent(reg.caller(), Role::goal, p, v);
  return cmd_result(interp, "ok");
}

int RegisterSkillCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  // Options may follow the lists; the lists are the words before the first
  // -option (a word with a space in it, such as the bare pair {-leg T}, is a list).
  int lists = objc;
  for (int i = 2; i < objc; ++i) {
    const char* word = Tcl_GetString(objv[i]);
    if (word[0] == '-' && !std::strpbrk(word, " \t\n\r\v\f")) {
      lists = i;
      break;
    }
  }
  if (lists < 4 || lists > 5 || (objc - lists) % 2 != 0) {
    Tcl_WrongNumArgs(interp, 1, objv,
                     "name condition-list add-list ?delete-list? ?-max-invocations n?");
    return TCL_ERROR;
  }
  asn::net::SkillSpec spec;
  spec.name = Tcl_GetString(objv[1]);
  std::string err;
  if (!check_name(spec.name, "skill name", err) ||
      !parse_pv_list(interp, objv[2], "condition list", spec.condition, err) ||
      !parse_pv_list(interp, objv[3], "add list", spec.add, err) ||
      (lists == 5 && !parse_pv_list(interp, objv[4], "delete list", spec.del, err))) {
    return cmd_error(interp, objv[0], err);
  }
  if (!check_names(spec.condition, "condition list", err) || !check_names(spec.add, "add list", err) ||
      !check_names(spec.del, "delete list", err))
    return cmd_error(interp, objv[0], err);
  for (int i = lists; i < objc; i += 2) {
    const char* opt = Tcl_GetString(objv[i]);
    if (std::strcmp(opt, "-max-invocations") != 0) {
      return cmd_error(interp, objv[0],
                       std::string("unknown option \"") + named(opt) + "\": should be -max-invocations");
    }
    Tcl_WideInt n = 0;
    if (!whole_arg(objv[i + 1], 1, 2147483647, n)) {
      return cmd_error(interp, objv[0],
                       std::string("-max-invocations must be a whole number >= 1 and at most "
                                   "2147483647, not \"") +
                           named(Tcl_GetString(objv[i + 1])) + "\"");
    }
    spec.max_invocations = static_cast<int>(n);
  }
  auto st = reg.net().register_skill(spec);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  reg.add_agent(reg.caller(), Role::skill, spec.name, "");
  return cmd_result(interp, "ok");
}

int RegisterUnregisteredCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  reg.add_agent(reg.caller(), Role::control, "", "");
  return cmd_result(interp, "ok");
}

}  // namespace asn::reg
