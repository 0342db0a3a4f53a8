#pragma once
// The errorCode of the error an interpreter holds, as a script's `catch ... opts` would read
// it from its return options ("ASNA TIMEOUT", say; "" when there is none).
#include <string>

#include <tcl.h>

namespace asna {

std::string error_code(Tcl_Interp* interp);

}  // namespace asna
