// asna's command line, parsed.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "options.hpp"

namespace {

asna::Options parse(std::vector<std::string> args) {
    args.insert(args.begin(), "asna");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return asna::parse_options(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

using Action = asna::Options::Action;
using Args = std::vector<std::string>;

TEST_CASE("no arguments: the console") {
    const auto o = parse({});
    CHECK(o.action == Action::run);
    CHECK(o.file.empty());
    CHECK_FALSE(o.interactive);
}

TEST_CASE("FILE and its arguments, including ones that look like options") {
    const auto o = parse({"s.tcl", "a", "-i", "--help"});
    CHECK(o.action == Action::run);
    CHECK(o.file == "s.tcl");
    CHECK(o.args == Args{"a", "-i", "--help"});
    CHECK_FALSE(o.interactive);
}

TEST_CASE("the -i option, and -- before a FILE named like an option") {
    const auto i = parse({"-i", "s.tcl", "x"});
    CHECK(i.interactive);
    CHECK(i.file == "s.tcl");
    CHECK(i.args == Args{"x"});
    const auto dash = parse({"--", "-odd.tcl"});
    CHECK(dash.action == Action::run);
    CHECK(dash.file == "-odd.tcl");
}

TEST_CASE("the help and version options") {
    CHECK(parse({"--help"}).action == Action::help);
    CHECK(parse({"-h"}).action == Action::help);
    CHECK(parse({"--version"}).action == Action::version);
    CHECK(parse({"--version", "--help"}).action == Action::help);
    const auto extra = parse({"--version", "extra"});
    CHECK(extra.action == Action::bad);
    CHECK(extra.error == "unexpected argument 'extra' after --version");
    CHECK(parse({"--help", "s.tcl"}).action == Action::bad);
}

TEST_CASE("bad command lines name what is wrong") {
    const auto unknown = parse({"-x"});
    CHECK(unknown.action == Action::bad);
    CHECK(unknown.error == "unknown option '-x'");
    for (const Args& args : {Args{"-i"}, Args{"-i", "--"}}) {
        const auto lone = parse(args);
        CHECK(lone.action == Action::bad);
        CHECK(lone.error == "option -i needs a FILE");
    }
}
