#include "sent_commands.hpp"

#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace asna {
namespace {

// A {proposition value} pair, or nothing.
bool pair_of(Tcl_Obj* pair, std::string& p, std::string& v) {
    Tcl_Obj** w = nullptr;
    int n = 0;
    if (Tcl_ListObjGetElements(nullptr, pair, &n, &w) != TCL_OK || n != 2) return false;
    p = Tcl_GetString(w[0]);
    v = Tcl_GetString(w[1]);
    return true;
}

void set_sensor(Manager& m, const Agent& from, const std::string& p, const std::string& v) {
    for (Agent* s : m.on_link(from.link.get())) {
        if (s->role == Role::sensor && s->proposition == p) s->value = v;
    }
}

// "a b c" for the words w[from..to), as a Tcl list.
std::string words(Tcl_Obj* const w[], int from, int to) {
    Tcl_Obj* l = Tcl_NewListObj(to - from, w + from);
    Tcl_IncrRefCount(l);
    std::string out = Tcl_GetString(l);
    Tcl_DecrRefCount(l);
    return out;
}

// A registry setting: what a later one replaces (its key; empty for a command that sets
// nothing), and whether it only undoes one (an agent enabled, spreading stopped: what a new
// registry does anyway).
struct Setting {
    std::string key;
    bool undo = false;
};

Setting setting_of(const std::string& what, Tcl_Obj* const w[], int n) {
    const bool undo = what == "ASNR-stop-spreading" || what == "ASNR-enable";
    if (what == "ASNR-set" && n == 3) return {"set " + words(w, 1, 2), undo};
    if ((what == "ASNR-start-spreading" && n <= 2) || (what == "ASNR-stop-spreading" && n == 1))
        return {"spreading", undo};
    if ((what == "ASNR-disable" || what == "ASNR-enable") && n == 2) return {"disabled " + words(w, 1, 2), undo};
    if (what == "ASNR-set-weight" && n == 4) return {"weight " + words(w, 1, 3), undo};
    if (what == "ASNR-add-follower" && (n == 3 || n == 4)) return {"follower " + words(w, 1, 3), undo};
    return {};
}

}  // namespace

namespace {

// One command of what was sent, its words already known; true for an ASNR-unregister.
bool note_command(Manager& m, Agent& from, Tcl_Obj* const w[], int n, const std::string& text) {
    const std::string what = Tcl_GetString(w[0]);
    std::string p;
    std::string v;
    if (what == "ASNR-unregister" && n == 1) return true;
    if (what == "ASNR-update-sensor-value" && n == 3) {
        set_sensor(m, from, Tcl_GetString(w[1]), Tcl_GetString(w[2]));
    } else if ((what == "ASNR-update-sensor-value" && n == 2) || what == "ASNR-update-sensors-values") {
        for (int i = 1; i < n; ++i) {
            if (pair_of(w[i], p, v)) set_sensor(m, from, p, v);
        }
    } else if (what == "ASNR-update-goal-value" && n == 2 && from.role == Role::goal) {
        from.value = Tcl_GetString(w[1]);
        from.withdrawn = false;
    } else if (what == "ASNR-withdraw-goal" && n == 1 && from.role == Role::goal) {
        from.withdrawn = true;
    } else if (what == "ASNR-subscribe-ticks" && n == 1) {
        from.ticks = true;
    } else if (what == "ASNR-unsubscribe-ticks" && n == 1) {
        from.ticks = false;
    } else if (const Setting s = setting_of(what, w, n); !s.key.empty()) {
        // As it was written: the registry evaluates it again as it did the first time.
        m.remember_setting(from, s.key, s.undo ? std::string() : text);
    }
    return false;
}

// Calls fn(words, n, text) for each command of the script, split as Tcl would, whose words are
// all literal (one with a substitution is the registry's evaluation, which asna cannot know);
// true when one of the calls returned true.
template <typename Fn>
bool each_literal_command(Tcl_Obj* script, Fn fn) {
    bool any = false;
    int size = 0;
    const char* p = Tcl_GetStringFromObj(script, &size);
    const char* end = p + size;
    while (p < end) {
        Tcl_Parse parse;
        if (Tcl_ParseCommand(nullptr, p, static_cast<int>(end - p), 0, &parse) != TCL_OK) return any;
        std::vector<Tcl_Obj*> words;
        bool literal = true;
        const Tcl_Token* t = parse.tokenPtr;
        for (int i = 0; i < parse.numWords && literal; ++i, t += t->numComponents + 1) {
            literal = t->type == TCL_TOKEN_SIMPLE_WORD;
            if (!literal) break;
            words.push_back(Tcl_NewStringObj(t[1].start, t[1].size));
            Tcl_IncrRefCount(words.back());
        }
        if (literal && !words.empty()) {
            std::string text(parse.commandStart, static_cast<std::size_t>(parse.commandSize));
            while (!text.empty() && std::strchr(" \t\r\n;", text.back()) != nullptr) text.pop_back();
            any = fn(words.data(), static_cast<int>(words.size()), text) || any;
        }
        for (Tcl_Obj* o : words) Tcl_DecrRefCount(o);
        p = parse.commandStart + parse.commandSize;
        Tcl_FreeParse(&parse);
    }
    return any;
}

}  // namespace

bool note_sent(Manager& m, Agent& from, Tcl_Obj* script) {
    return each_literal_command(script, [&](Tcl_Obj* const w[], int n, const std::string& text) {
        return note_command(m, from, w, n, text);
    });
}

bool unregisters(Tcl_Obj* script) {
    return each_literal_command(script, [](Tcl_Obj* const w[], int n, const std::string&) {
        return n == 1 && std::string_view(Tcl_GetString(w[0])) == "ASNR-unregister";
    });
}

}  // namespace asna
