// asnr --script: the thesis' four logged runs, errors with file:line, --keep-going.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>

#include <catch2/catch.hpp>

#include "support/process.hpp"
#include "support/file_size_limit.hpp"
#include "temp_dir.hpp"
#include "thesis_runs.hpp"

using namespace asnr_test;

TEST_CASE("a script of each thesis run reproduces every logged value") {
  json logs = thesis_logs();
  for (const char* name : {"cat", "dude-take1", "dude-take2", "dude-take3"}) {
    TempDir dir;
    std::string script = dir.file(std::string(name) + ".tcl", as_script(logs["examples"][name]));
    std::string err;
    int rc = asn::test::run_to_completion(
        {asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err);
    INFO(name << ": " << err);
    REQUIRE(rc == 0);
    auto bad = compare(logs["examples"][name], step_records(dir / ("logs/" + std::string(name) + ".jsonl")));
    INFO(name << ": " << (bad.empty() ? "" : bad.front()));
    CHECK(bad.empty());
  }
}

TEST_CASE("a failing line stops the script with file:line and exit status 1") {
  TempDir dir;
  std::string script = dir.file("bad.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "ASNR-spread-for 3\n");
  std::string err;
  int rc = asn::test::run_to_completion(
      {asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--name", "x"}, &err);
  CHECK(rc == 1);
  CHECK(err.find("bad.tcl:4: ASNR-register-skill") != std::string::npos);
  CHECK(step_records(dir / "logs/x.jsonl").empty());

  rc = asn::test::run_to_completion(
      {asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--name", "y", "--keep-going"}, &err);
  CHECK(rc == 1);
  CHECK(err.find("bad.tcl:4:") != std::string::npos);
  CHECK(step_records(dir / "logs/y.jsonl").size() == 3);
}

TEST_CASE("what a script's commands answer is printed on stdout, in order, acknowledgements are not") {
  TempDir dir;
  std::string script = dir.file("ask.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {{b T}} -max-invocations 4\n"
                                "ASNR-set theta 30\n"
                                "ASNR-get theta\n"
                                "ASNR-spread-for 2\n"
                                "ASNR-show-agent s\n");
  std::string err, out;
  int rc = asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out);
  INFO(err);
  CHECK(rc == 0);
  // ASNR-set answers the value it took, as ASNR-get reads it.
  CHECK(out.rfind("30\n30\n2\nskill <s> activation = ", 0) == 0);
  CHECK(out.find("max-invocations = 4") != std::string::npos);
  CHECK(out.find("condition list: {a T}") != std::string::npos);
  CHECK(out.find("ok") == std::string::npos);
}

TEST_CASE("a script takes skill lists in every form asna takes") {
  TempDir dir;
  std::string script = dir.file("forms.tcl",
                                "ASNR-register-skill plain {{a T} {b F}} {{c T}} {{a F}}\n"
                                "ASNR-register-skill wrapped {{{a T} {b F}}} {{{c T}}} {{{}}}\n"
                                "ASNR-register-skill deeper {{{{a T} {b F}}}} {{{{c T}}}}\n"
                                "ASNR-register-skill bare {a T} {c T} {b F}\n"
                                "ASNR-register-skill deep " + std::string(20, '{') + "{a T}" + std::string(20, '}') + " {{c T}}\n"
                                "ASNR-show-agent plain\nASNR-show-agent wrapped\nASNR-show-agent deeper\nASNR-show-agent bare\n"
                                "ASNR-show-agent deep\n");
  std::string err, out;
  int rc = asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out);
  INFO(err << out);
  CHECK(rc == 0);
  auto lists_of = [&](const std::string& skill) {
    const auto at = out.find("skill <" + skill + ">");
    REQUIRE(at != std::string::npos);
    const auto end = out.find("skill <", at + 1);
    return out.substr(out.find('\n', at) + 1, end == std::string::npos ? std::string::npos : end - out.find('\n', at) - 1);
  };
  CHECK(lists_of("plain") == "  condition list: {a T} {b F}\n  add list: {c T}\n  delete list: {a F}\n\n");
  CHECK(lists_of("wrapped") == "  condition list: {a T} {b F}\n  add list: {c T}\n  delete list: (none)\n\n");
  CHECK(lists_of("deeper") == "  condition list: {a T} {b F}\n  add list: {c T}\n  delete list: (none)\n\n");
  CHECK(lists_of("bare") == "  condition list: {a T}\n  add list: {c T}\n  delete list: {b F}\n\n");
  CHECK(lists_of("deep") == "  condition list: {a T}\n  add list: {c T}\n  delete list: (none)\n\n");
}

TEST_CASE("ASNR-get log-files names the logs where the registry writes them, absolute, it cannot be set") {
  TempDir dir;
  std::filesystem::create_directory(dir.path / "run");
  std::string script = dir.file("where.tcl", "ASNR-get log-files\nASNR-set log-files elsewhere\n");
  std::string err, out;
  // A relative --log-dir, resolved against the registry's own folder.
  int rc = asn::test::run_to_completion(
      {"/bin/sh", "-c", "cd \"$1\" && exec \"$2\" --script \"$3\" --log-dir ./logs/../logs", "sh",
       (dir.path / "run").string(), asnr_bin(), script},
      &err, &out);
  CHECK(rc == 1);
  const std::string base = std::filesystem::canonical(dir.path / "run").string() + "/logs/where";
  CHECK(out == base + ".log " + base + ".jsonl\n");
  CHECK(err.find("where.tcl:2: ASNR-set: log-files cannot be set") != std::string::npos);
  CHECK(std::filesystem::exists(base + ".jsonl"));
}

TEST_CASE("a script named . or .. writes ..log or ...log, and keeps watching those, not the folder's") {
  for (const std::string name : {".", ".."}) {
    TempDir dir;
    std::string script = dir.file("dots.tcl", "ASNR-get log-files\nASNR-register-sensor a T\nASNR-spread-for 3\n");
    std::string err, out;
    // The logs' paths were made normal whole: DIR/. became DIR/, and DIR/.. DIR's parent, so
    // the registry looked for DIR/.log, or a .log beside DIR, found none, and said its logs
    // were removed, exit status 1.
    int rc = asn::test::run_to_completion({asnr_bin(), "--script", script, "--name", name, "--log-dir", dir / "logs"},
                                          &err, &out);
    INFO(name << ": " << err);
    CHECK(rc == 0);
    CHECK(err.empty());
    const std::string base = std::filesystem::canonical(dir.path / "logs").string() + "/" + name;
    CHECK(out == base + ".log " + base + ".jsonl\n3\n");
    CHECK(step_records(base + ".jsonl").size() == 3);
    CHECK_FALSE(std::filesystem::exists(dir.path / "logs" / ".log"));
  }
}

TEST_CASE("each failure names the line its command starts on") {
  TempDir dir;
  std::string script = dir.file("lines.tcl",
                                "ASNR-register-sensor a T\n"          // 1
                                "# a comment\n"                        // 2
                                "ASNR-register-skill s {{a T}} \\\n"  // 3
                                "    {{b T}}\n"                        // 4
                                "ASNR-frobnicate one\n"                // 5
                                "ASNR-register-skill t {\n"            // 6
                                "  {a T}\n"                            // 7
                                "} {{c T}}; ASNR-frobnicate two\n"     // 8
                                "\n"                                   // 9
                                "ASNR-frobnicate three\n"              // 10
                                "ASNR-spread-for 2\n");                // 11
  std::string err;
  int rc = asn::test::run_to_completion(
      {asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"}, &err);
  INFO(err);
  CHECK(rc == 1);
  CHECK(err.find("lines.tcl:5: invalid command name \"ASNR-frobnicate\"") != std::string::npos);
  CHECK(err.find("lines.tcl:8: invalid command name \"ASNR-frobnicate\"") != std::string::npos);
  CHECK(err.find("lines.tcl:10: invalid command name \"ASNR-frobnicate\"") != std::string::npos);
  std::size_t failures = 0;
  for (auto at = err.find("lines.tcl:"); at != std::string::npos; at = err.find("lines.tcl:", at + 1))
    ++failures;
  CHECK(failures == 3);
  CHECK(step_records(dir / "logs/lines.jsonl").size() == 2);
}

TEST_CASE("a script is safe: no exec, open, source or proc, and runaway loops stop") {
  TempDir dir;
  for (const char* cmd : {"exec ls", "open /etc/passwd", "source /etc/passwd", "proc p {} {}",
                          "while 1 {}", "ASNR-register-skill s {{a}} {}", "ASNR-frobnicate"}) {
    std::string script = dir.file("s.tcl", std::string(cmd) + "\n");
    std::string err;
    int rc = asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err);
    INFO(cmd << " -> " << err);
    CHECK(rc == 1);
    CHECK(err.find("s.tcl:1: ") != std::string::npos);
  }
}

TEST_CASE("the same script twice gives byte-identical JSONL") {
  json logs = thesis_logs();
  TempDir dir;
  std::string script = dir.file("run.tcl", as_script(logs["examples"]["dude-take2"]));
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "a"}) == 0);
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "b"}) == 0);
  std::string a = dir.slurp("a/run.jsonl"), b = dir.slurp("b/run.jsonl");
  CHECK(a.size() > 1000);
  CHECK(a == b);
}

