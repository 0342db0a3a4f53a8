#pragma once
// What a script's `catch ... opts` would read from an interpreter's return options.
#include <string>

#include <tcl.h>

namespace asna {

// The return option `key` ("-errorinfo", say) of the interpreter's last result for `code`, with
// a reference the caller gives back with Tcl_DecrRefCount; nullptr when there is none.
Tcl_Obj* return_option(Tcl_Interp* interp, int code, const char* key);

// The errorCode of the error the interpreter holds ("ASNA TIMEOUT", say; "" when there is none).
std::string error_code(Tcl_Interp* interp);

}  // namespace asna
