// Which words Tab offers: commands where a command starts, variables after `$`, the extra
// words everywhere, and file names for paths or when nothing else matches.
#include "asna/completion.hpp"

#include <set>

namespace asna {
namespace {

std::vector<Completion::Source>& sources() {
    static std::vector<Completion::Source> list;
    return list;
}

// A command starts at the beginning of the line and after ; [ or {.
bool at_command_start(std::string_view before) {
    const auto last = before.find_last_not_of(" \t");
    if (last == std::string_view::npos) return true;
    const char c = before[last];
    return c == ';' || c == '[' || c == '{' || c == '\n';
}

bool looks_like_path(std::string_view word) {
    return word.find('/') != std::string_view::npos || word.starts_with('~') ||
           word.starts_with('.');
}

std::string glob_escape(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '*' || c == '?' || c == '[' || c == ']' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

// Evaluates `info WHAT ?PATTERN?` without disturbing the interpreter's result or errorInfo.
void add_info(Tcl_Interp* interp, const char* what, std::string_view word, std::set<std::string>& out) {
    Tcl_Obj* cmd = Tcl_NewListObj(0, nullptr);
    Tcl_IncrRefCount(cmd);
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj("info", -1));
    Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj(what, -1));
    if (word.find("::") != std::string_view::npos) {
        const std::string pattern = glob_escape(word) + "*";
        Tcl_ListObjAppendElement(nullptr, cmd, Tcl_NewStringObj(pattern.c_str(), -1));
    }
    Tcl_InterpState saved = Tcl_SaveInterpState(interp, TCL_OK);
    if (Tcl_EvalObjEx(interp, cmd, TCL_EVAL_GLOBAL) == TCL_OK) {
        int n = 0;
        Tcl_Obj** names = nullptr;
        if (Tcl_ListObjGetElements(nullptr, Tcl_GetObjResult(interp), &n, &names) == TCL_OK) {
            // Tcl answers ::ns::name; a word typed as ns::name wants ns::name back.
            const bool relative = !word.starts_with("::");
            for (int i = 0; i < n; ++i) {
                std::string_view name = Tcl_GetString(names[i]);
                if (relative && name.starts_with("::")) name.remove_prefix(2);
                out.insert(std::string(name));
            }
        }
    }
    Tcl_RestoreInterpState(interp, saved);
    Tcl_DecrRefCount(cmd);
}

void add_tcl_words(Tcl_Interp* interp, std::set<std::string>& out) {
    Tcl_Obj* list = Tcl_GetVar2Ex(interp, kCompletionVariable, nullptr, TCL_GLOBAL_ONLY);
    int n = 0;
    Tcl_Obj** words = nullptr;
    // A value that is not a list offers nothing: Tab must never fail.
    if (list == nullptr || Tcl_ListObjGetElements(nullptr, list, &n, &words) != TCL_OK) return;
    for (int i = 0; i < n; ++i) out.insert(Tcl_GetString(words[i]));
}

}  // namespace

void Completion::add_source(Source source) { sources().push_back(std::move(source)); }

std::vector<std::string> Completion::extra_words() {
    std::vector<std::string> words;
    for (const auto& source : sources()) {
        auto more = source();
        words.insert(words.end(), more.begin(), more.end());
    }
    return words;
}

Candidates complete_word(Tcl_Interp* interp, std::string_view before, std::string_view word) {
    Candidates result;
    std::set<std::string> all;
    const bool variable = before.ends_with('$');
    if (variable) {
        add_info(interp, "vars", word, all);
    } else if (looks_like_path(word)) {
        result.files = true;
        return result;
    } else {
        if (at_command_start(before)) add_info(interp, "commands", word, all);
        for (auto& w : Completion::extra_words()) all.insert(std::move(w));
        add_tcl_words(interp, all);
    }
    for (const auto& w : all) {
        if (w.starts_with(word)) result.words.push_back(w);
    }
    result.files = result.words.empty() && !variable;
    return result;
}

}  // namespace asna
