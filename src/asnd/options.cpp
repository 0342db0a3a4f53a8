// Plain long options, each checked as it is read so the error names it.
#include "asnd/options.hpp"

#include <cctype>
#include <cstdlib>
#include <vector>

namespace asnd {
namespace {

// strtod and strtoull skip leading blanks but stop at trailing ones, so
// " 5" would pass where "5 " does not: every number is refused with either.
bool padded(const std::string& text) {
  return !text.empty() && (std::isspace(static_cast<unsigned char>(text.front())) ||
                           std::isspace(static_cast<unsigned char>(text.back())));
}

bool parse_seconds(const std::string& text, double& out) {
  if (text.empty() || padded(text)) return false;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !(v > 0) || v > 86400) return false;
  out = v;
  return true;
}

}  // namespace

Options parse_options(int argc, char** argv) {
  Options o;
  auto bad = [&o](const std::string& why) {
    o.action = Options::Action::bad;
    o.error = why;
    return o;
  };
  bool help = false, version = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("-", 0) != 0) return bad("unexpected argument '" + a + "': asnd takes options only");
    std::string value;
    bool has_value = false;
    if (auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
      has_value = true;
    }
    if (a == "-h") a = "--help";
    if (a == "--help" || a == "--version" || a == "--foreground") {
      if (has_value) return bad("option " + a + " takes no value");
      if (a == "--help") help = true;
      else if (a == "--version") version = true;
      else o.foreground = true;
      continue;
    }
    static const std::vector<std::string> with_value = {
        "--listen", "--log", "--log-level", "--pidfile", "--config", "--asnr", "--log-dir",
        "--spawn-timeout", "--info-timeout", "--frame-timeout", "--max-connections", "--max-registries",
        "--secret-file"};
    bool known = false;
    for (const std::string& k : with_value) known = known || a == k;
    if (!known) return bad("unknown option '" + a + "'");
    if (!has_value) {
      if (i + 1 >= argc) return bad("option " + a + " needs a value");
      value = argv[++i];
    }
    if (value.empty()) return bad("option " + a + " needs a non-empty value");
    if (a == "--listen") o.listen = value;
    else if (a == "--log") o.log_file = value;
    else if (a == "--log-level") o.log_level = value;
    else if (a == "--pidfile") o.pidfile = value;
    else if (a == "--config") o.config = value;
    else if (a == "--asnr") o.asnr = value;
    else if (a == "--log-dir") o.log_dir = value;
    else if (a == "--secret-file") o.secret_file = value;
    else if (a == "--max-connections" || a == "--max-registries") {
      char* end = nullptr;
      unsigned long long n = std::strtoull(value.c_str(), &end, 10);
      if (padded(value) || value[0] == '-' || *end != '\0' || n < 1 || n > 1000000)
        return bad("option " + a + " expects a whole number from 1 to 1000000, not '" + value + "'");
      (a == "--max-connections" ? o.max_connections : o.max_registries) = static_cast<std::size_t>(n);
    } else if (a == "--spawn-timeout" || a == "--info-timeout" || a == "--frame-timeout") {
      double& slot = a == "--spawn-timeout" ? o.spawn_timeout
                     : a == "--info-timeout" ? o.info_timeout
                                             : o.frame_timeout;
      if (!parse_seconds(value, slot))
        return bad("option " + a + " expects a number of seconds above 0 and at most 86400, not '" + value +
                   "'");
    }
  }
  // Only now: "asnd --help extra" is a mistake to point out, not a request for help.
  if (help) o.action = Options::Action::help;
  else if (version) o.action = Options::Action::version;
  return o;
}

const char* usage() {
  return "Usage: asnd [OPTION...]\n"
         "       asnd --help | --version\n"
         "\n"
         "The Build-a-Dude daemon: locates registries by name for the agents that ask,\n"
         "and starts the ones that are not running yet.\n"
         "\n"
         "  --listen HOST:PORT     address to listen on (default 127.0.0.1:9500; port 0 picks\n"
         "                         a free one); the address is printed once asnd listens\n"
         "  --foreground           stay in the foreground (default: become a daemon; the\n"
         "                         command returns once the daemon listens)\n"
         "  --log FILE             append the log to FILE (default: stderr, nothing once\n"
         "                         daemonized); spawned registries' output goes there too\n"
         "  --log-level LEVEL      debug, info (default), warn or error\n"
         "  --pidfile FILE         write asnd's pid to FILE, removed when asnd exits\n"
         "  --config FILE          where registries are spawned, and how (see docs/asnd.md)\n"
         "  --asnr PATH            the registry executable (default: asnr beside asnd)\n"
         "  --log-dir DIR          sets ASN_LOG_DIR, where spawned registries write logs\n"
         "  --spawn-timeout SECS   how long a spawned registry has to call back (default 10)\n"
         "  --info-timeout SECS    how long a registry has to give its address (default 5)\n"
         "  --frame-timeout SECS   a peer that starts a frame and does not finish it within\n"
         "                         SECS is dropped (default 10)\n"
         "  --secret-file FILE     a shared secret (mode 0600) every connection must prove it\n"
         "                         holds; required to listen beyond loopback, and handed\n"
         "                         to the registries asnd starts\n"
         "  --max-connections N    connections held at once (default 1024, lowered to fit\n"
         "                         the descriptor limit); a new one then takes the place\n"
         "                         of the one idle longest, or is closed if none is idle\n"
         "  --max-registries N     registries running or starting at once (default 256);\n"
         "                         a request for another name is refused\n"
         "  --help                 show this text\n"
         "  --version              show the version\n"
         "\n"
         "Requests (Tcl commands in appcom string frames):\n"
         "  ASND-registry-info NAME                  -> HOST PORT of registry NAME\n"
         "  ASND-register-registry NAME HOST PORT PID -> ok (from a registry)\n"
         "  ASND-registry-failed NAME PID MESSAGE    -> ok (from a registry that cannot start)\n"
         "  ASND-list                                -> {NAME HOST PORT PID} ...\n"
         "  ASND-ping                                -> pong\n";
}

}  // namespace asnd
