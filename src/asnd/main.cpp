// asnd: parse the command line, listen, become a daemon, then serve until
// SIGTERM or SIGINT. Signals arrive through a signalfd, so the reaping of
// children happens in the event loop like everything else.
#include <fcntl.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <asn/version.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "appcom/endpoint.hpp"
#include "appcom/event_loop.hpp"
#include "appcom/listener.hpp"
#include "appcom/secret.hpp"
#include "appcom/log.hpp"
#include "asnd/config.hpp"
#include "asnd/daemon.hpp"
#include "asnd/detach.hpp"
#include "asnd/options.hpp"
#include "asnd/pidfile.hpp"

namespace {

namespace fs = std::filesystem;

int fail(int status, const std::string& message) {
  std::fprintf(stderr, "asnd: %s\n", message.c_str());
  return status;
}

// A bad option or option value: the reason, then where to read more.
int bad_usage(const std::string& message) {
  std::fprintf(stderr, "asnd: %s\nTry 'asnd --help'.\n", message.c_str());
  return 2;
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// Whole milliseconds, rounded up: a timeout above 0 s never becomes 0 ms.
std::chrono::milliseconds milliseconds_of(double seconds) {
  return std::chrono::milliseconds{static_cast<long>(std::ceil(seconds * 1000))};
}

// The registry executable beside this one: the two are built and installed together.
std::string default_asnr() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "asnr";
  return (self.parent_path() / "asnr").string();
}

// Empty when `program` is a file this process may run (a bare name is
// looked up in PATH, as the spawn's execvp does); otherwise why not.
std::string not_runnable(const std::string& program) {
  auto check = [](const std::string& path) -> std::string {
    std::error_code ec;
    if (!fs::exists(path, ec)) return "no such file";
    if (fs::is_directory(path, ec)) return "a directory, not a program";
    if (access(path.c_str(), X_OK) != 0) return std::strerror(errno);
    return "";
  };
  if (program.find('/') != std::string::npos) return check(program);
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t at = 0; at <= dirs.size();) {
    std::size_t end = dirs.find(':', at);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = dirs.substr(at, end - at);
    if (check((dir.empty() ? std::string(".") : dir) + "/" + program).empty()) return "";
    at = end + 1;
  }
  return "not found in PATH";
}

bool wildcard(const std::string& host) { return host.empty() || host == "*" || host == "0.0.0.0" || host == "::"; }

