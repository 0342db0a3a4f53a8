#pragma once
// The agent commands, one Tcl_ObjCmdProc each; clientData is the Manager.
#include <tcl.h>

namespace asna {

Tcl_ObjCmdProc become_goal_cmd;
Tcl_ObjCmdProc become_sensor_cmd;
Tcl_ObjCmdProc become_skill_cmd;
Tcl_ObjCmdProc become_unregistered_cmd;
Tcl_ObjCmdProc send_cmd;
Tcl_ObjCmdProc set_sensor_cmd;
Tcl_ObjCmdProc skill_completed_cmd;
Tcl_ObjCmdProc disable_cmd;
Tcl_ObjCmdProc enable_cmd;
Tcl_ObjCmdProc kill_cmd;
Tcl_ObjCmdProc agents_cmd;
Tcl_ObjCmdProc history_cmd;
Tcl_ObjCmdProc interp_cmd;

}  // namespace asna
