// Bad command lines of the scripts are refused with status 2 and the reason,
// before the script does anything. Each script runs from a copy of
// scripts/ in a fresh folder, where the scripts it goes on to run
// (scripts/build, scripts/setup) are stand-ins that exit with status 99:
// a command line a script wrongly accepts shows as 99, and builds nothing.
#include <catch2/catch.hpp>

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

struct Copy {
  fs::path top;
  explicit Copy(const std::string& script) {
    std::string tmpl = (fs::temp_directory_path() / "asn-scripts-").string() + std::string(6, 'X');
    top = mkdtemp(tmpl.data());
    fs::create_directories(top / "scripts");
    for (const char* next : {"build", "setup"}) {
      std::ofstream(top / "scripts" / next) << "#!/bin/sh\nexit 99\n";
      fs::permissions(top / "scripts" / next, fs::perms::owner_all);
    }
    fs::copy_file(fs::path(ASN_SOURCE_DIR) / "scripts" / script, top / "scripts" / script,
                  fs::copy_options::overwrite_existing);
  }
  ~Copy() {
    std::error_code ec;
    fs::remove_all(top, ec);
  }
  std::string path(const std::string& script) const { return (top / "scripts" / script).string(); }
};

}  // namespace

TEST_CASE("the scripts refuse arguments they do not take, with status 2 and the reason") {
  struct Case {
    std::string script;
    std::vector<std::string> args;
    std::string message;
  };
  for (const Case& c : std::vector<Case>{
           {"demo", {"--bogus"}, "demo: unknown argument --bogus"},
           {"demo", {"dude-take1"}, "demo: unknown argument dude-take1"},
           // The usage line once promised --quiet; setup has no options.
           {"setup", {"--quiet"}, "setup: unknown argument --quiet"},
           {"fuzz", {"soon"}, "fuzz: SECONDS-PER-TARGET must be a whole number above 0, not 'soon'"},
           {"fuzz", {"0"}, "fuzz: SECONDS-PER-TARGET must be a whole number above 0, not '0'"},
           // libFuzzer reads 00 as 0, which is no time limit at all.
           {"fuzz", {"00"}, "fuzz: SECONDS-PER-TARGET must be a whole number above 0, not '00'"},
           {"fuzz", {"-5"}, "fuzz: SECONDS-PER-TARGET must be a whole number above 0, not '-5'"},
           {"fuzz", {"10", "20"}, "fuzz: one argument at most"}}) {
    Copy copy(c.script);
    std::vector<std::string> argv{"/bin/bash", copy.path(c.script)};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    std::string err, out;
    int status = asn::test::run_to_completion(argv, &err, &out);
    INFO(c.script << " " << (c.args.empty() ? "" : c.args[0]) << ": " << err);
    CHECK(status == 2);
    CHECK(err.find(c.message) == 0);
    CHECK(out.empty());
  }
}

TEST_CASE("the scripts' --help is answered without running anything") {
  for (const char* script : {"demo", "setup", "fuzz"}) {
    Copy copy(script);
    std::string out;
    INFO(script);
    CHECK(asn::test::run_to_completion({"/bin/bash", copy.path(script), "--help"}, nullptr, &out) == 0);
    CHECK(out.find("scripts/") != std::string::npos);
  }
}

TEST_CASE("scripts/asn-log before a build says to build first") {
  Copy copy("asn-log");  // a fresh folder: no build/ beside scripts/
  std::string err, out;
  CHECK(asn::test::run_to_completion({"/bin/bash", copy.path("asn-log"), "summary", "dude"}, &err, &out) == 1);
  CHECK_THAT(err, Catch::Contains("is not built yet: run scripts/build first"));
  CHECK(out.empty());
}

// The scenarios' mains: asna runs them from scripts/ as they are. Wrong arguments (the port and
// host swapped, since dtrt.tcl takes host first and the others port first) are status 2 with
// the usage before any agent is made, not a Tcl error from the first agent with status 1.
TEST_CASE("the scenario scripts answer --help and refuse wrong arguments with status 2") {
  const std::string asna = std::string(ASN_BIN_DIR) + "/asna";
  const std::string scripts = std::string(ASN_SOURCE_DIR) + "/scripts/";
  struct Case {
    std::string script, order;
    bool host_first;
  };
  for (const Case& c : std::vector<Case>{{"dude-take1.tcl", "?port host registry?", false},
                                         {"dude-take2.tcl", "?port host registry?", false},
                                         {"dude-take3.tcl", "?port host registry?", false},
                                         {"cat-step.tcl", "?port machine registry?", false},
                                         {"dtrt.tcl", "?host port registry?", true}}) {
    INFO(c.script);
    const std::string usage = "usage: asna " + scripts + c.script + " " + c.order;
    std::string err, out;
    CHECK(asn::test::run_to_completion({asna, scripts + c.script, "--help"}, &err, &out) == 0);
    CHECK(out == usage + "\n");
    CHECK(err.empty());

    // The words in the other order: the port is "127.0.0.1".
    std::vector<std::string> swapped = {asna, scripts + c.script, "127.0.0.1", "9", "nosuch-run"};
    if (c.host_first) swapped = {asna, scripts + c.script, "9", "127.0.0.1", "nosuch-run"};
    CHECK(asn::test::run_to_completion(swapped, &err, &out) == 2);
    CHECK(err == scripts + c.script + ": the port must be a number from 1 to 65535, not \"127.0.0.1\"\n" +
                     usage + "\n");
    CHECK(out.empty());

    CHECK(asn::test::run_to_completion({asna, scripts + c.script, "1", "2"}, &err, &out) == 2);
    CHECK(err == usage + "\n");
  }
}