TEST_CASE("a script that cannot be read is refused with the reason, exit status 1") {
  TempDir dir;
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", dir / "missing.tcl", "--log-dir", dir / "logs"}, &err) == 1);
  CHECK(err.find("asnr: cannot read script " + (dir / "missing.tcl") + ": No such file or directory") != std::string::npos);
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", dir.path.string(), "--log-dir", dir / "logs"}, &err) == 1);
  CHECK(err.find("asnr: cannot read script " + dir.path.string() + ": it is a directory") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.path / "logs"));  // nothing was run, nothing logged
}

TEST_CASE("usage errors exit with status 2") {
  CHECK(asn::test::run_to_completion({asnr_bin()}) == 2);
  CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "x", "--listen", "nowhere"}) == 2);
  CHECK(asn::test::run_to_completion({asnr_bin(), "--frob"}) == 2);
  // A served registry's name follows asnd's rule: asnd could never locate another.
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "st*r"}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("bad registry name \"st*r\": a registry name holds only letters, digits"));
  CHECK(asn::test::run_to_completion({asnr_bin(), "--name", std::string(65, 'n')}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("has at most 64 characters"));
  // A served registry's options have no use in a script, and are refused rather than ignored
  // (--listen HOST:0 used to pass).
  for (std::vector<std::string> extra : {std::vector<std::string>{"--listen", "127.0.0.1:0"},
                                         {"--daemon", "127.0.0.1:9"}, {"--max-connections", "5"},
                                         {"--frame-timeout", "3"}, {"--secret-file", "s"}}) {
    std::vector<std::string> argv{asnr_bin(), "--script", "x.tcl"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    INFO(extra[0]);
    CHECK(asn::test::run_to_completion(argv, &err) == 2);
    CHECK_THAT(err, Catch::Contains("--script runs with no network: "));
  }
  // An empty NAME is refused, not taken for no --name at all.
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", "x.tcl", "--name", ""}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("option --name needs a name, not an empty word"));
  // An empty word names no folder, file or address (an unset variable, say): a usage error, as
  // asnd takes it, not a log folder that cannot be made (status 1).
  for (const char* option : {"--log-dir", "--log", "--secret-file", "--listen", "--daemon"}) {
    INFO(option);
    CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "x", option, ""}, &err) == 2);
    CHECK_THAT(err, Catch::StartsWith(std::string("asnr: option ") + option + " needs a non-empty value"));
    CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "x", std::string(option) + "="}, &err) == 2);
    CHECK_THAT(err, Catch::StartsWith(std::string("asnr: option ") + option + " needs a non-empty value"));
  }
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script="}, &err) == 2);
  CHECK_THAT(err, Catch::StartsWith("asnr: option --script needs a non-empty value"));
  std::string out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--help"}, nullptr, &out) == 0);
  // Every option the parser takes is described.
  for (const char* option : {"--name", "--listen", "--daemon", "--log-dir", "--log ", "--max-connections",
                             "--frame-timeout", "--secret-file", "--script", "--keep-going", "--help", "--version"}) {
    INFO(option);
    CHECK(out.find(std::string("\n  ") + option) != std::string::npos);
  }
  CHECK(out.find("Exit status: 0 ok; 1 ") != std::string::npos);
}

