// Spawning the real asnr through a configured template. What the template
// runs in ssh's place is a script that records the host it was asked to
// reach, then runs the rest of its arguments on this machine, as ssh would
// run them on the other one (this machine has no second host to reach).
#include <signal.h>

#include <catch2/catch.hpp>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "harness.hpp"

using namespace asnd_test;

namespace {

const char* kSshHere =
    "#!/bin/sh\n"
    "# ssh-here HOST COMMAND ARG...: what ssh would do, here.\n"
    "echo \"$1\" >> \"$ASN_LOG_DIR/hosts\"\n"
    "shift\n"
    "exec \"$@\"\n";

// after-asnd COMMAND ARG...: runs the command once the asnd that started it is gone.
const char* kAfterAsnd =
    "#!/bin/sh\n"
    "while kill -0 \"$ASN_ASND_PID\" 2>/dev/null; do sleep 0.05; done\n"
    "exec \"$@\"\n";

}  // namespace

TEST_CASE("a registry whose asnd is gone before it calls back stops, rather than retrying for ever") {
  TempDir scratch;
  std::string wrapper = scratch.write("after-asnd", kAfterAsnd, true);
  std::string conf = scratch.write(
      "dudes.conf", "spawn local " + wrapper + " {asnr} --name {name} --daemon {daemon} --listen 127.0.0.1:0\n");
  Asnd d({"--config", conf});
  auto asker = send_request(d.address, "ASND-registry-info late");
  REQUIRE(eventually([&] { return d.spawns("late").size() == 1; }));
  const pid_t pid = d.spawns("late")[0].pid;
  const pid_t asnd = d.proc->pid();
  d.proc->signal(SIGKILL);
  CHECK(d.proc->wait() == 128 + SIGKILL);
  d.proc.reset();  // gone: nothing for the fixture to stop
  // The registry starts now, finds no asnd, and nobody can be sent to it: it stops.
  CHECK(eventually([&] { return !running(pid); }));
  CHECK(eventually([&] { return d.log().find("asnd is gone and no agent is left: the registry stops") != std::string::npos; }));
  CHECK(d.log().find("the asnd that started this registry (pid " + std::to_string(asnd) + ") is gone") !=
        std::string::npos);
}

TEST_CASE("registries the config file places on another host are spawned through its template") {
  TempDir scratch;
  std::string ssh = scratch.write("ssh-here", kSshHere, true);
  std::string conf = scratch.write("dudes.conf",
                                   "registry far-* on render-3   # the dudes on the farm\n"
                                   "registry other on render-9\n"
                                   "spawn render-3 " + ssh + " {host} {asnr} --name {name} --daemon {daemon} --listen 127.0.0.1:0\n"
                                   "spawn * " + ssh + " {host} {asnr} --name {name} --daemon {daemon-host}:{daemon-port} --listen 127.0.0.1:0\n"
                                   "advertise 127.0.0.1\n");
  Asnd d({"--config", conf});

  appcom::Frame reply = ask(d.address, "ASND-registry-info far-1");
  INFO(reply.payload << "\n" << d.log());
  REQUIRE_FALSE(reply.has(appcom::kError));
  auto at = split(reply.payload);
  REQUIRE(at.size() == 2);
  d.check_is_registry(at, "far-1");
  TempDir& logs_dir = d.dir;
  CHECK(logs_dir.read("logs/hosts") == "render-3\n");
  REQUIRE(d.spawns("far-1").size() == 1);
  CHECK(d.spawns("far-1")[0].command ==
        ssh + " render-3 " + bin("asnr") + " --name far-1 --daemon " + d.address + " --listen 127.0.0.1:0");
  CHECK(d.log().find("spawning registry far-1 on render-3") != std::string::npos);
  CHECK(d.log().find(ssh + " render-3 ") != std::string::npos);
  // The template's command writes its stdout into asnd's log: the registry's address is there
  // once, in its timed process log line, not a second time without a time.
  CHECK(d.log().find("registry far-1 listening on 127.0.0.1:") != std::string::npos);
  CHECK(d.log().find("asnr far-1 listening on") == std::string::npos);

  // A host without a spawn line of its own takes "spawn *".
  CHECK_FALSE(ask(d.address, "ASND-registry-info other").has(appcom::kError));
  CHECK(logs_dir.read("logs/hosts") == "render-3\nrender-9\n");

  // A name no line places is spawned locally, without the template.
  CHECK_FALSE(ask(d.address, "ASND-registry-info near").has(appcom::kError));
  CHECK(logs_dir.read("logs/hosts") == "render-3\nrender-9\n");
  CHECK(list_registries(d.address).size() == 3);
}

TEST_CASE("a template whose command cannot be found is reported to the asker") {
  TempDir scratch;
  std::string conf = scratch.write("dudes.conf",
                                   "registry * on nowhere\n"
                                   "spawn nowhere no-such-ssh-command-here {host} asnr --name {name}\n");
  Asnd d({"--config", conf});
  appcom::Frame reply = ask(d.address, "ASND-registry-info far-1");
  REQUIRE(reply.has(appcom::kError));
  CHECK(reply.payload.find("asnd: cannot spawn registry far-1: cannot execute no-such-ssh-command-here: "
                           "No such file or directory (command: no-such-ssh-command-here nowhere asnr --name far-1)") ==
        0);
}
