// What Tab offers, computed against a real interpreter.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "asna/completion.hpp"
#include "interp.hpp"

using Words = std::vector<std::string>;

TEST_CASE("command names complete where a command starts, not in argument positions") {
    Interp interp;
    REQUIRE(interp.eval("proc zebra-frobnicate {} {}; proc zebra-fret {} {}") == TCL_OK);
    for (const char* before : {"", "  ", "set x 1; ", "puts [", "if 1 {"}) {
        const auto c = asna::complete_word(interp.tcl, before, "zebra-fr");
        CHECK(c.words == Words{"zebra-fret", "zebra-frobnicate"});
        CHECK_FALSE(c.files);
    }
    const auto arg = asna::complete_word(interp.tcl, "puts ", "zebra-fr");
    CHECK(arg.words.empty());
    CHECK(arg.files);  // nothing matched: file names
}

TEST_CASE("qualified command names complete in the form they were typed") {
    Interp interp;
    CHECK(asna::complete_word(interp.tcl, "", "asna::err").words == Words{"asna::errorinfo"});
    CHECK(asna::complete_word(interp.tcl, "", "::asna::err").words == Words{"::asna::errorinfo"});
}

TEST_CASE("words from C++ sources and from ::asna::completions complete anywhere") {
    Interp interp;
    asna::Completion::add_source([] { return Words{"handle-7", "handle-8", "other"}; });
    REQUIRE(interp.eval("lappend ::asna::completions handle-tcl") == TCL_OK);
    const auto c = asna::complete_word(interp.tcl, "ASNA-send ", "handle-");
    CHECK(c.words == Words{"handle-7", "handle-8", "handle-tcl"});
    CHECK(asna::complete_word(interp.tcl, "", "handle-t").words == Words{"handle-tcl"});
}

TEST_CASE("a ::asna::completions value that is not a list offers nothing and harms nothing") {
    Interp interp;
    REQUIRE(interp.eval("set ::asna::completions \"{unbalanced\"") == TCL_OK);
    const auto c = asna::complete_word(interp.tcl, "puts ", "unbal");
    CHECK(c.words.empty());
    CHECK(c.files);
}

TEST_CASE("variables complete after $, file names for paths") {
    Interp interp;
    REQUIRE(interp.eval("set ::quux 1; set ::quuz 2") == TCL_OK);
    CHECK(asna::complete_word(interp.tcl, "puts $", "quu").words == Words{"quux", "quuz"});
    for (const char* path : {"./sc", "~/x", "/usr/lo", "scripts/de"}) {
        const auto c = asna::complete_word(interp.tcl, "source ", path);
        CHECK(c.files);
        CHECK(c.words.empty());
    }
}

TEST_CASE("completing leaves the interpreter's result and errorInfo alone") {
    Interp interp;
    REQUIRE(interp.eval("catch {error kept}; set ::r keep") == TCL_OK);
    asna::complete_word(interp.tcl, "", "s");
    asna::complete_word(interp.tcl, "puts $", "r");
    CHECK(interp.result() == "keep");
    CHECK(std::string(Tcl_GetVar2(interp.tcl, "errorInfo", nullptr, TCL_GLOBAL_ONLY)).find("kept") == 0);
}
