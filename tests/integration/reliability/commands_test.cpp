// Bad registry commands over a real connection: every one gets an error
// reply naming what was wrong, the registry keeps running, and the other
// agents (on another connection) are served as before.
#include <catch2/catch.hpp>

#include "rel.hpp"
#include "support/agent_client.hpp"

using asn::test::AgentClient;
using asn::test::Reply;

namespace {

struct Bad {
  std::uint32_t tag;
  std::string cmd;
  std::string says;
};

}  // namespace

TEST_CASE("bad names, numbers, lists and Tcl get error replies and hurt no other agent") {
  rel::Asnr reg;
  AgentClient other("127.0.0.1", reg.port);
  REQUIRE(other.request(10, "ASNR-register-sensor watched F").ok);
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor a F").ok);
  const std::string long_name(10000, 'n');
  const std::vector<Bad> cases = {
      // names
      {20, "ASNR-register-sensor {a b} T", "proposition \"a b\" contains a space"},
      {21, "ASNR-register-sensor \"a\nb\" T", "proposition \"a\\x0ab\" contains a space or a control character"},
      {22, "ASNR-register-sensor a\\{b T", "contains a brace"},
      {23, "ASNR-register-sensor " + long_name + " T", "(10000 bytes)\" is longer than 256 bytes"},
      {24, "ASNR-register-skill " + long_name + " {} {{g T}}", "skill name"},
      {25, "ASNR-register-skill {my skill} {} {{g T}}", "skill name \"my skill\" contains a space"},
      {26, "ASNR-register-skill s {{{a b} T}} {{g T}}", "proposition in the condition list \"a b\""},
      {27, "ASNR-register-goal g {T F}", "value \"T F\" contains a space"},
      {28, "ASNR-register-sensor {} T", "proposition \"\" is empty"},
      {0, "ASNR-register-sensor zero T", "frames from tag 0 come from the process itself, not an agent"},
      // bytes that are not UTF-8 text, a NUL in the message or in a Tcl escape
      {33, std::string("ASNR-register-sensor q\0x T", 26), "the message holds a NUL byte at byte 22: the registry takes UTF-8 text only"},
      {34, "ASNR-register-sensor \xff T", "the message is not UTF-8 text: byte 0xff at byte 21"},
      {35, "ASNR-register-sensor \xc0\x80 T", "byte 0xc0 at byte 21 (a NUL byte written as two)"},
      {36, "ASNR-register-sensor a\\x00b T", "proposition \"a\\xc0\\x80b\" is not UTF-8 text"},
      {37, "ASNR-register-sensor \xed\xa0\x80 T", "not UTF-8 text: byte 0xed"},
      {38, "ASNR-register-sensor \xf8\x88\x80\x80\x80 T", "not UTF-8 text: byte 0xf8"},
      // malformed lists
      {29, "ASNR-register-skill u \"{a\" {}", "malformed condition list \"{a\": unmatched open brace"},
      {30, "ASNR-register-skill u {{a T} {b}} {{c T}}", "element 2 \"b\" is not a {proposition value} pair"},
      {2, "ASNR-update-sensor-value {a}", "expected a {proposition value} pair, got \"a\""},
      // unknown propositions and names
      {1, "ASNR-update-sensor-value {nosuch T}", "no sensor measures \"nosuch\""},
      {1, "ASNR-amputate nosuch", "no skill, sensor or goal named <nosuch>"},
      {1, "ASNR-show-agent nosuch", "no skill, sensor or goal named \"nosuch\""},
      {1, "ASNR-add-follower a b", "no skill \"a\""},
      // numbers: huge, NaN, infinite, negative
      {1, "ASNR-set gamma NaN", "gamma: \"NaN\" is not a finite number"},
      {1, "ASNR-set phi inf", "phi: \"inf\" is not a finite number"},
      {1, "ASNR-set delta -inf", "delta: \"-inf\" is not a finite number"},
      {1, "ASNR-set gamma 1e400", "gamma: \"1e400\" is not a finite number"},
      // an underflow is not an infinity: say it is too small
      {1, "ASNR-set gamma 1e-400", "gamma: \"1e-400\" is too small to hold"},
      {1, "ASNR-set phi -1e-400", "phi: \"-1e-400\" is too small to hold"},
      {1, "ASNR-set phi +-1e-400", "phi: \"+-1e-400\" is not a finite number"},
      {1, "ASNR-set rate nan", "rate must be a number >= 0, not \"nan\""},
      {1, "ASNR-set rate 1e-300", "rate must be 0 or at least one step a day"},
      {1, "ASNR-set ping-interval inf", "ping-interval must be a number > 0"},
      {1, "ASNR-set ping-timeout 1e300", "ping-timeout must be from 0.001 seconds (a millisecond) to 86400 (a day)"},
      {1, "ASNR-set eval-time-limit 1e300", "eval-time-limit must be from 0.001 seconds"},
      {1, "ASNR-set eval-time-limit 1e-9", "eval-time-limit must be from 0.001 seconds"},
      {1, "ASNR-set ping-interval 1e-300", "ping-interval must be from 0.001 seconds"},
      {1, "ASNR-set gamma 1e308", "gamma must be at most 1e15, not 1e+308"},
      {1, "ASNR-set-weight sensor a 1e16", "weight must be a number from 0 to 1e15, not \"1e16\""},
      {1, "ASNR-set-weight sensor a -1", "weight must be a number from 0 to 1e15, not \"-1\""},
      {1, "ASNR-add-follower a b 1e16", "weight must be a number from 0 to 1e15, not \"1e16\""},
      // one sign only: "+-0" used to be taken for 0 and "+-5" for -5
      {1, "ASNR-set phi +-0", "phi: \"+-0\" is not a finite number"},
      {1, "ASNR-set rate +-0", "rate must be a number >= 0, not \"+-0\""},
      {1, "ASNR-set gamma +-5", "gamma: \"+-5\" is not a finite number"},
      {1, "ASNR-spread-for +-0", "steps must be a whole number >= 0, not \"+-0\""},
      {1, "ASNR-set-weight sensor a +-0", "weight must be a number from 0 to 1e15, not \"+-0\""},
      {1, "ASNR-set ping-misses -1", "ping-misses must be a whole number from 1 to 1000000, not \"-1\""},
      {1, "ASNR-set threads 0", "threads must be a whole number from 1 to 64, not \"0\""},
      {1, "ASNR-set log-flow-limit -3", "log-flow-limit must be a whole number from 0 (no limit) to 1000000000, not \"-3\""},
      {1, "ASNR-set theta -1", "theta must be > 0"},
      {1, "ASNR-set max-invocations -1", "max-invocations must be an integer >= 1"},
      {1, "ASNR-spread-for -1", "steps must be a whole number >= 0, not \"-1\""},
      {1, "ASNR-spread-for 1e3", "steps must be a whole number >= 0, not \"1e3\""},
      {1, "ASNR-spread-for 99999999999999999999999", "steps must be a whole number >= 0"},
      {1, "ASNR-start-spreading nan", "rate must be a number >= 0, not \"nan\""},
      {31, "ASNR-register-skill t {} {{g T}} -max-invocations -3", "-max-invocations must be a whole number >= 1"},
      {32, "ASNR-register-skill t {} {{g T}} -max-invocations 99999999999", "-max-invocations must be a whole number >= 1"},
      {1, "ASNR-set-weight goal {g T} nan", "weight must be a number from 0 to 1e15, not \"nan\""},
      // wrong argument counts
      {1, "ASNR-spread-for", "wrong # args"},
      {1, "ASNR-set gamma", "wrong # args"},
      // Tcl that reaches for the outside world, or never ends
      {1, "load libc.so.6", "invalid command name \"load\""},
      {1, "interp create x", "invalid command name \"interp\""},
      {1, "exec /bin/true", "invalid command name \"exec\""},
      {1, "open /etc/passwd", "invalid command name \"open\""},
      {1, "source /etc/passwd", "invalid command name \"source\""},
      {2, "socket localhost 9", "invalid command name \"socket\""},
      {1, "while 1 {}", "time limit"},
      {1, "set l {}; while 1 {lappend l [string length $l]}", "time limit"},
      {1, "[", "missing close-bracket (the message is not a complete Tcl command)"},
      {1, "\"", "missing \""},
      {1, "ASNR-register-skill u {{a T} {{g T}}", "missing close-brace (the message is not a complete Tcl command)"},
  };
  for (const Bad& k : cases) {
    Reply r = c.request(k.tag, k.cmd, std::chrono::seconds(60));
    INFO(k.cmd.substr(0, 80) << " -> " << r.text.substr(0, 200));
    CHECK_FALSE(r.ok);
    CHECK_FALSE(r.timed_out);
    CHECK(r.text.find(k.says) != std::string::npos);
    // The other connection's agent is served between every bad command.
    CHECK(other.request(10, "ASNR-update-sensor-value {watched T}").ok);
  }
  // Nothing half-registered: only the three agents that registered.
  Reply list = c.request(1, "llength [ASNR-list-agents]");
  CHECK(list.text == "3");
  CHECK(c.request(1, "ASNR-spread-for 3").text == "3");
}

