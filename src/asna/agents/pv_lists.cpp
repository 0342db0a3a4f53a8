#include "pv_lists.hpp"

#include <string>

namespace asna {
namespace {

// A word: a non-empty list element with nothing inside it that Tcl would split.
bool is_word(Tcl_Obj* o) {
    int n = 0;
    Tcl_Obj** w = nullptr;
    if (Tcl_ListObjGetElements(nullptr, o, &n, &w) != TCL_OK || n != 1) return false;
    return std::string(Tcl_GetString(w[0])) == Tcl_GetString(o);
}

bool is_pair(Tcl_Obj* o) {
    int n = 0;
    Tcl_Obj** w = nullptr;
    return Tcl_ListObjGetElements(nullptr, o, &n, &w) == TCL_OK && n == 2 && is_word(w[0]) &&
           is_word(w[1]);
}

}  // namespace

Tcl_Obj* normalize_pv_list(Tcl_Interp* interp, Tcl_Obj* list, const char* what) {
    Tcl_Obj* cur = list;
    constexpr int kMaxWrapping = 64;  // levels of braces taken off, at most
    for (int depth = 0; depth < kMaxWrapping; ++depth) {
        int n = 0;
        Tcl_Obj** w = nullptr;
        if (Tcl_ListObjGetElements(nullptr, cur, &n, &w) != TCL_OK) break;
        bool pairs = true;
        for (int i = 0; i < n && pairs; ++i) pairs = is_pair(w[i]);
        if (pairs) return Tcl_NewListObj(n, w);
        if (is_pair(cur)) return Tcl_NewListObj(1, &cur);
        if (n != 1) break;
        cur = w[0];  // one more level of the thesis' wrapping
    }
    const std::string m = std::string("malformed ") + what + " \"" + Tcl_GetString(list) +
                          "\": expected a list of {proposition value} pairs";
    Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "USAGE", nullptr);
    return nullptr;
}

}  // namespace asna
