// asna under faults and secrets, with real processes: the asna binary running a script, asnd
// spawning real registries. A registry killed with SIGKILL under asna's agents is reached
// again through asnd and given the agents as asna holds them; when nothing can come back the
// agents are retired with a clear error. asna proves the daemons' shared secret, and a wrong
// or missing one is a clear error naming the daemon.
#include <catch2/catch.hpp>

#include <dirent.h>
#include <signal.h>
#include <sys/stat.h>

#include <cstring>
#include <sstream>

#include "appcom/secret.hpp"
#include "rel.hpp"
#include "support/env_var.hpp"
#include "support/agent_client.hpp"

using asn::test::AgentClient;
using asn::test::ChildProcess;
using asn::test::Reply;

namespace {

const std::string kSecret = "correct horse battery staple";

using asn::test::EnvVar;

std::string secret_file(const rel::TempDir& dir, const std::string& name, const std::string& text, mode_t mode) {
  std::string path = dir.write(name, text);
  chmod(path.c_str(), mode);
  return path;
}

std::string daemon_address(std::uint16_t port) { return "127.0.0.1:" + std::to_string(port); }

// The pid of registry `name` as asnd lists it (0 if it does not), asking with the secret if given.
int registry_pid(std::uint16_t daemon, const std::string& name, const std::string& secret = "") {
  AgentClient a("127.0.0.1", daemon);
  if (!secret.empty() && appcom::authenticate(a.connection(), secret, std::chrono::seconds(30))) return 0;
  Reply r = a.request(0, "ASND-list", std::chrono::seconds(30));
  // One {NAME HOST PORT PID} element per registry.
  std::string text = r.text;
  for (char& c : text) c = c == '{' || c == '}' ? ' ' : c;
  std::istringstream words(text);
  std::string n, host, port, pid;
  while (words >> n >> host >> port >> pid) {
    if (n == name) return std::stoi(pid);
  }
  return 0;
}

// Runs the asna binary on script (written to dir), its stderr in dir/asna.err.
std::unique_ptr<ChildProcess> asna(const rel::TempDir& dir, const std::string& script,
                                   std::vector<std::string> options = {}) {
  std::vector<std::string> argv{rel::bin("asna")};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(dir.write("script.tcl", script));
  return std::make_unique<ChildProcess>(argv, dir / "asna.err");
}

// What every script starts with: the daemon's address, a bounded wait for a condition.
const std::string kPrelude = R"(
set at [list $::asna::daemon_host $::asna::daemon_port]
proc await {condition} {
    for {set i 0} {$i < 3000} {incr i} {
        if {[uplevel #0 [list expr $condition]]} return
        after 20 {set ::tick 1}; vwait ::tick
    }
    puts "timed out waiting for $condition"; exit 3
}
)";

// A socket that holds port and accepts nothing: connections queue and are never answered.
struct PortHolder {
  int fd = -1;
  explicit PortHolder(std::uint16_t port) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    int one = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 16) != 0) {
      ::close(fd);
      fd = -1;
    }
  }
  ~PortHolder() {
    if (fd >= 0) ::close(fd);
  }
};

std::uint16_t free_port() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// The pid of the process whose command line holds argv's words in a row, or 0: for the
// asnd an asna started, which no test holds a handle to.
int pid_with_command_line(const std::vector<std::string>& argv) {
  std::string want;
  for (const auto& a : argv) want += a + '\0';
  DIR* d = opendir("/proc");
  if (d == nullptr) return 0;
  int found = 0;
  while (dirent* e = readdir(d)) {
    if (found != 0 || e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/cmdline", std::ios::binary);
    std::string line((std::istreambuf_iterator<char>(in)), {});
    if (line.find(want) != std::string::npos) {
      found = std::atoi(e->d_name);
    }
  }
  closedir(d);
  return found;
}

}  // namespace