TEST_CASE("ASNR-shutdown only from the daemon, control commands only from control agents, each agent acting as itself") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  REQUIRE(c.request(2, "ASNR-register-sensor a F").ok);
  REQUIRE(c.request(3, "ASNR-register-goal g T").ok);
  REQUIRE(c.request(4, "ASNR-register-skill s {{a T}} {{g T}}").ok);
  for (std::uint32_t tag : {1u, 2u, 3u, 4u, 99u}) {
    Reply r = c.request(tag, "ASNR-shutdown");
    INFO("tag " << tag << " -> " << r.text);
    CHECK_FALSE(r.ok);
    CHECK(r.text.find("invalid command name \"ASNR-shutdown\"") != std::string::npos);
  }
  for (std::uint32_t tag : {2u, 3u, 4u}) {
    for (const char* cmd : {"ASNR-info", "ASNR-set gamma 0.5", "ASNR-spread-for 1", "ASNR-start-spreading",
                            "ASNR-amputate s", "ASNR-disable s"}) {
      Reply r = c.request(tag, cmd);
      INFO("tag " << tag << ": " << cmd << " -> " << r.text);
      CHECK_FALSE(r.ok);
      CHECK(r.text.find("invalid command name") != std::string::npos);
    }
  }
  // An agent acts only as itself.
  CHECK(c.request(2, "ASNR-update-sensor-value {g T}").text.find("may only update its own value") != std::string::npos);
  CHECK(c.request(4, "ASNR-mark-skill-as-completed other").text.find("may only report its own completion") != std::string::npos);
  CHECK(c.request(3, "ASNR-update-goal-value F").ok);
  // And everything still stands.
  CHECK(c.request(1, "llength [ASNR-list-agents]").text == "4");
}
