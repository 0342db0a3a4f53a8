// What asnd asks a registry on its channel.
#include "commands.hpp"

namespace asn::reg {

int InfoCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = *static_cast<Registry*>(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  if (!reg.outbox()) return cmd_error(interp, objv[0], "a script registry listens nowhere");
  return cmd_result(interp, reg.outbox()->info());
}

int ShutdownCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Registry& reg = *static_cast<Registry*>(cd);
  if (objc != 1) {
    Tcl_WrongNumArgs(interp, 1, objv, nullptr);
    return TCL_ERROR;
  }
  reg.note("shutting down at the daemon's request");
  if (reg.outbox()) reg.outbox()->shutdown();
  return cmd_result(interp, "ok");
}

}  // namespace asn::reg
