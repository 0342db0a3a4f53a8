// The role interpreters' sandbox, in a real Tcl.
#include <catch2/catch.hpp>

#include <tcl.h>

#include "../../../src/registry/dispatcher/safe_interp.hpp"

using asn::reg::eval_bounded;

namespace {

struct Interps {
  Tcl_Interp* master;
  Tcl_Interp* child;
  Interps() {
    Tcl_FindExecutable(nullptr);
    master = Tcl_CreateInterp();
    child = asn::reg::make_safe_interp(master, "c");
  }
  ~Interps() { Tcl_DeleteInterp(master); }
  std::string eval(const std::string& s, bool* ok = nullptr) {
    std::string out;
    bool r = eval_bounded(child, s, 0.5, out);
    if (ok) *ok = r;
    return out;
  }
};

}  // namespace

TEST_CASE("pure value commands work") {
  Interps t;
  bool ok = false;
  CHECK(t.eval("lindex [list a b c] 1", &ok) == "b");
  CHECK(ok);
  CHECK(t.eval("expr {2 * 21}") == "42");
  CHECK(t.eval("dict get [dict create k v] k") == "v");
  CHECK(t.eval("format %05.1f 3.14159") == "003.1");
  CHECK(t.eval("string toupper abc") == "ABC");
  CHECK(t.eval("set x 1; incr x; set x") == "2");
}

TEST_CASE("nothing reaches the outside world or outlives a message") {
  Interps t;
  for (const char* cmd : {"exec ls", "open /etc/passwd", "source /etc/passwd", "proc p {} {}",
                          "rename list {}", "namespace eval x {}", "trace add variable x write y",
                          "interp create y", "after 10", "vwait x", "update", "info script",
                          "clock seconds", "puts hi", "file exists /", "glob *",
                          "::tcl::info::script", "oo::class create C", "uplevel 1 {set x 1}",
                          "global x", "expr {rand()}", "string repeat x 10"}) {
    bool ok = true;
    std::string out = t.eval(cmd, &ok);
    INFO(cmd << " -> " << out);
    CHECK_FALSE(ok);
  }
  bool ok = true;
  t.eval("set secret 42; set ::tcl::hidden 1", &ok);
  CHECK(ok);
  t.eval("set secret", &ok);
  CHECK_FALSE(ok);
  t.eval("set ::tcl::hidden", &ok);
  CHECK_FALSE(ok);
}

TEST_CASE("a runaway script is stopped by the time limit and the next one runs") {
  Interps t;
  bool ok = true;
  CHECK(t.eval("while 1 {}", &ok).find("time limit") != std::string::npos);
  CHECK_FALSE(ok);
  CHECK(t.eval("list fine", &ok) == "fine");
  CHECK(ok);
}