TEST_CASE("asna's agents are registered again when their registry is killed with SIGKILL, and the dude runs on") {
  rel::Asnd d;
  rel::TempDir run;
  EnvVar daemon("ASN_DAEMON", daemon_address(d.port).c_str());
  auto p = asna(run, kPrelude + R"(
set u [ASNA-become-unregistered-agent {*}$at dude]
set v [ASNA-become-sensor {*}$at dude door-is-open T]
set g [ASNA-become-goal {*}$at dude door-is-open T]
set k [ASNA-become-skill {*}$at dude open-door {{door-is-open F}} {{door-is-open T}} -max-invocations 3 \
           -body {main [list lappend ::ran $step]}]
set old [ASNA-send $u ASNR-info]
ASNA-send $u {ASNR-spread-for 2}
puts "ready"; flush stdout
# The registry is killed now. Commands wait while asna reconnects; one already sent fails.
await {![catch {ASNA-send $u ASNR-info} ::now] && $::now ne $::old}
ASNA-set-sensor $v F
ASNA-send $u {ASNR-set theta 1}
ASNA-send $u {ASNR-spread-for 1}
await {[info exists ::ran]}
puts "ran $::ran"
puts "agents [ASNA-agents]"
puts "registered [llength [ASNA-send $u ASNR-list-agents]]"
)");
  REQUIRE(p->read_line() == "ready");
  const int old_pid = registry_pid(d.port, "dude");
  REQUIRE(old_pid > 0);
  kill(old_pid, SIGKILL);
  CHECK(p->read_line() == "ran 1");
  CHECK(p->read_line() == "agents agent1 agent2 agent3 agent4");
  CHECK(p->read_line() == "registered 4");
  CHECK(p->wait() == 0);
  const int new_pid = registry_pid(d.port, "dude");
  CHECK(new_pid > 0);
  CHECK(new_pid != old_pid);
  const std::string err = run.slurp("asna.err");
  INFO(err);
  // "closed by ..." or, with data unread when it died, "... Connection reset by peer".
  CHECK(err.find("asna: connection to registry dude lost: ") != std::string::npos);
  CHECK(err.find("; reconnecting through the daemon at " + daemon_address(d.port)) != std::string::npos);
  const auto back = err.find("asna: registry dude back at 127.0.0.1:");
  CHECK(back != std::string::npos);
  CHECK(err.substr(back, err.find('\n', back) - back).find(" s, 4 agents registered again") != std::string::npos);
  // The new registry's trace: the agents as asna held them, the sensor value set after the
  // kill, and the skill selected and run again.
  const std::string jsonl = d.dir.slurp("logs/dude.jsonl");
  CHECK(jsonl.find("\"command\":\"ASNR-register-sensor door-is-open T\"") != std::string::npos);
  CHECK(jsonl.find("\"command\":\"ASNR-register-skill open-door {{door-is-open F}} {{door-is-open T}} {} "
                   "-max-invocations 3\"") != std::string::npos);
  CHECK(jsonl.find("\"command\":\"ASNR-update-sensor-value {door-is-open F}\"") != std::string::npos);
  CHECK(jsonl.find("{\"type\":\"execute\",\"step\":1,\"skill\":\"open-door\"}") != std::string::npos);
  CHECK(jsonl.find("\"type\":\"step\",\"step\":2,") == std::string::npos);
  // The killed registry's logs are kept beside, not overwritten.
  const std::string kept = d.dir.slurp("logs/dude.jsonl.1");
  CHECK(kept.find("\"type\":\"step\",\"step\":2,") != std::string::npos);
  CHECK(d.dir.slurp("logs/dude.log.1").find("**** Time Step [2]:") != std::string::npos);
  CHECK(d.log().find("an earlier run of registry dude left its logs here: kept as " + (d.dir / "logs/dude.log.1") +
                     " and " + (d.dir / "logs/dude.jsonl.1")) != std::string::npos);
  if (new_pid > 0) kill(new_pid, SIGTERM);
}