TEST_CASE("a command failing inside a loop's body is named by its own line") {
  TempDir dir;
  struct Case {
    std::string text;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{
           {"ASNR-register-sensor a T\nforeach x {1 2} {\n  ASNR-register-sensor b$x T\n  ASNR-register-sensor a T\n}\n",
            ":4: ASNR-register-sensor: a sensor for <a> is already declared"},
           {"# nested\n\nforeach x {1 2} {\n  if {$x == 2} {\n\n    ASNR-set gamma -1\n  }\n}\n",
            ":6: ASNR-set: gamma must be > 0"},
           {"set i 0\nwhile {$i < 3} {\n  incr i\n  set g [\n    ASNR-get gamma$i\n  ]\n}\n",
            ":5: ASNR-get: unknown parameter \"gamma1\""},
           {"ASNR-set phi 20\nswitch -- [ASNR-get phi] {\n  10 {}\n  20 {\n\n    ASNR-set gamma -1\n  }\n}\n",
            ":6: ASNR-set: gamma must be > 0"},
           // A script built at run time counts its own lines: the command that ran it is named.
           {"\neval \"set y 1\\nASNR-set gamma -1\"\n", ":2: ASNR-set: gamma must be > 0"},
           // Tcl's own commands are named by the line their top-level command begins on.
           {"foreach x {1} {\n  expr {1/0}\n}\n", ":1: divide by zero"}}) {
    std::string script = dir.file("loop.tcl", c.text);
    std::string err;
    CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 1);
    INFO(c.text);
    CHECK_THAT(err, Catch::StartsWith(script + c.says));
  }
}

TEST_CASE("a return at a script's top level ends the script, as it ends a file Tcl's source reads") {
  TempDir dir;
  const std::string start = "ASNR-register-sensor a T\nASNR-register-skill s {{a T}} {{b T}}\nASNR-spread-for 2\n";
  std::string err, out;
  // In the body of an if (or a loop) at the top level too; its value is the command's answer.
  std::string script = dir.file("early.tcl", start + "if {[ASNR-get step] == 2} {\n  return enough\n}\nASNR-spread-for 5\n");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  CHECK(err.empty());
  CHECK(out == "2\nenough\n");
  CHECK(step_records(dir / "logs/early.jsonl").size() == 2);

  // A return that a catch takes, or one that ends an apply's body, ends nothing.
  script = dir.file("caught.tcl", start + "catch {return}\nset x [apply {{} {return 4}}]\nASNR-spread-for 1\n");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  CHECK(out == "2\n2\n4\n3\n");
  CHECK(step_records(dir / "logs/caught.jsonl").size() == 3);

  // With --keep-going the run still ends there, failed if a command failed before.
  script = dir.file("kept.tcl", start + "ASNR-set gamma -1\nreturn\nASNR-spread-for 5\n");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"},
                                     &err, &out) == 1);
  CHECK_THAT(err, Catch::StartsWith(script + ":4: ASNR-set: gamma must be > 0"));
  CHECK(step_records(dir / "logs/kept.jsonl").size() == 2);

  // return -code error is a failure of its own line.
  script = dir.file("code.tcl", start + "return -code error {no more}\nASNR-spread-for 5\n");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 1);
  CHECK(err == script + ":4: no more\n");
}

TEST_CASE("options may be written --opt=VALUE, and numbers with blanks are refused") {
  TempDir dir;
  std::string script = dir.file("eq.tcl", "ASNR-register-sensor a T\n");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script=" + script, "--name=other", "--log-dir=" + (dir / "logs")},
                                     &err) == 0);
  INFO(err);
  CHECK(std::filesystem::exists(dir.path / "logs/other.jsonl"));
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--keep-going=yes"}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("option --keep-going takes no value"));
  CHECK(asn::test::run_to_completion({asnr_bin(), "--bogus=1"}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("unknown argument \"--bogus=1\""));
  for (const char* bad : {" 5", "+5", "5 "}) {
    CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "x", "--max-connections", bad}, &err) == 2);
    CHECK_THAT(err, Catch::Contains("--max-connections expects a whole number"));
  }
  for (const char* bad : {" 5", "\t1", "5 "}) {
    CHECK(asn::test::run_to_completion({asnr_bin(), "--name", "x", "--frame-timeout", bad}, &err) == 2);
    CHECK_THAT(err, Catch::Contains("--frame-timeout expects seconds"));
  }
}

TEST_CASE("log-flow-limit: a step over it lists no flow in either log, and says how many") {
  TempDir dir;
  std::string script = dir.file("limit.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-goal b T\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "ASNR-set log-flow-limit 1\n"
                                "if {[ASNR-get log-flow-limit] != 1} { error \"get: [ASNR-get log-flow-limit]\" }\n"
                                "ASNR-spread-for 2\n"
                                "ASNR-set log-flow-limit 0\n"
                                "ASNR-spread-for 1\n");
  std::string err;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 0);
  auto steps = step_records(dir / "logs/limit.jsonl");
  REQUIRE(steps.size() == 3);
  for (int s : {1, 2}) {
    CHECK_FALSE(steps[s].contains("flows"));
    CHECK(steps[s]["flows_omitted"] == 2);  // the sensor's and the goal's
    CHECK(steps[s]["flow_limit"] == 1);
    CHECK(steps[s]["before"]["s"].is_number());
  }
  CHECK(steps[3]["flows"].size() == 2);
  CHECK_FALSE(steps[3].contains("flows_omitted"));
  std::string text = dir.slurp("logs/limit.log");
  const std::string line =
      "**** Time Step [1]:\n2 flows in this step, more than log-flow-limit 1: not listed "
      "(ASNR-set log-flow-limit 0 lists them all).\nSkills' activation level before decay:\n";
  CHECK(text.find(line) != std::string::npos);
  CHECK(text.find("**** Time Step [3]:\nsending [") != std::string::npos);

  for (const char* bad : {"-1", "2.5", "lots"}) {
    std::string s = dir.file("bad.tcl", std::string("ASNR-set log-flow-limit ") + bad + "\n");
    CHECK(asn::test::run_to_completion({asnr_bin(), "--script", s, "--log-dir", dir / "logs"}, &err) == 1);
    CHECK(err.find("bad.tcl:1: ASNR-set: log-flow-limit must be") != std::string::npos);
  }
}

