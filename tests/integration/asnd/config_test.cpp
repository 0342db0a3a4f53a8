// The pieces of asnd that need no process: names, the config format,
// template expansion, request splitting.
#include <catch2/catch.hpp>

#include "asnd/config.hpp"
#include "asnd/names.hpp"
#include "asnd/request.hpp"

using namespace asnd;

TEST_CASE("registry names are plain identifiers") {
  std::string why;
  for (const char* ok : {"dtrt", "cat", "dude-take_3.v2", "A", "9lives"}) CHECK(valid_registry_name(ok, why));
  CHECK(valid_registry_name(std::string(64, 'x'), why));
  CHECK_FALSE(valid_registry_name(std::string(65, 'x'), why));
  CHECK(why == "a registry name has at most 64 characters, this one 65");
  CHECK_FALSE(valid_registry_name("", why));
  CHECK(why == "a registry name cannot be empty");
  CHECK_FALSE(valid_registry_name("-x", why));
  CHECK(why == "a registry name cannot start with '-'");
  CHECK_FALSE(valid_registry_name(".x", why));
  for (const char* bad : {"a b", "a/b", "a;b", "$x", "[x]", "caf\xc3\xa9", "x\n"}) {
    INFO(bad);
    CHECK_FALSE(valid_registry_name(bad, why));
  }
}

TEST_CASE("printable escapes control bytes and shortens long text") {
  CHECK(printable("ok") == "ok");
  CHECK(printable(std::string("a\0b\n", 4)) == "a\\x00b\\x0a");
  CHECK(printable(std::string(300, 'z'), 10) == std::string(10, 'z') + "...");
}

TEST_CASE("the config file places registries and gives templates per host") {
  Config c;
  std::string err;
  REQUIRE(parse_config("# comment\n"
                       "\n"
                       "registry dude-* on farm   # trailing comment\n"
                       "registry dude-local on local\n"
                       "registry cat on zoo\n"
                       "spawn farm ssh -o \"ProxyJump gate\" {host} asnr --name={name} --daemon {daemon}\n"
                       "spawn * rsh {host} asnr {name}\n"
                       "advertise studio.example.org\n",
                       "t.conf", c, err));
  CHECK(c.host_for("dude-1") == "farm");
  CHECK(c.host_for("dude-local") == "farm");  // the first matching line wins
  CHECK(c.host_for("cat") == "zoo");
  CHECK(c.host_for("dog") == "local");
  CHECK(c.advertise == "studio.example.org");
  auto farm = c.template_for("farm");
  REQUIRE(farm.size() == 8);
  CHECK(farm[2] == "ProxyJump gate");
  CHECK(c.template_for("zoo") == std::vector<std::string>{"rsh", "{host}", "asnr", "{name}"});
  CHECK(c.template_for("local").empty());

  SpawnVars v;
  v.name = "dude-1";
  v.host = "farm";
  v.daemon = "studio:9500";
  auto argv = expand_template(farm, v);
  CHECK(argv == std::vector<std::string>{"ssh", "-o", "ProxyJump gate", "farm", "asnr", "--name=dude-1", "--daemon",
                                         "studio:9500"});

  Config empty;
  CHECK(empty.template_for("anywhere") == default_remote_template());
  v.secret_file = "/etc/asn/secret";
  CHECK(expand_template(default_remote_template(), v) ==
        std::vector<std::string>{"ssh", "farm", "asnr", "--name", "dude-1", "--daemon", "studio:9500", "--listen",
                                 "0.0.0.0:0", "--secret-file", "/etc/asn/secret"});
  // Which template passes {secret-file}: the default one, for hosts without a spawn line of their own.
  CHECK(empty.host_passing_secret_file().empty());
  CHECK(c.host_passing_secret_file().empty());  // zoo takes "spawn *"
  Config zoo;
  REQUIRE(parse_config("registry cat on zoo\n", "z.conf", zoo, err));
  CHECK(zoo.host_passing_secret_file() == "zoo");
  REQUIRE(parse_config("spawn local {asnr} --secret-file={secret-file}\n", "l.conf", zoo, err));
  CHECK(zoo.host_passing_secret_file() == "local");
}

TEST_CASE("config errors name the file, the line and what is wrong") {
  struct Case {
    const char* text;
    const char* message;
  };
  for (const Case& k : {Case{"registry x at y\n", "c:1: expected \"registry PATTERN on HOST\""},
                        Case{"\n\nspawn farm\n", "c:3: expected \"spawn HOST COMMAND ARG...\""},
                        Case{"spawn farm ssh {host} {nmae}\n", "c:1: unknown placeholder {nmae}"},
                        Case{"spawn farm ssh {host\n", "c:1: unmatched '{'"},
                        Case{"spawn farm ssh\nspawn farm rsh\n", "c:2: a second spawn line for host farm"},
                        Case{"spawn farm \"ssh\n", "c:1: unmatched double quote"},
                        Case{"registry x on -oops\n", "c:1: bad host \"-oops\""},
                        Case{"listen 1.2.3.4\n", "c:1: unknown directive \"listen\""},
                        Case{"advertise\n", "c:1: expected \"advertise HOST\""}}) {
    Config c;
    std::string err;
    INFO(k.text);
    CHECK_FALSE(parse_config(k.text, "c", c, err));
    CHECK(err.find(k.message) == 0);
  }
}

TEST_CASE("requests split as Tcl lists, never evaluated") {
  std::vector<std::string> w;
  std::string err;
  REQUIRE(split_request("ASND-registry-info  {my dude}", w, err));
  CHECK(w == std::vector<std::string>{"ASND-registry-info", "my dude"});
  REQUIRE(split_request("ASND-registry-info [exec rm -rf /] $env(HOME)", w, err));
  CHECK(w == std::vector<std::string>{"ASND-registry-info", "[exec", "rm", "-rf", "/]", "$env(HOME)"});
  CHECK_FALSE(split_request("ASND-registry-info {x", w, err));
  CHECK(err == "a request must be a Tcl command: unmatched open brace in list");
  CHECK_FALSE(split_request("   ", w, err));
  CHECK(err == "empty request");
  CHECK(merge_list({"a b", "c", ""}) == "{a b} c {}");
}
