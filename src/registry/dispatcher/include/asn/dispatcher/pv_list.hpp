// Condition/add/delete lists in every form asna accepts: {{p v} {p v}},
// the thesis' extra-wrapped {{{p v} {p v}}} ({{{}}} for none), and a
// single bare pair {p v}.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "asn/network/network.hpp"

struct Tcl_Interp;
struct Tcl_Obj;

namespace asn::reg {

// Parses `list` into pairs. On failure returns false and sets err to a
// sentence naming the list (`what`, e.g. "condition list") and the element.
bool parse_pv_list(Tcl_Interp* interp, Tcl_Obj* list, std::string_view what, asn::net::PvList& out,
                   std::string& err);

// One {proposition value} pair given as one word or as two words.
bool parse_pv_pair(Tcl_Interp* interp, Tcl_Obj* pair, asn::net::PvPair& out, std::string& err);

// Names that enter the network (skill names, propositions, values) are
// single printable words of at most kMaxNameLength bytes: they appear in
// Tcl lists, log lines and <angle brackets>, and a space, brace, bracket,
// quote, backslash or control character would break every one of those.
// On failure err names `what` (e.g. "skill name") and shows the word.
inline constexpr std::size_t kMaxNameLength = 256;
bool check_name(std::string_view word, std::string_view what, std::string& err);
// Text the registry evaluates, logs and writes into JSON: UTF-8 (no
// overlong forms, surrogates or bytes past U+10FFFF) without a NUL byte.
// On failure err says what is wrong and where, as a predicate of the
// text ("holds a NUL byte at byte 3", "is not UTF-8 text: byte 0xff ...").
bool check_text(std::string_view text, std::string& err);
// A word as an error shows it: whole up to kMaxNameLength bytes, else (it
// names nothing) its first 40 bytes and its size, "xxxx... (1048576 bytes)".
std::string named(std::string_view word);
// check_name() for every proposition and value in a parsed list.
bool check_names(const asn::net::PvList& list, std::string_view what, std::string& err);

}  // namespace asn::reg