TEST_CASE("threads: a large network's step shared by two threads gives one thread's numbers, to the bit") {
  TempDir dir;
  // 2,100 skills (the step is shared from 2,048), spread with the logs off
  // (so that no log wants flows), then one logged step to read the levels.
  auto script = [&](const char* threads) {
    return dir.file(std::string("t") + threads + ".tcl",
                    std::string("ASNR-set threads ") + threads + "\n" +
                        "if {[ASNR-get threads] != " + threads + "} { error \"get: [ASNR-get threads]\" }\n"
                        "for {set i 0} {$i < 700} {incr i} { ASNR-register-sensor p$i [expr {$i % 3 ? \"T\" : \"F\"}] }\n"
                        "ASNR-register-goal p1 F\n"
                        "ASNR-register-goal p5 T\n"
                        "for {set i 0} {$i < 2100} {incr i} {\n"
                        "  ASNR-register-skill s$i [list [list p[expr {$i * 7 % 700}] T] [list p[expr {$i * 11 % 700}] F]] \\\n"
                        "    [list [list p[expr {$i * 13 % 700}] T] [list p[expr {$i * 3 % 700}] F]] [list [list p[expr {$i * 17 % 700}] F]]\n"
                        "}\n"
                        "ASNR-set logging off\n"
                        "ASNR-spread-for 30\n"
                        "ASNR-set logging jsonl\n"
                        "ASNR-spread-for 1\n");
  };
  std::string err;
  for (const char* t : {"1", "2"}) {
    INFO("threads " << t);
    REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script(t), "--log-dir", dir / "logs",
                                          "--name", std::string("t") + t}, &err) == 0);
  }
  auto one = step_records(dir / "logs/t1.jsonl"), two = step_records(dir / "logs/t2.jsonl");
  REQUIRE(one.size() == 1);
  REQUIRE(two.size() == 1);
  const json& a = one.begin()->second;
  const json& b = two.begin()->second;
  CHECK(a["step"] == 31);
  CHECK(a["selected"] == b["selected"]);
  REQUIRE(a["before"].size() == 2100);
  int active = 0;
  for (auto& [name, level] : a["before"].items()) {
    INFO(name);
    const double x = level.get<double>(), y = b["before"][name].get<double>();
    CHECK(x == y);  // the same sums in the same order, on one thread or two
    active += x > 0;
  }
  CHECK(active > 100);  // the comparison means something

  for (const char* bad : {"0", "65", "1.5", "all"}) {
    std::string s = dir.file("bad.tcl", std::string("ASNR-set threads ") + bad + "\n");
    CHECK(asn::test::run_to_completion({asnr_bin(), "--script", s, "--log-dir", dir / "logs"}, &err) == 1);
    CHECK(err.find("bad.tcl:1: ASNR-set: threads must be") != std::string::npos);
  }
}

TEST_CASE("a script's long spread is not stopped by the time limit, and a signal stops it cleanly") {
  TempDir dir;
  // Steps run inside one command: the limit is the script's evaluation time, not theirs.
  // 20,000 steps take about 0.1 s here, five times the limit (far more under the sanitizers);
  // each command's own evaluation stays well inside it.
  std::string script = dir.file("long.tcl",
                                "ASNR-set eval-time-limit 0.02\n"
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {}\n"
                                "ASNR-spread-for 20000\n"
                                "ASNR-get step\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  INFO(err);
  CHECK(err.empty());
  CHECK(out == "0.02\n20000\n20000\n");

  script = dir.file("stop.tcl",
                    "ASNR-get gamma\n"
                    "ASNR-register-sensor a T\n"
                    "ASNR-register-skill s {{a T}} {}\n"
                    "ASNR-spread-for 10000000\n"
                    "ASNR-get step\n");
  asn::test::ChildProcess p({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, dir / "stop.err");
  CHECK(p.read_line() == "70");  // answers reach a pipe as they come
  const std::string trace = dir / "logs/stop.jsonl";
  while (!std::filesystem::exists(trace) || std::filesystem::file_size(trace) < 20000)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  p.signal(SIGTERM);
  CHECK(p.wait() == 1);
  const std::string reached = p.read_line();  // the spread answers the step it stopped at
  CHECK(p.read_line() == "");                 // ASNR-get step did not run
  CHECK_THAT(dir.slurp("stop.err"), Catch::Contains("stop.tcl:4: stopped by a signal at step " + reached + ";"));
  const auto steps = step_records(dir / "logs/stop.jsonl");
  CHECK(steps.size() == std::stoul(reached));
  CHECK(steps.size() < 10000000);
}

TEST_CASE("SIGHUP stops a script as SIGINT does, the logs holding the run until then") {
  TempDir dir;
  std::string script = dir.file("hup.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {}\n"
                                "ASNR-spread-for 10000000\n"
                                "ASNR-get step\n");
  asn::test::ChildProcess p({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, dir / "hup.err");
  const std::string trace = dir / "logs/hup.jsonl";
  while (!std::filesystem::exists(trace) || std::filesystem::file_size(trace) < 20000)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  p.signal(SIGHUP);
  CHECK(p.wait() == 1);
  const std::string reached = p.read_line();
  CHECK(p.read_line() == "");
  CHECK_THAT(dir.slurp("hup.err"), Catch::Contains("hup.tcl:3: stopped by a signal at step " + reached + ";"));
  CHECK(step_records(trace).size() == std::stoul(reached));
}

TEST_CASE("a command that cannot be parsed is named by the line it starts on, past blank and comment lines") {
  TempDir dir;
  std::string script = dir.file("brace.tcl",
                                "ASNR-register-sensor a T\n"         // 1
                                "\n"                                  // 2
                                "# a comment \\\n"                   // 3
                                "  continued\n"                       // 4
                                "\n"                                  // 5
                                "ASNR-register-skill s {{a T} {b F}\n"  // 6: the brace never closes
                                "ASNR-register-sensor b T\n");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 1);
  CHECK_THAT(err, Catch::Contains("brace.tcl:6: missing close-brace"));

  // --keep-going cannot go on past it: the rest of the file is not split into commands. Both
  // logs end saying so, as they tell any command that failed.
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"},
                                     &err) == 1);
  CHECK(err == script + ":6: missing close-brace: the rest of the script cannot be split into commands, and is "
                        "not run\n");
  const std::string why = "line 6: missing close-brace: the rest of the script cannot be split into commands, "
                          "and is not run";
  const std::string text = dir.slurp("logs/brace.log");
  CHECK_THAT(text, Catch::EndsWith("registered sensor <a> with value <T>.\nerror: " + why + "\n"));
  const std::string trace = dir.slurp("logs/brace.jsonl");
  CHECK_THAT(trace, Catch::EndsWith("\n{\"type\":\"error\",\"step\":0,\"error\":\"" + why + "\"}\n"));
  CHECK(trace.find("ASNR-register-sensor b T") == std::string::npos);
}

