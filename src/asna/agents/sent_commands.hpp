#pragma once
// What asna remembers of the registry-side commands ASNA-send passed on, so that a restarted
// registry is given the agents as they are now: sensor values (ASNR-update-sensor-value and
// ASNR-update-sensors-values, for the sensors asna hosts on that registry), a goal's new value or
// its withdrawal, tick subscriptions; and the settings it made (parameters, weights, followers,
// agents disabled, spreading started), which the manager sends again after the agents.
#include <tcl.h>

#include "manager.hpp"

namespace asna {

// Called once the registry has accepted command from agent from. True when command held a
// literal ASNR-unregister: the registry no longer holds that agent.
bool note_sent(Manager& m, Agent& from, Tcl_Obj* command);
// Whether command holds a literal ASNR-unregister (said before it is sent: the commands are
// split as note_sent splits them).
bool unregisters(Tcl_Obj* command);

}  // namespace asna
