// Parameters and tunables, follower links and weights.
#include "asn/dispatcher/pv_list.hpp"
#include "asn/network/params.hpp"
#include "commands.hpp"

namespace asn::reg {

namespace {

Registry& reg_of(ClientData cd) { return *static_cast<Registry*>(cd); }

std::string all_names() {
  std::string s;
  for (const char* const* n = asn::net::param_names(); *n; ++n) s += std::string(" ") + *n;
  for (const char* const* n = tunable_names(); *n; ++n) s += std::string(" ") + *n;
  return s;
}

}  // namespace

int SetCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 3) {
    Tcl_WrongNumArgs(interp, 1, objv, "parameter value");
    return TCL_ERROR;
  }
  std::string name = Tcl_GetString(objv[1]), value = Tcl_GetString(objv[2]);
  std::string err;
  if (set_tunable(reg.tunables(), name, value, err)) {
    if (!err.empty()) return cmd_error(interp, objv[0], err);
    if (name == "logging") reg.switch_logging(reg.tunables().logging);
    if (name == "log-flow-limit") reg.set_flow_limit(reg.tunables().log_flow_limit);
    if (name == "threads") reg.net().set_threads(reg.tunables().threads);
    // The value taken, as ASNR-get reads it ("1e3" is 1000, "true" is on).
    std::string took;
    get_tunable(reg.tunables(), name, took);
    reg.record("tunable", json_field("name", name) + json_field("value", took));
    return cmd_result(interp, took);
  }
  if (name == "log-files")
    return cmd_error(interp, objv[0], "log-files cannot be set: the logs are where --log-dir (or ASN_LOG_DIR) put them");
  if (name == "run")
    return cmd_error(interp, objv[0], "run cannot be set: a run begins when the first agent registers after the last one left");
  if (!reg.net().get(name).ok()) {
    return cmd_error(interp, objv[0], "unknown parameter \"" + named(name) + "\": should be one of" +
                                          all_names());
  }
  auto st = reg.net().set(name, value);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  return cmd_result(interp, *reg.net().get(name).value);
}

int GetCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "parameter");
    return TCL_ERROR;
  }
  std::string name = Tcl_GetString(objv[1]), out;
  if (get_tunable(reg.tunables(), name, out)) return cmd_result(interp, out);
  if (name == "log-files") {
    Tcl_Obj* paths = Tcl_NewListObj(0, nullptr);
    for (const std::string& p : reg.log_paths())
      Tcl_ListObjAppendElement(interp, paths, Tcl_NewStringObj(p.c_str(), static_cast<int>(p.size())));
    Tcl_SetObjResult(interp, paths);
    return TCL_OK;
  }
  if (name == "run") return cmd_result(interp, std::to_string(reg.run()));
  auto r = reg.net().get(name);
  if (!r.ok()) {
    return cmd_error(interp, objv[0], "unknown parameter \"" + named(name) + "\": should be one of" +
                                          all_names() + " threshold n step run log-files");
  }
  return cmd_result(interp, *r.value);
}

namespace {

bool weight_of(Tcl_Obj* obj, double& w, std::string& err) {
  // Both ends of the range in one message, whichever was missed, with the
  // word as the user wrote it ("1e16", not "1e+16").
  auto r = asn::net::parse_number(Tcl_GetString(obj));
  if (!r.ok() || *r.value < 0 || *r.value > 1e15) {
    err = std::string("weight must be a number from 0 to 1e15, not \"") + named(Tcl_GetString(obj)) + "\"";
    return false;
  }
  w = *r.value;
  return true;
}

}  // namespace

int AddFollowerCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 3 && objc != 4) {
    Tcl_WrongNumArgs(interp, 1, objv, "from to ?weight?");
    return TCL_ERROR;
  }
  double w = 1.0;
  std::string err;
  if (objc == 4 && !weight_of(objv[3], w, err)) return cmd_error(interp, objv[0], err);
  auto st = reg.net().add_follower(Tcl_GetString(objv[1]), Tcl_GetString(objv[2]), w);
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  return cmd_result(interp, "ok");
}

int SetWeightCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = reg_of(cd);
  if (objc != 4) {
    Tcl_WrongNumArgs(interp, 1, objv, "sensor|goal|skill name weight");
    return TCL_ERROR;
  }
  std::string kind = Tcl_GetString(objv[1]);
  double w = 0;
  std::string err;
  if (!weight_of(objv[3], w, err)) return cmd_error(interp, objv[0], err);
  asn::net::Status st;
  if (kind == "sensor") {
    st = reg.net().set_sensor_weight(Tcl_GetString(objv[2]), w);
  } else if (kind == "skill") {
    st = reg.net().set_skill_weight(Tcl_GetString(objv[2]), w);
  } else if (kind == "goal") {
    asn::net::PvPair pv;
    if (!parse_pv_pair(interp, objv[2], pv, err)) return cmd_error(interp, objv[0], err);
    st = reg.net().set_goal_weight(pv.proposition, pv.value, w);
  } else {
    return cmd_error(interp, objv[0], "unknown kind \"" + named(kind) + "\": should be sensor, goal or skill");
  }
  if (!st.ok()) return cmd_error(interp, objv[0], st.error);
  return cmd_result(interp, "ok");
}

}  // namespace asn::reg