TEST_CASE("a script whose logs cannot be written says so, once a log, and exits 1") {
  TempDir dir;
  std::filesystem::create_directories(dir / "logs");
  // Logs on a full disk: every write fails with ENOSPC.
  std::filesystem::create_symlink("/dev/full", dir / "logs/full.jsonl");
  std::filesystem::create_symlink("/dev/full", dir / "logs/full.log");
  std::string script = dir.file("full.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {}\n"
                                "ASNR-spread-for 300\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 1);
  CHECK(out == "300\n");  // the run itself went through
  CHECK_THAT(err, Catch::Contains("full.log: No space left on device"));
  CHECK_THAT(err, Catch::Contains("full.jsonl: No space left on device"));
  CHECK(std::count(err.begin(), err.end(), '\n') == 2);
}

TEST_CASE("a script whose log cannot be opened says which and why, and writes no other log") {
  TempDir dir;
  std::filesystem::create_directories(dir / "logs/run.log");  // a folder in the text log's place
  std::string script = dir.file("run.tcl", "ASNR-register-sensor a T\n");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 1);
  CHECK(err == "asnr: cannot open " + (dir / "logs/run.log") + " for writing: Is a directory\n");
  CHECK_FALSE(std::filesystem::exists(dir / "logs/run.jsonl"));
}

TEST_CASE("a script whose disk fills says once a log after which step it is lost, and every line stays whole") {
  TempDir dir;
  std::string script = dir.file("fills.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-goal b T\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "ASNR-spread-for 1000\n");
  const std::filesystem::path disk = dir.path / "logs";
  std::string err, out;
  {
    // Each log is full at 64 KiB (the file-size limit the run inherits fails writes as a full disk does).
    asn::test::FileSizeLimit full(64 * 1024);
    CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", disk.string()}, &err, &out) == 1);
  }
  CHECK(out == "1000\n");  // the run itself went through
  CHECK(std::count(err.begin(), err.end(), '\n') == 2);
  const std::string told =
      "fills.jsonl: " + std::string(std::strerror(EFBIG)) + "; what it should hold is lost from the end of step ";
  REQUIRE(err.find(told) != std::string::npos);
  const int lost_after = std::stoi(err.substr(err.find(told) + told.size()));
  // The trace ends with its last whole line, the step it said (or the one after, if that went in whole).
  const auto steps = step_records(disk / "fills.jsonl");
  REQUIRE(!steps.empty());
  CHECK(steps.rbegin()->first >= lost_after);
  CHECK(steps.rbegin()->first <= lost_after + 1);
  CHECK(static_cast<int>(steps.size()) == steps.rbegin()->first);
  std::ifstream in(disk / "fills.log");
  std::string text(std::istreambuf_iterator<char>(in), {});
  CHECK(text.back() == '\n');
  CHECK(std::filesystem::file_size(disk / "fills.log") <= 64 * 1024);
}

TEST_CASE("a script whose answers cannot be written says so once and exits 1, its run and logs whole") {
  TempDir dir;
  std::string script = dir.file("answers.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "ASNR-get gamma\n"
                                "ASNR-spread-for 2\n"
                                "ASNR-get step\n");
  // stdout on a full disk: /dev/full fails every write with ENOSPC.
  REQUIRE(std::filesystem::exists("/dev/full"));
  std::string err;
  CHECK(asn::test::run_to_completion({"/bin/sh", "-c", "exec \"$0\" \"$@\" > /dev/full", asnr_bin(), "--script",
                                      script, "--log-dir", dir / "logs"},
                                     &err) == 1);
  CHECK(err == "asnr: cannot write the script's answers to stdout: " + std::string(std::strerror(ENOSPC)) +
                   "; from line 3 on they are lost (the logs hold the run)\n");
  CHECK(step_records(dir / "logs/answers.jsonl").size() == 2);
}

TEST_CASE("a script declares a sensor once, a second declaration is refused with the update to use") {
  TempDir dir;
  std::string script = dir.file("twice.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-sensor a F\n");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 1);
  CHECK_THAT(err, Catch::Contains("twice.tcl:2: ASNR-register-sensor: a sensor for <a> is already declared: "
                                  "use ASNR-update-sensor-value {a F}"));
}

TEST_CASE("ASNR-set of a tunable answers and logs the value it took, as ASNR-get reads it") {
  TempDir dir;
  std::string script = dir.file("took.tcl",
                                "ASNR-set log-flow-limit 1e3\n"
                                "ASNR-get log-flow-limit\n"
                                "ASNR-set rate +0.25\n"
                                "ASNR-set lockstep true\n"
                                "ASNR-set ping-misses 2.0\n"
                                "ASNR-get ping-misses\n");
  std::string err, out;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err,
                                       &out) == 0);
  CHECK(out == "1000\n1000\n0.25\non\n2\n2\n");
  std::vector<std::string> values;
  std::istringstream trace(dir.slurp("logs/took.jsonl"));
  for (std::string line; std::getline(trace, line);)
    if (json r = json::parse(line); r["type"] == "tunable") values.push_back(r["value"]);
  CHECK(values == std::vector<std::string>{"1000", "0.25", "on", "2"});
}

