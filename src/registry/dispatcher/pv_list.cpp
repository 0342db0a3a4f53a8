#include "asn/dispatcher/pv_list.hpp"

#include <tcl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace asn::reg {

namespace {

// A {proposition value} pair: exactly two words, neither empty.
bool is_pair(Tcl_Interp* interp, Tcl_Obj* obj, asn::net::PvPair* out) {
  int n = 0;
  Tcl_Obj** v = nullptr;
  if (Tcl_ListObjGetElements(interp, obj, &n, &v) != TCL_OK) {
    Tcl_ResetResult(interp);
    return false;
  }
  if (n != 2) return false;
  if (out) *out = {Tcl_GetString(v[0]), Tcl_GetString(v[1])};
  return true;
}

// One word: a list element that is itself, with nothing Tcl would split.
bool is_word(Tcl_Obj* obj) {
  int n = 0;
  Tcl_Obj** v = nullptr;
  return Tcl_ListObjGetElements(nullptr, obj, &n, &v) == TCL_OK && n == 1 &&
         std::strcmp(Tcl_GetString(v[0]), Tcl_GetString(obj)) == 0;
}

bool is_word_pair(Tcl_Obj* obj) {
  int n = 0;
  Tcl_Obj** v = nullptr;
  return Tcl_ListObjGetElements(nullptr, obj, &n, &v) == TCL_OK && n == 2 && is_word(v[0]) && is_word(v[1]);
}

// The code point of the UTF-8 character at w[i] (which must be valid UTF-8
// text) and its length in bytes.
unsigned code_point(std::string_view w, std::size_t i, std::size_t& len) {
  const auto c = static_cast<unsigned char>(w[i]);
  len = c < 0x80 ? 1 : c < 0xe0 ? 2 : c < 0xf0 ? 3 : 4;
  unsigned cp = len == 1 ? c : c & (0x7fu >> len);
  for (std::size_t k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(w[i + k]) & 0x3fu);
  return cp;
}

// Past ASCII, the characters a name may not hold either: the C1 controls
// (U+0085 is a line break to some readers) and Unicode's other spaces
// (U+00A0, the line and paragraph separators, ...), which look like a
// blank in every log and cannot be told from one another.
bool space_or_control(unsigned cp) {
  return (cp >= 0x80 && cp <= 0x9f) || cp == 0xa0 || cp == 0x1680 || (cp >= 0x2000 && cp <= 0x200a) ||
         cp == 0x2028 || cp == 0x2029 || cp == 0x202f || cp == 0x205f || cp == 0x3000;
}

// The word as it can be shown in an error: control bytes escaped (and every
// byte past ASCII, if it is not UTF-8; the characters space_or_control()
// names as \u00a0 and the like, if it is), cut short at a character's start.
std::string shown(std::string_view w) {
  std::string ignored;
  const bool utf8 = check_text(w, ignored);
  std::size_t cut = std::min<std::size_t>(w.size(), 40);
  while (utf8 && cut < w.size() && (static_cast<unsigned char>(w[cut]) & 0xc0) == 0x80) --cut;
  std::string out;
  for (std::size_t i = 0; i < cut;) {
    const auto c = static_cast<unsigned char>(w[i]);
    std::size_t len = 1;
    const unsigned cp = utf8 ? code_point(w, i, len) : c;
    char b[16];
    if (c < 0x20 || c == 0x7f || (!utf8 && c >= 0x80)) {
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else if (utf8 && space_or_control(cp)) {
      std::snprintf(b, sizeof b, "\\u%04x", cp);
      out += b;
    } else {
      out.append(w.substr(i, len));
    }
    i += len;
  }
  if (w.size() > 40) out += "... (" + std::to_string(w.size()) + " bytes)";
  return out;
}

}  // namespace

bool check_text(std::string_view text, std::string& err) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    std::size_t len = 1;
    unsigned cp = c;
    if (c == 0) {
      err = "holds a NUL byte at byte " + std::to_string(i);
      return false;
    }
    if (c >= 0x80) {
      len = c >= 0xf8 ? 0 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc0 ? 2 : 0;
      bool ok = len > 0 && i + len <= n;
      if (ok) cp = c & (0x7fu >> len);
      for (std::size_t k = 1; ok && k < len; ++k) {
        ok = (p[i + k] & 0xc0) == 0x80;
        cp = (cp << 6) | (p[i + k] & 0x3fu);
      }
      static const unsigned kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
      if (ok) ok = cp >= kLeast[len] && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff);
      if (!ok) {
        char b[8];
        std::snprintf(b, sizeof b, "0x%02x", c);
        err = std::string("is not UTF-8 text: byte ") + b + " at byte " + std::to_string(i) +
              (cp == 0 && len == 2 ? " (a NUL byte written as two)" : "");
        return false;
      }
    }
    i += len;
  }
  return true;
}