TEST_CASE("asnd killed too and its port taken: asna retires the agents with a clear error") {
  auto d = std::make_unique<rel::Asnd>();
  const std::uint16_t port = d->port;
  rel::TempDir run;
  EnvVar daemon("ASN_DAEMON", daemon_address(port).c_str());
  auto p = asna(run, kPrelude + R"(
set ::asna::reconnect_seconds 2
set u [ASNA-become-unregistered-agent {*}$at dude]
set v [ASNA-become-sensor {*}$at dude door-is-open T]
puts "ready"; flush stdout
await {[llength [ASNA-agents]] == 0}
catch {ASNA-set-sensor $v F} e
puts $e
)");
  REQUIRE(p->read_line() == "ready");
  const int reg = registry_pid(port, "dude");
  REQUIRE(reg > 0);
  d->proc->signal(SIGKILL);
  CHECK(d->proc->wait() == 128 + SIGKILL);
  // Nobody may start another asnd there: asna can only wait for an answer that never comes.
  PortHolder held(port);
  REQUIRE(held.fd >= 0);
  kill(reg, SIGKILL);
  const std::string gone = p->read_line();
  CHECK_THAT(gone, Catch::StartsWith("agent agent2 is gone: connection to registry dude lost: "));
  CHECK_THAT(gone, Catch::Contains("; no registry came back within 2 s (last attempt: the daemon at " +
                                   daemon_address(port) + " did not locate registry dude: no answer in time)"));
  CHECK(p->wait() == 0);
  CHECK_THAT(run.slurp("asna.err"), Catch::Contains("(2 agents gone)"));
}

TEST_CASE("asna with the daemons' secret registers and steps, with a wrong or missing one it gets a clear error") {
  rel::TempDir keys;
  const std::string secret = secret_file(keys, "secret", kSecret + "\n", 0600);
  const std::string wrong = secret_file(keys, "wrong", "not the secret at all, no", 0600);
  rel::Asnd d({"--secret-file", secret});
  EnvVar daemon("ASN_DAEMON", daemon_address(d.port).c_str());
  const std::string script = kPrelude + R"(
if {[catch {
    set u [ASNA-become-unregistered-agent {*}$at dude]
    set v [ASNA-become-sensor {*}$at dude door-is-open F]
    set k [ASNA-become-skill {*}$at dude open-door {{door-is-open F}} {{door-is-open T}}]
    puts "steps [ASNA-send $u {ASNR-spread-for 2}] [llength [ASNA-send $u ASNR-list-agents]]"
} e]} {
    puts "error: $e"
}
)";
  const std::string at = daemon_address(d.port);
  {
    rel::TempDir run;
    EnvVar s("ASN_SECRET_FILE", secret.c_str());
    auto p = asna(run, script);
    CHECK(p->read_line() == "steps 2 3");
    CHECK(p->wait() == 0);
  }
  const int pid = registry_pid(d.port, "dude", kSecret);
  CHECK(pid > 0);
  {
    rel::TempDir run;
    EnvVar s("ASN_SECRET_FILE", nullptr);
    auto p = asna(run, script, {"--secret-file", wrong});
    CHECK(p->read_line() == "error: cannot reach the daemon at " + at +
                                ": the shared-secret handshake failed: the server at " + at + " refused the secret");
    CHECK(p->wait() == 0);
  }
  {
    rel::TempDir run;
    EnvVar s("ASN_SECRET_FILE", nullptr);
    auto p = asna(run, script);
    CHECK(p->read_line() == "error: connection to " + at + " lost while waiting for the daemon at " + at +
                                " to locate registry dude: " + at +
                                " asks for a shared secret, and asna has none: set ASN_SECRET_FILE or start "
                                "asna with --secret-file FILE");
    CHECK(p->wait() == 0);
  }
  // The daemons kept running: the same registry serves the next asna, given the option
  // (in a run of its own: the first asna's agents left with it).
  {
    rel::TempDir run;
    EnvVar s("ASN_SECRET_FILE", nullptr);
    auto p = asna(run, script, {"--secret-file", secret});
    CHECK(p->read_line() == "steps 2 3");
    CHECK(p->wait() == 0);
  }
  CHECK(registry_pid(d.port, "dude", kSecret) == pid);
  CHECK(d.log().find("refused: it did not prove it holds the secret") != std::string::npos);
  if (pid > 0) kill(pid, SIGTERM);
}

