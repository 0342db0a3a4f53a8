#include "safe_interp.hpp"

#include <tcl.h>

#include <initializer_list>
#include <optional>
#include <vector>


namespace asn::reg {

namespace {

// Run once in the child while it still has its full safe command set.
// Namespaces first: ensembles (info, chan, namespace, ...) live there.
const char kStrip[] = R"tcl(
foreach cmd {::tcl::Bgerror ::tcl::pkgconfig ::tcl::string::repeat
             ::tcl::mathfunc::rand ::tcl::mathfunc::srand} {
  if {[llength [info commands $cmd]]} { rename $cmd {} }
}
foreach ns {::oo ::tcl::chan ::tcl::clock ::tcl::unsupported ::tcl::encoding ::tcl::file
            ::tcl::binary ::tcl::zlib ::tcl::info ::tcl::namespace} {
  namespace delete $ns
}
)tcl";

// Global commands that touch the outside world, the clock, the event loop,
// or define state (commands, traces, namespaces) that outlives a message.
const char* const kDelete[] = {
    "after", "vwait", "update", "proc", "rename", "namespace", "trace", "interp", "info",
    "global", "upvar", "uplevel", "variable", "coroutine", "yield", "yieldto", "tailcall",
    "chan", "puts", "gets", "read", "close", "flush", "eof", "fblocked", "fcopy", "fileevent",
    "seek", "tell", "package", "pid", "clock", "time", "binary", "zlib", "lrepeat", "array",
    "socket", "exit", "load", nullptr};

// The helper that lists variables: kept hidden, so only the registry can call it.
constexpr const char* kVars = "asn_vars";
// The helper that tells where the running command is (info frame), hidden too.
constexpr const char* kFrame = "asn_frame";
// The helper a script's commands are evaluated in (eval_bounded with `returned`), hidden too,
// and the mark it leaves when what it evaluated returned.
constexpr const char* kScript = "asn_script";
constexpr const char* kReturned = "asn-returned";

// Tcl turns a `return` into a plain result when it reaches the top level, so a script's
// `return` would look like any other command. Evaluated inside this command, the code
// arrives as it is: it is marked, and handed on for Tcl to turn as it would have.
int ScriptEvalCmd(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 2) return TCL_ERROR;
  const int code = Tcl_EvalObjEx(interp, objv[1], TCL_EVAL_GLOBAL);
  if (code == TCL_RETURN) Tcl_SetAssocData(interp, kReturned, nullptr, interp);
  return code;
}

}  // namespace

Tcl_Interp* make_safe_interp(Tcl_Interp* master, const char* name) {
  Tcl_Interp* child = Tcl_CreateChild(master, name, 1);
  if (!child) return nullptr;
  Tcl_Eval(child, "rename ::tcl::info::vars ::asn_vars");
  Tcl_Eval(child, "rename ::tcl::info::frame ::asn_frame");
  Tcl_Eval(child, kStrip);
  Tcl_HideCommand(child, kVars, kVars);
  Tcl_HideCommand(child, kFrame, kFrame);
  Tcl_CreateObjCommand(child, kScript, ScriptEvalCmd, nullptr, nullptr);
  Tcl_HideCommand(child, kScript, kScript);
  for (const char* const* c = kDelete; *c; ++c) Tcl_DeleteCommand(child, *c);
  // Commands that are hidden already (exec, open, source, file, ...) stay
  // hidden; the child cannot expose them.
  Tcl_ResetResult(child);
  return child;
}

namespace {

// {path invokehidden helper args...} in interp's parent: the code, with the result (or the
// error message) in `result`; TCL_ERROR when interp has no parent.
int invoke_hidden(Tcl_Interp* interp, std::initializer_list<std::string_view> words, std::string& result) {
  Tcl_Interp* parent = Tcl_GetMaster(interp);
  if (!parent || Tcl_GetInterpPath(parent, interp) != TCL_OK) return TCL_ERROR;
  std::vector<Tcl_Obj*> objv{Tcl_NewStringObj(Tcl_GetStringResult(parent), -1), Tcl_NewStringObj("invokehidden", -1)};
  for (std::string_view w : words) objv.push_back(Tcl_NewStringObj(w.data(), static_cast<int>(w.size())));
  for (Tcl_Obj* o : objv) Tcl_IncrRefCount(o);
  const int code = Tcl_EvalObjv(parent, static_cast<int>(objv.size()), objv.data(), 0);
  result = Tcl_GetStringResult(parent);
  Tcl_ResetResult(parent);
  for (Tcl_Obj* o : objv) Tcl_DecrRefCount(o);
  return code;
}

// The result of a helper that does not fail, or nullopt.
std::optional<std::string> invoke_hidden(Tcl_Interp* interp, std::initializer_list<std::string_view> words) {
  std::string result;
  if (invoke_hidden(interp, words, result) != TCL_OK) return std::nullopt;
  return result;
}

}  // namespace

