// The ASNR- commands: one Tcl_ObjCmdProc each, grouped by concept into
// cmd_*.cpp. clientData is the Registry; Registry::caller() says who sent
// the message. Which role may use which command is the table in commands.cpp.
#pragma once

#include <tcl.h>

#include <string>

#include "asn/dispatcher/registry.hpp"

namespace asn::reg {

// Gives `interp` every command `role` may use.
void add_role_commands(Tcl_Interp* interp, Role role, Registry* reg);

// "CMD: why" as the interpreter's error.
int cmd_error(Tcl_Interp* interp, Tcl_Obj* cmd, const std::string& why);
int cmd_result(Tcl_Interp* interp, const std::string& text);
// A whole number from least to most in decimal digits ("010" is 10), not as Tcl reads
// integers (where 010 is 8, 08 no number at all and 0x10 is 16).
bool whole_arg(Tcl_Obj* obj, long long least, long long most, Tcl_WideInt& out);

// cmd_register.cpp
Tcl_ObjCmdProc RegisterSensorCmd, RegisterGoalCmd, RegisterSkillCmd, RegisterUnregisteredCmd;
// cmd_state.cpp: sensors, goals, completions
Tcl_ObjCmdProc UpdateSensorCmd, UpdateSensorsCmd, UpdateGoalCmd, WithdrawGoalCmd, CompletedCmd;
// cmd_spread.cpp
Tcl_ObjCmdProc SpreadForCmd, StartSpreadingCmd, StopSpreadingCmd, SubscribeTicksCmd,
    UnsubscribeTicksCmd;
// cmd_params.cpp
Tcl_ObjCmdProc SetCmd, GetCmd, AddFollowerCmd, SetWeightCmd;
// cmd_agents.cpp: show, disable/enable/amputate, unregister, list
Tcl_ObjCmdProc ShowAgentCmd, ShowNetworkCmd, AmputateCmd, DisableCmd, EnableCmd, ListAgentsCmd;
Tcl_ObjCmdProc UnregisterCmd;
// cmd_daemon.cpp
Tcl_ObjCmdProc InfoCmd, ShutdownCmd;

}  // namespace asn::reg