TEST_CASE("asna refuses an unfit secret file at start-up, and hands its secret to an asnd it starts") {
  rel::TempDir keys;
  std::string err;
  const std::string loose = secret_file(keys, "loose", kSecret, 0644);
  const std::string tiny = secret_file(keys, "tiny", "tiny\n", 0600);
  const std::string script = keys.write("nothing.tcl", "puts hello\n");
  {
    EnvVar s("ASN_SECRET_FILE", loose.c_str());
    CHECK(asn::test::run_to_completion({rel::bin("asna"), script}, &err) == 1);
    CHECK_THAT(err, Catch::Contains("asna: ASN_SECRET_FILE (or --secret-file): secret file " + loose +
                                    " has mode 0644: it must be readable by its owner only (chmod 600 " + loose + ")"));
  }
  CHECK(asn::test::run_to_completion({rel::bin("asna"), "--secret-file", tiny, script}, &err) == 1);
  CHECK_THAT(err, Catch::Contains("holds 4 bytes: a secret needs at least 16"));
  CHECK(asn::test::run_to_completion({rel::bin("asna"), "--secret-file", keys / "missing", script}, &err) == 1);
  CHECK_THAT(err, Catch::Contains("cannot read secret file " + keys / "missing"));
  CHECK(asn::test::run_to_completion({rel::bin("asna"), "--secret-file"}, &err) == 2);
  CHECK_THAT(err, Catch::Contains("option --secret-file needs a FILE"));

  // Nobody at the address: asna starts asnd there, with its secret.
  const std::string secret = secret_file(keys, "secret", kSecret, 0600);
  const std::uint16_t port = free_port();
  rel::TempDir run;
  EnvVar daemon("ASN_DAEMON", daemon_address(port).c_str());
  EnvVar logs("ASN_LOG_DIR", (run / "logs").c_str());
  EnvVar s("ASN_SECRET_FILE", secret.c_str());
  auto p = asna(run, kPrelude + R"(
set u [ASNA-become-unregistered-agent {*}$at dude]
puts "steps [ASNA-send $u {ASNR-spread-for 1}]"
)");
  CHECK(p->read_line() == "steps 1");
  CHECK(p->wait() == 0);
  const int daemon_pid = pid_with_command_line({"--listen", daemon_address(port), "--secret-file", secret});
  CHECK(daemon_pid > 0);
  {  // It asks for the secret ...
    AgentClient rude("127.0.0.1", port);
    rude.send_request(0, "ASND-list");
    CHECK(rel::eventually([&] { rude.pump(std::chrono::milliseconds(50)); return rude.closed(); }));
  }
  // ... and its registry, spawned with it, too (asna's registration went through it).
  const int reg = registry_pid(port, "dude", kSecret);
  CHECK(reg > 0);
  if (reg > 0) kill(reg, SIGTERM);
  if (daemon_pid > 0) kill(daemon_pid, SIGTERM);
}

TEST_CASE("several asna started at once on a free address share the daemon one of them starts") {
  rel::TempDir run;
  const std::uint16_t port = free_port();
  EnvVar daemon("ASN_DAEMON", daemon_address(port).c_str());
  EnvVar logs("ASN_LOG_DIR", (run / "logs").c_str());
  const std::string script = run.write("script.tcl", kPrelude + R"(
set s [ASNA-become-sensor {*}$at crowd p[lindex $argv 0] T]
puts "registered [lindex $argv 0]"
)");
  std::vector<std::unique_ptr<ChildProcess>> ps;
  for (int i = 0; i < 4; ++i)
    ps.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{rel::bin("asna"), script, std::to_string(i)},
                                                run / ("asna" + std::to_string(i) + ".err")));
  for (int i = 0; i < 4; ++i) {
    INFO(run.slurp("asna" + std::to_string(i) + ".err"));
    CHECK(ps[i]->read_line() == "registered " + std::to_string(i));
    CHECK(ps[i]->wait() == 0);
  }
  const int daemon_pid = pid_with_command_line({"--listen", daemon_address(port)});
  REQUIRE(daemon_pid > 0);
  const int reg = registry_pid(port, "crowd");
  CHECK(reg > 0);
  if (reg > 0) kill(reg, SIGTERM);
  kill(daemon_pid, SIGTERM);
}

