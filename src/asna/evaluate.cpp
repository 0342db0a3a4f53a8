// Results and errors go through Tcl's own stdout/stderr channels, so they keep their order
// with what the command itself wrote with puts.
#include "evaluate.hpp"

#include "asna/error_code.hpp"
#include "asna/interrupt.hpp"

namespace asna {
namespace {

std::string& saved_error_info() {
    static std::string info;
    return info;
}

void write_line(int which, Tcl_Obj* text) {
    Tcl_Channel out = Tcl_GetStdChannel(TCL_STDOUT);
    if (out != nullptr) Tcl_Flush(out);  // what the command printed comes first
    Tcl_Channel chan = Tcl_GetStdChannel(which);
    if (chan == nullptr) return;
    Tcl_WriteObj(chan, text);
    Tcl_WriteChars(chan, "\n", 1);
    Tcl_Flush(chan);
}

}  // namespace

void print_error(Tcl_Interp* interp, int code, bool trace) {
    Tcl_Obj* info = return_option(interp, code, "-errorinfo");
    saved_error_info() = info != nullptr ? Tcl_GetString(info) : Tcl_GetStringResult(interp);

    Tcl_Obj* line = Tcl_NewStringObj("error: ", -1);
    Tcl_IncrRefCount(line);
    if (trace && info != nullptr) {
        Tcl_AppendObjToObj(line, info);
    } else {
        Tcl_AppendObjToObj(line, Tcl_GetObjResult(interp));
    }
    write_line(TCL_STDERR, line);
    Tcl_DecrRefCount(line);
    if (info != nullptr) Tcl_DecrRefCount(info);
}

int evaluate(Tcl_Interp* interp, const std::string& command, bool print_result) {
    Tcl_Obj* script = Tcl_NewStringObj(command.data(), static_cast<int>(command.size()));
    Tcl_IncrRefCount(script);
    int code;
    {
        RunningCommand running;
        code = Tcl_EvalObjEx(interp, script, TCL_EVAL_GLOBAL);
    }
    drop_spent_cancellations(interp);
    Tcl_DecrRefCount(script);
    if (code == TCL_OK) {
        Tcl_Obj* result = Tcl_GetObjResult(interp);
        if (print_result && Tcl_GetCharLength(result) > 0) write_line(TCL_STDOUT, result);
    } else {
        print_error(interp, code, false);
    }
    Tcl_ResetResult(interp);
    return code;
}

const std::string& last_error_info() { return saved_error_info(); }

}  // namespace asna