TEST_CASE("a line that is not UTF-8 is an error in the trace too, and the trace stays JSON") {
  TempDir dir;
  std::string script = dir.file("bytes.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-sensor b\xff T\n"
                                "ASNR-get gamma\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"},
                                     &err, &out) == 1);
  CHECK(err.find("bytes.tcl:2: the message is not UTF-8 text") != std::string::npos);
  std::vector<json> errors;
  std::istringstream trace(dir.slurp("logs/bytes.jsonl"));
  for (std::string line; std::getline(trace, line);)
    if (json r = json::parse(line); r["type"] == "error") errors.push_back(r);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0]["step"] == 0);
  CHECK(errors[0]["error"].get<std::string>().find("not UTF-8 text: byte 0xff") != std::string::npos);
  CHECK(dir.slurp("logs/bytes.log").find("error: the message is not UTF-8 text") != std::string::npos);
}

TEST_CASE("a bare pair whose proposition begins with '-' is a list, not an option") {
  TempDir dir;
  std::string script = dir.file("dash.tcl",
                                "ASNR-register-sensor -leg T\n"
                                "ASNR-register-skill s {-leg T} {q T} {-leg F} -max-invocations 2\n"
                                "ASNR-show-agent s\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  INFO(err);
  CHECK(out.find("max-invocations = 2\n  condition list: {-leg T}\n  add list: {q T}\n  delete list: {-leg F}") !=
        std::string::npos);
}

TEST_CASE("a log switched on again goes on with the network as it is now, as a log opened again begins") {
  TempDir dir;
  std::string script = dir.file("gap.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-skill s {{a T}} {}\n"
                                "ASNR-spread-for 2\n"
                                "ASNR-set logging off\n"
                                "ASNR-spread-for 2\n"
                                "ASNR-register-skill t {{a T}} {}\n"
                                "ASNR-set gamma 50\n"
                                "ASNR-set logging jsonl\n"
                                "ASNR-spread-for 1\n"
                                "ASNR-set logging all\n"
                                "ASNR-spread-for 1\n");
  std::string err;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 0);
  std::vector<json> trace;
  std::istringstream in(dir.slurp("logs/gap.jsonl"));
  for (std::string line; std::getline(in, line);) trace.push_back(json::parse(line));
  auto at = std::find_if(trace.begin(), trace.end(), [](const json& r) { return r["type"] == "reopened"; });
  REQUIRE(at != trace.end());
  CHECK((*at)["step"] == 4);
  CHECK(std::fabs((*at)["threshold"].get<double>() - 29.5245) < 1e-9);  // 45 lowered by 10% four times
  CHECK((*at)["note"].get<std::string>().find("logging was switched off and on again") == 0);
  // The network as it is now: every parameter (gamma 50), the sensor and both skills, at step 4.
  bool gamma = false, t = false;
  for (auto r = at + 1; r != trace.end() && (*r)["type"] != "step"; ++r) {
    CHECK((*r)["step"] == 4);
    gamma = gamma || ((*r)["type"] == "param" && (*r)["name"] == "gamma" && (*r)["value"] == 50);
    t = t || ((*r)["type"] == "register" && (*r)["agent"] == "skill" && (*r)["name"] == "t");
  }
  CHECK(gamma);
  CHECK(t);
  // The text log, switched on at step 5, goes on the same way.
  const std::string text = dir.slurp("logs/gap.log");
  const auto note = text.find("logging was switched off and on again; this log goes on at step 5 with the network as it is now (threshold ");
  REQUIRE(note != std::string::npos);
  CHECK(text.find("registered skill <t>.", note) != std::string::npos);
  CHECK(text.find("**** Time Step [6]:", note) != std::string::npos);
  CHECK(text.find("**** Time Step [5]:") == std::string::npos);
}

TEST_CASE("a parameter or weight written -0 is 0: no flow, answer or log line says -0") {
  TempDir dir;
  std::string script = dir.file("zero.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-goal b T\n"
                                "ASNR-register-skill s {{a T}} {{b T}} {{a F}}\n"
                                "ASNR-register-skill t {{a T}} {{c T}}\n"
                                "ASNR-set phi -0\n"
                                "ASNR-set delta -0.0\n"
                                "ASNR-set-weight goal {b T} -0\n"
                                "ASNR-set-weight skill s -0e0\n"
                                "ASNR-add-follower s t -0\n"
                                "ASNR-set rate -0\n"
                                "ASNR-spread-for 2\n");
  std::string err, out;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err,
                                       &out) == 0);
  CHECK(out == "0\n0\n0\n2\n");
  const std::string trace = dir.slurp("logs/zero.jsonl"), text = dir.slurp("logs/zero.log");
  // Only the commands themselves, as written, hold "-0".
  std::istringstream in(trace);
  for (std::string line; std::getline(in, line);) {
    if (json::parse(line)["type"] == "command") continue;
    INFO(line);
    CHECK(line.find(":-0") == std::string::npos);
    CHECK(line.find("\"-0\"") == std::string::npos);
  }
  CHECK(text.find("[-0.") == std::string::npos);
  CHECK(text.find("set parameter phi to 0.") != std::string::npos);
  CHECK(text.find("set the weight of goal <b T> to 0.") != std::string::npos);
}