TEST_CASE("a daemon asna cannot start: its reason is in the error") {
  rel::TempDir run;
  EnvVar logs("ASN_LOG_DIR", (run / "logs").c_str());
  EnvVar s("ASN_SECRET_FILE", nullptr);
  // asnd refuses to listen beyond loopback without a secret; asna's error says so.
  auto p = asna(run, R"(
if {[catch {ASNA-become-unregistered-agent 0.0.0.0 )" + std::to_string(free_port()) + R"( dude} e]} { puts $e }
)");
  const std::string e = p->read_line();
  CHECK_THAT(e, Catch::Contains("failed to start (exit status 2: asnd: "));
  CHECK_THAT(e, Catch::Contains("--secret-file"));
  CHECK(p->wait() == 0);
}

TEST_CASE("asna run through a symlink starts the asnd beside its real executable") {
  // A user who links asna onto PATH: asnd is beside the file the link points to, not the link.
  rel::TempDir run;
  std::filesystem::create_directory(run / "bin");
  std::filesystem::create_symlink(rel::bin("asna"), run / "bin/asna");
  const std::uint16_t port = free_port();
  EnvVar daemon("ASN_DAEMON", daemon_address(port).c_str());
  EnvVar logs("ASN_LOG_DIR", (run / "logs").c_str());
  ChildProcess p({run / "bin/asna", run.write("script.tcl", kPrelude + R"(
set u [ASNA-become-unregistered-agent {*}$at dude]
puts "steps [ASNA-send $u {ASNR-spread-for 1}]"
)")},
                 run / "asna.err");
  CHECK(p.read_line() == "steps 1");
  CHECK(p.wait() == 0);
  INFO(run.slurp("asna.err"));
  const int daemon_pid = pid_with_command_line({"--listen", daemon_address(port)});
  REQUIRE(daemon_pid > 0);
  std::error_code ec;
  CHECK(std::filesystem::read_symlink("/proc/" + std::to_string(daemon_pid) + "/exe", ec) ==
        std::filesystem::canonical(rel::bin("asnd")));
  const int reg = registry_pid(port, "dude");
  CHECK(reg > 0);
  // The daemon asna started logs beside the registries' logs, its registries' process logs too.
  const std::string daemon_log = run.slurp("logs/asnd@" + std::to_string(port) + ".log");
  CHECK(daemon_log.find("listening on " + daemon_address(port)) != std::string::npos);
  CHECK(daemon_log.find("spawning registry dude") != std::string::npos);
  CHECK(daemon_log.find("asnr[" + std::to_string(reg) + "]") != std::string::npos);
  if (reg > 0) kill(reg, SIGTERM);
  kill(daemon_pid, SIGTERM);
}

TEST_CASE("asna says so when it starts a daemon, which runs on after it, and where its log is") {
  // It used to start one without a word: the daemon ran on unseen after asna exited.
  rel::TempDir run;
  const std::uint16_t port = free_port();
  EnvVar daemon("ASN_DAEMON", daemon_address(port).c_str());
  EnvVar logs("ASN_LOG_DIR", (run / "logs").c_str());
  const std::string script = kPrelude + R"(
set u [ASNA-become-unregistered-agent {*}$at dude]
puts "steps [ASNA-send $u {ASNR-spread-for 1}]"
)";
  auto first = asna(run, script);
  CHECK(first->read_line() == "steps 1");
  CHECK(first->wait() == 0);
  const std::string err = run.slurp("asna.err");
  CHECK(err == "asna: no daemon answered at " + daemon_address(port) +
                   ", so asna started one there; it keeps running after asna exits (its log: " +
                   std::filesystem::absolute(run / "logs").string() + "/asnd@" + std::to_string(port) +
                   ".log)\n");
  // The next asna finds it running, and has nothing to say.
  auto second = asna(run, script);
  CHECK(second->read_line() == "steps 1");
  CHECK(second->wait() == 0);
  CHECK(run.slurp("asna.err") == err);  // appended to: the first asna's words alone
  const int daemon_pid = pid_with_command_line({"--listen", daemon_address(port)});
  REQUIRE(daemon_pid > 0);
  const int reg = registry_pid(port, "dude");
  if (reg > 0) kill(reg, SIGTERM);
  kill(daemon_pid, SIGTERM);
}
