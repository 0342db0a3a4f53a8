#include "asna/error_code.hpp"

namespace asna {

Tcl_Obj* return_option(Tcl_Interp* interp, int code, const char* key) {
    Tcl_Obj* options = Tcl_GetReturnOptions(interp, code);
    Tcl_IncrRefCount(options);
    Tcl_Obj* name = Tcl_NewStringObj(key, -1);
    Tcl_IncrRefCount(name);
    Tcl_Obj* value = nullptr;
    Tcl_DictObjGet(nullptr, options, name, &value);
    if (value != nullptr) Tcl_IncrRefCount(value);  // outlives the options dictionary
    Tcl_DecrRefCount(name);
    Tcl_DecrRefCount(options);
    return value;
}

std::string error_code(Tcl_Interp* interp) {
    Tcl_Obj* code = return_option(interp, TCL_ERROR, "-errorcode");
    if (code == nullptr) return "";
    std::string text = Tcl_GetString(code);
    Tcl_DecrRefCount(code);
    return text;
}

}  // namespace asna