int running_line(Tcl_Interp* interp, std::string_view script) {
  // Tcl counts the lines of literal bodies (foreach, while, if) on from the script's own.
  // The failing command's error stays in interp: asking sets its result.
  Tcl_InterpState state = Tcl_SaveInterpState(interp, TCL_ERROR);
  const std::optional<std::string> frame = invoke_hidden(interp, {kFrame, "0"});
  Tcl_RestoreInterpState(interp, state);
  if (!frame) return 0;
  Tcl_Obj* dict = Tcl_NewStringObj(frame->c_str(), -1);
  Tcl_Obj* line_key = Tcl_NewStringObj("line", -1);
  Tcl_Obj* cmd_key = Tcl_NewStringObj("cmd", -1);
  for (Tcl_Obj* o : {dict, line_key, cmd_key}) Tcl_IncrRefCount(o);
  Tcl_Obj *line_obj = nullptr, *cmd_obj = nullptr;
  int line = 0;
  if (Tcl_DictObjGet(nullptr, dict, line_key, &line_obj) != TCL_OK || !line_obj ||
      Tcl_GetIntFromObj(nullptr, line_obj, &line) != TCL_OK ||
      Tcl_DictObjGet(nullptr, dict, cmd_key, &cmd_obj) != TCL_OK || !cmd_obj)
    line = 0;
  // A script built at run time (eval of a string) counts its own lines: the command must be
  // on that line of this script for the line to be its.
  if (line > 0) {
    std::size_t at = 0;
    for (int n = 1; n < line && at != std::string_view::npos; ++n) {
      at = script.find('\n', at);
      if (at != std::string_view::npos) ++at;
    }
    std::string_view cmd = Tcl_GetString(cmd_obj);
    cmd = cmd.substr(0, cmd.find('\n'));
    const std::string_view text = at == std::string_view::npos ? std::string_view{} : script.substr(at);
    if (cmd.empty() || text.substr(0, text.find('\n')).find(cmd) == std::string_view::npos) line = 0;
  }
  for (Tcl_Obj* o : {dict, line_key, cmd_key}) Tcl_DecrRefCount(o);
  return line;
}

namespace {

void unset_everything(Tcl_Interp* interp) {
  // Hidden commands are invoked from the parent: {path invokehidden asn_vars pattern}.
  Tcl_Interp* parent = Tcl_GetMaster(interp);
  if (!parent || Tcl_GetInterpPath(parent, interp) != TCL_OK) return;
  std::string path = Tcl_GetStringResult(parent);
  Tcl_ResetResult(parent);
  for (const char* pattern : {"::*", "::tcl::*", "::tcl::mathop::*", "::tcl::mathfunc::*",
                              "::tcl::prefix::*", "::tcl::string::*", "::tcl::dict::*",
                              "::tcl::array::*"}) {
    Tcl_Obj* objv[4] = {Tcl_NewStringObj(path.c_str(), -1), Tcl_NewStringObj("invokehidden", -1),
                        Tcl_NewStringObj(kVars, -1), Tcl_NewStringObj(pattern, -1)};
    for (Tcl_Obj* o : objv) Tcl_IncrRefCount(o);
    if (Tcl_EvalObjv(parent, 4, objv, 0) == TCL_OK) {
      Tcl_Obj* list = Tcl_GetObjResult(parent);
      Tcl_IncrRefCount(list);
      int n = 0;
      Tcl_Obj** v = nullptr;
      if (Tcl_ListObjGetElements(nullptr, list, &n, &v) == TCL_OK) {
        // A qualified pattern gives qualified names.
        for (int i = 0; i < n; ++i) Tcl_UnsetVar2(interp, Tcl_GetString(v[i]), nullptr, TCL_GLOBAL_ONLY);
      }
      Tcl_DecrRefCount(list);
    }
    Tcl_ResetResult(parent);
    for (Tcl_Obj* o : objv) Tcl_DecrRefCount(o);
  }
}

}  // namespace

void restart_time_limit(Tcl_Interp* interp, double seconds) {
  Tcl_Time now;
  Tcl_GetTime(&now);
  long long us = static_cast<long long>(now.sec) * 1000000 + now.usec +
                 static_cast<long long>(seconds * 1e6);
  Tcl_Time limit{static_cast<long>(us / 1000000), static_cast<long>(us % 1000000)};
  Tcl_LimitSetTime(interp, &limit);
}

bool eval_bounded(Tcl_Interp* interp, std::string_view script, double seconds, std::string& result,
                  bool keep_variables, bool* returned) {
  Tcl_LimitTypeSet(interp, TCL_LIMIT_TIME);
  restart_time_limit(interp, seconds);
  Tcl_LimitSetGranularity(interp, TCL_LIMIT_TIME, 1);

  int rc;
  if (returned) {
    Tcl_DeleteAssocData(interp, kReturned);
    rc = invoke_hidden(interp, {"-global", kScript, script}, result);
    *returned = rc == TCL_OK && Tcl_GetAssocData(interp, kReturned, nullptr) != nullptr;
    Tcl_DeleteAssocData(interp, kReturned);
  } else {
    rc = Tcl_EvalEx(interp, script.data(), static_cast<int>(script.size()), TCL_EVAL_GLOBAL);
    if (rc == TCL_RETURN) rc = TCL_OK;
    result = Tcl_GetStringResult(interp);
  }
  if (rc != TCL_OK && Tcl_LimitExceeded(interp)) {
    result = "evaluation stopped: time limit exceeded";
  } else if (rc == TCL_BREAK || rc == TCL_CONTINUE) {
    result = rc == TCL_BREAK ? "invoked \"break\" outside of a loop"
                             : "invoked \"continue\" outside of a loop";
    rc = TCL_ERROR;
  }
  Tcl_LimitTypeReset(interp, TCL_LIMIT_TIME);
  if (!keep_variables) unset_everything(interp);
  Tcl_ResetResult(interp);
  return rc == TCL_OK;
}

}  // namespace asn::reg
