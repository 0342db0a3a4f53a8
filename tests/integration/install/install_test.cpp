// The install tree: `cmake --install` into a prefix of the test's own, and the installed
// programs working from there, with nothing of the build folder named.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "harness.hpp"
#include "support/env_var.hpp"
#include "support/process.hpp"

using asn::test::EnvVar;
using asn::test::run_to_completion;

namespace {

bool executable(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

bool regular(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

TEST_CASE("cmake --install lays out the programs, the scenario scripts and the docs") {
  asnd_test::TempDir dir;
  const std::string prefix = dir.path + "/prefix";
  std::string err, out;
  REQUIRE(run_to_completion({ASN_CMAKE, "--install", ASN_BUILD_DIR, "--prefix", prefix}, &err, &out) == 0);
  for (const char* program : {"asnd", "asnr", "asna", "asn-log"}) {
    INFO(program);
    CHECK(executable(prefix + "/bin/" + program));
  }
  for (const char* script : {"world.tcl", "dude-take1.tcl", "dude-take2.tcl", "dude-take3.tcl", "cat-step.tcl", "dtrt.tcl"}) {
    INFO(script);
    CHECK(regular(prefix + "/share/build-a-dude/scripts/" + script));
  }
  CHECK(regular(prefix + "/share/doc/build-a-dude/README.md"));
  CHECK(regular(prefix + "/share/doc/build-a-dude/docs/asna.md"));
}

TEST_CASE("the installed asnd spawns the installed asnr, and asna runs an installed scenario") {
  asnd_test::TempDir dir;
  const std::string prefix = dir.path + "/prefix";
  std::string err, out;
  REQUIRE(run_to_completion({ASN_CMAKE, "--install", ASN_BUILD_DIR, "--prefix", prefix}, &err, &out) == 0);

  // No --asnr: the installed asnd finds the asnr beside it.
  asnd_test::Asnd d({}, asnd_test::Registries::beside, prefix + "/bin/asnd");
  EnvVar daemon("ASN_DAEMON", d.address.c_str());
  EnvVar logs("ASN_LOG_DIR", d.logs.c_str());
  const int status =
      run_to_completion({prefix + "/bin/asna", prefix + "/share/build-a-dude/scripts/dude-take1.tcl"}, &err, &out);
  INFO(err << out << d.log());
  CHECK(status == 0);
  CHECK_THAT(out, Catch::Contains("door-is-open T after"));
  const std::vector<asnd_test::Spawn> spawns = d.spawns("dude-take1");
  REQUIRE(spawns.size() == 1);
  CHECK(spawns[0].command.rfind(prefix + "/bin/asnr ", 0) == 0);

  CHECK(run_to_completion({prefix + "/bin/asn-log", "summary", "dude-take1"}, &err, &out) == 0);
  CHECK_THAT(out, Catch::Contains("open-door"));
}