// "appcom: cannot bind 127.0.0.1:9500: Address already in use" -> "address already in use"
std::string reason_of(const std::string& why) {
  auto colon = why.rfind(": ");
  std::string r = colon == std::string::npos ? why : why.substr(colon + 2);
  if (!r.empty() && r[0] >= 'A' && r[0] <= 'Z' && (r.size() < 2 || r[1] < 'A' || r[1] > 'Z'))
    r[0] = static_cast<char>(r[0] - 'A' + 'a');
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  asnd::Options opt = asnd::parse_options(argc, argv);
  switch (opt.action) {
    case asnd::Options::Action::help:
      std::fputs(asnd::usage(), stdout);
      return 0;
    case asnd::Options::Action::version:
      std::printf("asnd %s\n", asn::kVersion);
      return 0;
    case asnd::Options::Action::bad:
      return bad_usage(opt.error);
    case asnd::Options::Action::run:
      break;
  }

  appcom::Log log("asnd");
  appcom::Log::Level level;
  if (!appcom::Log::parse_level(opt.log_level, level))
    return bad_usage("bad log level '" + opt.log_level + "': expected debug, info, warn or error");
  log.set_level(level);

  appcom::Endpoint at;
  std::string err;
  if (!appcom::parse_endpoint(opt.listen, at, err)) return bad_usage("bad --listen address: " + err);

  asnd::Settings settings;
  if (!opt.config.empty() && !asnd::load_config(opt.config, settings.config, err)) return fail(2, err);
  settings.asnr = opt.asnr.empty() ? default_asnr() : absolute(opt.asnr);
  settings.spawn_timeout = milliseconds_of(opt.spawn_timeout);
  settings.info_timeout = milliseconds_of(opt.info_timeout);
  settings.frame_timeout = milliseconds_of(opt.frame_timeout);
  settings.max_connections = opt.max_connections;
  settings.max_registries = opt.max_registries;
  if (!opt.secret_file.empty()) {
    settings.secret_file = absolute(opt.secret_file);
    if (!appcom::load_secret(settings.secret_file, settings.secret, err)) return fail(2, err);
  } else if (std::string unresolved; !appcom::is_loopback_host(at.host, &unresolved)) {
    // A mistyped name is not a reason to ask for a secret.
    if (!unresolved.empty())
      return fail(1, "cannot listen on " + appcom::format_endpoint(at.host, at.port) + ": " + reason_of(unresolved));
    return fail(2, "listening on " + appcom::format_endpoint(at.host, at.port) +
                       ", beyond loopback, needs --secret-file FILE: every connection must then prove it "
                       "holds the secret");
  }
  if (settings.secret_file.empty()) {
    const std::string host = settings.config.host_passing_secret_file();
    if (!host.empty()) {
      if (settings.config.spawns.count(host))
        return fail(2, "the spawn line for " + host + " in " + opt.config +
                           " passes {secret-file}, and asnd has no --secret-file to pass");
      return fail(2, "the default spawn command, which registries on " + host +
                         " take, passes {secret-file}, and asnd has no --secret-file to pass (a registry "
                         "listening beyond loopback needs the secret; or give " + host + " a spawn line)");
    }
  }

  if (!opt.log_dir.empty()) {
    std::string dir = absolute(opt.log_dir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return fail(1, "cannot create log directory " + dir + ": " + ec.message());
    setenv("ASN_LOG_DIR", dir.c_str(), 1);
  }
  const char* log_dir = std::getenv("ASN_LOG_DIR");
  settings.log_dir = log_dir && *log_dir ? log_dir : "asn-logs";

  int log_fd = -1;
  const std::string log_path = opt.log_file.empty() ? std::string() : absolute(opt.log_file);
  settings.log_file = log_path;
  if (!log_path.empty()) {
    log_fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) return fail(1, "cannot open log file " + log_path + ": " + std::strerror(errno));
  }
  const std::string pidfile = opt.pidfile.empty() ? std::string() : absolute(opt.pidfile);

  std::error_code ec;
  auto listener = appcom::Listener::listen(at.host, at.port, ec, &err);
  if (!listener)
    return fail(1, "cannot listen on " + appcom::format_endpoint(at.host, at.port) + ": " + reason_of(err));
  const std::string address = listener->address();

  appcom::Endpoint bound;
  appcom::parse_endpoint(address, bound, err);
  std::string local_host = bound.host;
  if (wildcard(at.host)) local_host = at.host == "::" ? "::1" : "127.0.0.1";
  settings.daemon_address = appcom::format_endpoint(local_host, bound.port);
  settings.advertise_host = settings.config.advertise;
  if (settings.advertise_host.empty()) {
    char name[256] = {0};
    settings.advertise_host = wildcard(at.host) && gethostname(name, sizeof name - 1) == 0 ? name : local_host;
  }

  // In the foreground, the stderr asnd was started with, kept for a log
  // file that cannot be written: that is where someone reads.
  int user_stderr = -1;
  if (!opt.foreground) {
    asnd::detach(log_fd);
  } else if (log_fd >= 0) {
    user_stderr = fcntl(2, F_DUPFD_CLOEXEC, 3);
    dup2(log_fd, 2);
  }
  if (log_fd > 2) close(log_fd);
  // The registries asnd starts learn who started them: one whose asnd is gone
  // before it calls back has nobody to be found by, and stops.
  setenv("ASN_ASND_PID", std::to_string(getpid()).c_str(), 1);
  std::clearerr(stderr);  // from here on, an error on stderr is the log file's

  // Signals: read from a signalfd in the loop; children start with the old mask.
  sigset_t handled, old;
  sigemptyset(&handled);
  for (int s : {SIGCHLD, SIGTERM, SIGINT, SIGHUP}) sigaddset(&handled, s);
  sigprocmask(SIG_BLOCK, &handled, &old);
  signal(SIGPIPE, SIG_IGN);
  signal(SIGXFSZ, SIG_IGN);  // a log past a file-size limit fails its writes, not asnd
  settings.child_mask = old;
  int sfd = signalfd(-1, &handled, SFD_NONBLOCK | SFD_CLOEXEC);
  if (sfd < 0) {
    std::string msg = std::string("asnd: cannot create a signalfd: ") + std::strerror(errno);
    asnd::detach_failed(msg);
    return fail(1, msg.substr(6));
  }
  if (!pidfile.empty() && !asnd::write_pidfile(pidfile, err)) {
    asnd::detach_failed("asnd: " + err);
    return fail(1, err);
  }

  appcom::EventLoop loop;
  int status = 0;
  {
    asnd::Daemon daemon(loop, *listener, log, settings);
    loop.watch(sfd, appcom::EventLoop::kReadable, [&](int, int) {
      signalfd_siginfo si;
      while (read(sfd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
        if (si.ssi_signo == SIGCHLD) {
          int st;
          pid_t pid;
          while ((pid = waitpid(-1, &st, WNOHANG)) > 0) daemon.child_exited(pid, st);
        } else if (si.ssi_signo == SIGHUP) {
          log.info("SIGHUP ignored: restart asnd to read a changed configuration");
        } else {
          log.info(std::string("stopping on ") + strsignal(static_cast<int>(si.ssi_signo)));
          loop.stop();
        }
      }
    });
    log.info(std::string("asnd ") + asn::kVersion + " listening on " + address + ", registries call back at " +
             settings.daemon_address + ", registry executable " + settings.asnr);
    // The log goes on silently when a write fails. This line is always
    // written, so it shows whether the log file takes lines at all (a full
    // disk, /dev/full): if not, say so once, to whoever started asnd.
    const int write_error = errno;
    std::string warnings;
    if (!log_path.empty() && std::ferror(stderr))
      warnings = "asnd: cannot write the log file " + log_path + ": " + std::strerror(write_error ? write_error : EIO) +
             "; asnd runs on, and what it logs is lost";
    // A mistyped --asnr would otherwise show only when the first spawn fails.
    if (const std::string why = not_runnable(settings.asnr); !why.empty()) {
      const std::string warning = "registry executable " + settings.asnr + ": " + why +
                                  "; starting a registry on this machine fails until it is there (--asnr)";
      log.warn(warning);
      warnings += (warnings.empty() ? "" : "\n") + ("asnd: warning: " + warning);
    }
    if (opt.foreground) {
      // Before the address: whoever waits for that line has the warning too.
      if (!warnings.empty() && user_stderr >= 0) dprintf(user_stderr, "%s\n", warnings.c_str());
      std::printf("%s\n", address.c_str());
      std::fflush(stdout);
    } else {
      asnd::detach_ready(address, warnings);
    }
    if (user_stderr >= 0) close(user_stderr);
    loop.run();
    loop.unwatch(sfd);
  }
  close(sfd);
  asnd::remove_pidfile(pidfile);
  log.info("stopped");
  return status;
}