std::string named(std::string_view word) {
  return word.size() <= kMaxNameLength ? std::string(word) : shown(word);
}

bool check_name(std::string_view word, std::string_view what, std::string& err) {
  const char* why = nullptr;
  std::string bad;
  if (word.empty()) why = "is empty";
  else if (!check_text(word, bad)) why = "is not UTF-8 text";
  else if (word.size() > kMaxNameLength) why = "is longer than 256 bytes";
  for (std::size_t i = 0, len = 1; !why && i < word.size(); i += len) {
    const auto c = static_cast<unsigned char>(word[i]);
    const unsigned cp = code_point(word, i, len);
    if (c <= 0x20 || c == 0x7f || space_or_control(cp)) why = "contains a space or a control character";
    else if (std::strchr("{}[]\"\\", c)) why = "contains a brace, bracket, quote or backslash";
  }
  if (!why) return true;
  err = std::string(what) + " \"" + shown(word) + "\" " + why +
        ": names are single words of printable characters";
  return false;
}

bool check_names(const asn::net::PvList& list, std::string_view what, std::string& err) {
  for (const auto& p : list) {
    if (!check_name(p.proposition, "proposition in the " + std::string(what), err) ||
        !check_name(p.value, "value in the " + std::string(what), err))
      return false;
  }
  return true;
}

bool parse_pv_pair(Tcl_Interp* interp, Tcl_Obj* pair, asn::net::PvPair& out, std::string& err) {
  if (is_pair(interp, pair, &out)) return true;
  err = "expected a {proposition value} pair, got \"" + named(Tcl_GetString(pair)) + "\"";
  return false;
}

bool parse_pv_list(Tcl_Interp* interp, Tcl_Obj* list, std::string_view what, asn::net::PvList& out,
                   std::string& err) {
  int n = 0;
  Tcl_Obj** v = nullptr;
  if (Tcl_ListObjGetElements(interp, list, &n, &v) != TCL_OK) {
    err = "malformed " + std::string(what) + " \"" + named(Tcl_GetString(list)) +
          "\": " + Tcl_GetStringResult(interp);
    Tcl_ResetResult(interp);
    return false;
  }
  // The shapes asna accepts too: a list of pairs, the same wrapped in
  // braces once or more (the thesis' {{{p v} {p v}}}, and {{{}}} for none),
  // or one bare pair {p v}. Shapes are told by pairs of single words; the
  // words themselves are checked later (check_names), with the reason.
  // Each level is parsed once: the bound keeps a hostile nesting cheap.
  constexpr int kMaxWrapping = 64;
  Tcl_Obj* cur = list;
  for (int depth = 0; depth < kMaxWrapping; ++depth) {
    int m = 0;
    Tcl_Obj** w = nullptr;
    if (Tcl_ListObjGetElements(interp, cur, &m, &w) != TCL_OK) {
      Tcl_ResetResult(interp);
      break;
    }
    bool pairs = true;
    for (int i = 0; i < m && pairs; ++i) pairs = is_word_pair(w[i]);
    if (pairs) {
      n = m;
      v = w;
      break;
    }
    if (is_word_pair(cur)) {
      n = 1;
      v = &cur;
      break;
    }
    if (m != 1) break;
    cur = w[0];
  }
  out.clear();
  for (int i = 0; i < n; ++i) {
    asn::net::PvPair p;
    if (!is_pair(interp, v[i], &p)) {
      err = "malformed " + std::string(what) + " \"" + named(Tcl_GetString(list)) + "\": element " +
            std::to_string(i + 1) + " \"" + named(Tcl_GetString(v[i])) +
            "\" is not a {proposition value} pair";
      return false;
    }
    out.push_back(std::move(p));
  }
  return true;
}

}  // namespace asn::reg
