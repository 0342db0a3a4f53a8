// asnr: one registry/dispatcher, holding one dude's skill network.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/stat.h>
#include <tcl.h>
#include <unistd.h>

#include "appcom/connection.hpp"
#include "appcom/log.hpp"
#include "appcom/secret.hpp"
#include "asn/dispatcher/options.hpp"
#include "asn/dispatcher/script.hpp"
#include "asn/dispatcher/server.hpp"
#include "asn/version.hpp"

namespace {

volatile bool g_stop = false;
volatile bool g_hangup = false;
// How long a registry asnd spawned waits for the one of its name that holds its logs.
constexpr std::chrono::seconds kTakenWait{5};

void on_signal(int) { g_stop = true; }
void on_hangup(int) { g_hangup = true; }

// A registry asnd started that cannot start tells asnd why (another registry
// of its name holds its logs, say), so the agents waiting for it read the
// reason in their answer, not only an exit status. Best effort: a second at most.
void tell_daemon(const appcom::Endpoint& daemon, const std::string& secret, const std::string& name,
                 const std::string& why) {
  const auto limit = std::chrono::milliseconds(1000);
  std::error_code ec;
  auto c = appcom::Connection::connect(daemon.host, daemon.port, limit, ec);
  if (!c || (!secret.empty() && appcom::authenticate(*c, secret, limit))) return;
  const std::string pid = std::to_string(::getpid());
  const char* words[] = {"ASND-registry-failed", name.c_str(), pid.c_str(), why.c_str()};
  char* list = Tcl_Merge(4, words);
  appcom::Frame f, reply;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.seq = c->next_seq();
  f.payload = list;
  Tcl_Free(list);
  c->request(f, reply, limit);
}

// Whether descriptor fd is a regular file that is also descriptor other (none when other < 0).
bool same_regular_file(int fd, int other) {
  struct stat a, b;
  if (other < 0 || fstat(fd, &a) != 0 || fstat(other, &b) != 0) return false;
  return S_ISREG(a.st_mode) && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

int main(int argc, char** argv) {
  asn::reg::Options opt;
  std::string err;
  if (!asn::reg::parse_options(argc, argv, opt, err)) {
    std::fprintf(stderr, "asnr: %s\n%s", err.c_str(), asn::reg::kUsage);
    return 2;
  }
  if (opt.help) {
    std::fputs(asn::reg::kUsage, stdout);
    std::fputs(asn::reg::kHelp, stdout);
    return 0;
  }
  if (opt.version) {
    std::printf("asnr %s\n", asn::kVersion);
    return 0;
  }
  appcom::Log plog("asnr");
  if (!opt.log_file.empty() && !plog.open(opt.log_file, err)) {
    std::fprintf(stderr, "asnr: %s\n", err.c_str());
    return 1;
  }
  std::signal(SIGPIPE, SIG_IGN);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, reported as a full disk's is;
  // by default the signal sent with it would kill the registry.
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // A hangup (a closed terminal, a log rotation's kill -HUP) used to kill the
  // registry on the spot, its agents cut off and the turn's log lines lost. A
  // served registry ignores it, as asnd does; a script stops as on SIGINT.
  std::signal(SIGHUP, opt.script.empty() ? on_hangup : on_signal);
  if (!opt.script.empty()) {
    asn::reg::ScriptOptions so{opt.script, opt.name, opt.log_dir, opt.keep_going, &g_stop};
    return asn::reg::run_script(so, plog, stderr);
  }

  std::string secret;
  if (!opt.secret_file.empty() && !appcom::load_secret(opt.secret_file, secret, err)) {
    std::fprintf(stderr, "asnr: %s\n", err.c_str());
    return 2;
  }
  asn::reg::Server server(opt.name, plog);
  const bool spawned = opt.daemon && std::getenv("ASN_ASND_PID") != nullptr;
  bool ok = server.listen(opt.listen, err) && server.open_logs(opt.log_dir, err);
  if (!ok && spawned && server.logs_taken()) {
    // A registry that outlived its asnd registers again with the next one within a second or
    // so; a request that new asnd got before then spawned this one, which finds the logs
    // taken. Given the time, the other registry comes back, asnd sends the request there and
    // stops this one. (This one used to fail at once, and so did the request.)
    plog.info(err + "; waiting up to " + std::to_string(kTakenWait.count()) +
              " s for it to register with asnd, which then stops this registry");
    const auto until = std::chrono::steady_clock::now() + kTakenWait;
    while (!ok && server.logs_taken() && !g_stop && std::chrono::steady_clock::now() < until) {
      ::usleep(50 * 1000);
      ok = server.open_logs(opt.log_dir, err);
    }
    if (!ok && g_stop) {
      plog.info("registry " + opt.name + " stopped before it started: the other one serves its name");
      return 0;
    }
  }
  if (!ok) {
    if (!plog.to_stderr()) plog.error(err);  // on stderr it is said once, as below
    std::fprintf(stderr, "asnr: %s\n", err.c_str());
    if (opt.daemon) tell_daemon(*opt.daemon, secret, opt.name, err);
    return 1;
  }
  server.set_limits(opt.max_connections, std::chrono::milliseconds(static_cast<long>(opt.frame_timeout * 1000)));
  if (!secret.empty()) server.set_secret(secret);
  if (opt.daemon) server.use_daemon(*opt.daemon);
  if (const char* spawner = std::getenv("ASN_ASND_PID")) {
    const long pid = std::strtol(spawner, nullptr, 10);
    if (opt.daemon && pid > 1) server.set_spawner(static_cast<pid_t>(pid));
  }
  unsetenv("ASN_ASND_PID");  // not for whatever the registry might start
  std::string where = server.info();
  where[where.find(' ')] = ':';
  // On a file that is also the process log (asnd's --log, which a template's command keeps as
  // its stdout) the line would only repeat the timed one below, without its time.
  if (!same_regular_file(1, opt.log_file.empty() ? 2 : -1)) {
    std::printf("asnr %s listening on %s\n", opt.name.c_str(), where.c_str());
    std::fflush(stdout);
  }
  plog.info("registry " + opt.name + " listening on " + where);
  server.run(g_stop, &g_hangup);
  plog.info("registry " + opt.name + " stopped");
  return server.refused() ? 1 : 0;
}