TEST_CASE("a script with CRLF line endings reads as Tcl's source reads it") {
  TempDir dir;
  std::string script = dir.file("crlf.tcl",
                                "ASNR-register-sensor a T\r\n"
                                "# a comment\r\n"
                                "\r\n"
                                "ASNR-register-skill s {{a T}} {{b T}} \\\r\n"
                                "    {{c T}} -max-invocations 2\r\n"
                                "foreach n {1 2} {\r\n"
                                "  ASNR-spread-for 1\r\n"
                                "}\r\n"
                                "ASNR-show-agent s\r\n"
                                "foreach p {gamma nope} {\r\n"
                                "  ASNR-get $p\r\n"
                                "}\r\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 1);
  CHECK(out.find("max-invocations = 2\n  condition list: {a T}\n  add list: {b T}\n  delete list: {c T}") !=
        std::string::npos);
  CHECK(step_records(dir / "logs/crlf.jsonl").size() == 2);
  CHECK_THAT(err, Catch::StartsWith(script + ":11: ASNR-get: unknown parameter \"nope\""));
  CHECK(dir.slurp("logs/crlf.jsonl").find("\\r") == std::string::npos);
  CHECK(dir.slurp("logs/crlf.log").find('\r') == std::string::npos);
  // A lone CR ends a line too.
  script = dir.file("cr.tcl", "ASNR-register-sensor a T\rASNR-get n\r");
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  CHECK(out == "0\n");
}

TEST_CASE("a script's --name is taken as FILE's base name would be, and only a '/' is refused") {
  TempDir dir;
  std::string script = dir.file("take 2.tcl", "ASNR-register-sensor a T\nASNR-get log-files\n");
  std::string err, out, named_out;
  // The name FILE gives, and the same name given by --name.
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "a"}, &err, &out) == 0);
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "b", "--name", "take 2"},
                                       &err, &named_out) == 0);
  INFO(err);
  CHECK(std::filesystem::exists(dir.path / "a/take 2.jsonl"));
  CHECK(std::filesystem::exists(dir.path / "b/take 2.jsonl"));
  CHECK(named_out.find("/b/take 2.log}") != std::string::npos);
  for (const char* name : {"x{y}", "back\\slash", "tab\there"}) {
    INFO(name);
    CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "c", "--name", name}, &err) == 0);
    CHECK(std::filesystem::exists(dir.path / "c" / (std::string(name) + ".log")));
  }
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "d", "--name", "../up"}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("--name \"../up\": a script's NAME names its logs in the log folder, so it may not contain '/'"));
  CHECK_FALSE(std::filesystem::exists(dir.path / "up.log"));
}

TEST_CASE("a misspelt command inside a loop's body is named by its own line") {
  TempDir dir;
  std::string script = dir.file("typo.tcl",
                                "ASNR-register-sensor a T\n"
                                "catch {ASNR-nothing} m\n"
                                "set m\n"
                                "foreach x {1 2} {\n"
                                "  ASNR-get n\n"
                                "  if {$x == 2} {\n"
                                "\n"
                                "    ASNR-spred-for $x\n"
                                "  }\n"
                                "}\n"
                                "while {[ASNR-get n] < 1} {\n"
                                "  ASNR-regster-skill s {{a T}} {}\n"
                                "}\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"},
                                     &err, &out) == 1);
  CHECK(out == "1\ninvalid command name \"ASNR-nothing\"\n");  // catch answers 1, then the message
  CHECK(err == script + ":8: invalid command name \"ASNR-spred-for\" (not a registry-side command)\n" + script +
                   ":12: invalid command name \"ASNR-regster-skill\" (not a registry-side command)\n");
}

TEST_CASE("a script's command name or weight kind of 100 KB is shown by its start and its size") {
  TempDir dir;
  const std::string big(102400, 'k');
  std::string script = dir.file("long.tcl", big + " 1\nASNR-set-weight " + big + " x 1\n");
  std::string err;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"},
                                     &err) == 1);
  const std::string cut = std::string(40, 'k') + "... (102400 bytes)";
  // Both used to be echoed whole, on stderr and in each log's error line.
  CHECK(err == script + ":1: invalid command name \"" + cut + "\" (not a registry-side command)\n" + script +
                   ":2: ASNR-set-weight: unknown kind \"" + cut + "\": should be sensor, goal or skill\n");
}

TEST_CASE("a script's step counts and -max-invocations are decimal, as ASNR-set's numbers are") {
  TempDir dir;
  std::string script = dir.file("decimal.tcl",
                                "ASNR-register-skill s {} {} -max-invocations 010\n"
                                "ASNR-show-agent s\n"
                                "ASNR-spread-for 010\n"
                                "ASNR-spread-for 08\n"
                                "ASNR-spread-for +10\n"
                                "ASNR-spread-for 0x10\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 1);
  CHECK(out.find("max-invocations = 10\n") != std::string::npos);
  CHECK(out.find("\n10\n18\n28\n") != std::string::npos);
  CHECK(err == script + ":6: ASNR-spread-for: steps must be a whole number >= 0, not \"0x10\"\n");
}

TEST_CASE("a script that begins with a UTF-8 byte-order mark reads as Tcl's source reads it") {
  TempDir dir;
  std::string script = dir.file("bom.tcl", "\xEF\xBB\xBF" "ASNR-register-sensor a T\nASNR-get n\n");
  std::string err, out;
  CHECK(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err, &out) == 0);
  INFO(err);
  CHECK(out == "0\n");
  CHECK(dir.slurp("logs/bom.jsonl").rfind("{\"type\":\"command\",\"step\":0,\"command\":\"ASNR-register-sensor a T\"}\n", 0) == 0);
}

namespace {

// The flow lines of step N of a text log, from its header to the levels.
std::vector<std::string> flow_lines(const std::string& text, int step) {
  std::vector<std::string> out;
  const std::string head = "**** Time Step [" + std::to_string(step) + "]:\n";
  auto at = text.find(head);
  if (at == std::string::npos) return out;
  std::istringstream in(text.substr(at + head.size()));
  for (std::string l; std::getline(in, l) && l != "Skills' activation level before decay:";)
    out.push_back(l);
  return out;
}

}  // namespace

