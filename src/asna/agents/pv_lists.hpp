#pragma once
// Condition, add and delete lists of {proposition value} pairs. The thesis wraps them in extra
// braces ({{{p v} {p v}}}, {{{}}} for none); the plain form {{p v} {p v}} is accepted too, and
// so is a single bare pair {p v}.
#include <tcl.h>

namespace asna {

// A fresh plain list of pairs (refcount 0), or nullptr with an error naming which list
// (`what`) was wrong and how.
Tcl_Obj* normalize_pv_list(Tcl_Interp* interp, Tcl_Obj* list, const char* what);

}  // namespace asna