TEST_CASE("the text log lists a step's flows kind by kind, in Appendix A's order") {
  // One step with a flow of every kind: the goal h is achieved and s1 deletes it, the goal g is
  // not (s2 achieves it), s2 wants b that s1 makes true, s1 executes and s3 follows it.
  TempDir dir;
  std::string script = dir.file("kinds.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-sensor b F\n"
                                "ASNR-register-sensor c T\n"
                                "ASNR-register-sensor g F\n"
                                "ASNR-register-sensor h T\n"
                                "ASNR-register-goal h T\n"
                                "ASNR-register-goal g T\n"
                                "ASNR-register-skill s1 {{a T}} {{b T}} {{h T}}\n"
                                "ASNR-register-skill s2 {{b T} {h T}} {{g T}}\n"
                                "ASNR-register-skill s3 {{c T}} {{a T}}\n"
                                "ASNR-add-follower s1 s3 0.5\n"
                                "ASNR-set-weight skill s2 2\n"
                                "ASNR-set theta 10\n"
                                "ASNR-spread-for 2\n");
  std::string err;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 0);
  const std::vector<std::string> want = {
      "sending [20.000000] activation to skill <s1> from sensor <a>.",
      "sending [20.000000] activation to skill <s3> from sensor <c>.",
      "sending [10.000000] activation to skill <s2> from sensor <h>.",
      "sending [70.000000] activation to skill <s2> from goal <g> = <T>.",
      "protected goal <h> = <T> decreases (inhibits) skill <s1> with 10.000000.",
      "sending [80.000000] activation backward to skill <s1> from skill <s2> for <b>.",
      "sending [1.428571] activation forward to skill <s2> from skill <s1> for <b>.",
      "sending [1.428571] activation to follower skill <s3> from skill <s1>.",
      "skill <s2> decreases (inhibits) skill <s1> with 10.000000 for <h>.",
  };
  CHECK(flow_lines(dir.slurp("logs/kinds.log"), 2) == want);
  // The trace lists them in the same order.
  auto steps = step_records(dir / "logs/kinds.jsonl");
  std::vector<std::string> kinds;
  for (const auto& f : steps[2]["flows"]) kinds.push_back(f["kind"]);
  CHECK(kinds == std::vector<std::string>{"state", "state", "state", "goal", "protected-goal", "backward",
                                          "forward", "follower", "conflicter"});
}

TEST_CASE("after an amputation the logs list flows in registration order, as the levels are") {
  // Amputating k1 moves m, the last registered, into its place in the network's tables.
  TempDir dir;
  std::string script = dir.file("amp.tcl",
                                "ASNR-register-sensor p T\n"
                                "ASNR-register-sensor r F\n"
                                "ASNR-register-skill k1 {{p T} {r T}} {{q T}}\n"
                                "ASNR-register-skill k2 {{p T} {r T}} {{q T}}\n"
                                "ASNR-register-skill k3 {{p T} {r T}} {{q T}}\n"
                                "ASNR-register-skill m {{p T}} {{r T}}\n"
                                "ASNR-amputate k1\n"
                                "ASNR-spread-for 2\n");
  std::string err;
  REQUIRE(asn::test::run_to_completion({asnr_bin(), "--script", script, "--log-dir", dir / "logs"}, &err) == 0);
  const std::string text = dir.slurp("logs/amp.log");
  const std::vector<std::string> want = {
      "sending [3.333333] activation to skill <k2> from sensor <p>.",
      "sending [3.333333] activation to skill <k3> from sensor <p>.",
      "sending [6.666667] activation to skill <m> from sensor <p>.",
      "sending [3.333333] activation backward to skill <m> from skill <k2> for <r>.",
      "sending [3.333333] activation backward to skill <m> from skill <k3> for <r>.",
      "sending [0.476190] activation forward to skill <k2> from skill <m> for <r>.",
      "sending [0.476190] activation forward to skill <k3> from skill <m> for <r>.",
  };
  CHECK(flow_lines(text, 2) == want);
  CHECK(text.find("skill <k2> = 7.142857\nskill <k3> = 7.142857\nskill <m> = 20.000000\n") != std::string::npos);
}

TEST_CASE("a command that takes no arguments names itself alone when given one") {
  TempDir dir;
  std::string script = dir.file("none.tcl",
                                "ASNR-stop-spreading now\n"
                                "ASNR-show-network all\n"
                                "ASNR-list-agents all\n");
  std::string err;
  int rc = asn::test::run_to_completion(
      {asnr_bin(), "--script", script, "--log-dir", dir / "logs", "--keep-going"}, &err);
  CHECK(rc == 1);
  // Tcl's usage line used to end in a space before the quote: "ASNR-stop-spreading ".
  CHECK(err.find("none.tcl:1: wrong # args: should be \"ASNR-stop-spreading\"\n") != std::string::npos);
  CHECK(err.find("none.tcl:2: wrong # args: should be \"ASNR-show-network\"\n") != std::string::npos);
  CHECK(err.find("none.tcl:3: wrong # args: should be \"ASNR-list-agents\"\n") != std::string::npos);
  CHECK(dir.slurp("logs/none.jsonl").find("should be \\\"ASNR-stop-spreading\\\"\"") != std::string::npos);
}

TEST_CASE("scripts of one name started at the same instant: one runs, the others are told why") {
  TempDir dir;
  std::string script = dir.file("same.tcl",
                                "ASNR-register-sensor a T\n"
                                "ASNR-register-goal b T\n"
                                "ASNR-register-skill s {{a T}} {{b T}}\n"
                                "ASNR-spread-for 50000\n");
  constexpr int kRuns = 8;
  std::vector<std::unique_ptr<asn::test::ChildProcess>> runs;
  for (int i = 0; i < kRuns; ++i)
    runs.push_back(std::make_unique<asn::test::ChildProcess>(
        std::vector<std::string>{asnr_bin(), "--script", script, "--log-dir", dir / "logs"},
        dir / ("err" + std::to_string(i) + ".txt")));
  int ran = 0;
  for (int i = 0; i < kRuns; ++i) {
    const int rc = runs[i]->wait();
    const std::string err = dir.slurp("err" + std::to_string(i) + ".txt");
    INFO("run " << i << ": " << err);
    if (rc == 0) {
      ++ran;
    } else {
      CHECK(rc == 1);
      CHECK(err.find("another registry same is running and writing its logs in ") != std::string::npos);
    }
  }
  CHECK(ran == 1);
  // The one that ran wrote its trace alone: every step once, each line whole (a line that is
  // not JSON throws).
  auto steps = step_records(dir / "logs/same.jsonl");
  CHECK(steps.size() == 50000);
  CHECK(steps.begin()->first == 1);
  CHECK(steps.rbegin()->first == 50000);
}
