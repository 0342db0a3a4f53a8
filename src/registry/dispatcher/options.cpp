#include "asn/dispatcher/options.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "appcom/registry_name.hpp"
#include "appcom/secret.hpp"

namespace asn::reg {

const char kUsage[] =
    "usage: asnr --name NAME [--listen HOST:PORT] [--daemon HOST:PORT] [--log-dir DIR] [--log FILE]\n"
    "            [--max-connections N] [--frame-timeout SECS] [--secret-file FILE]\n"
    "       asnr --script FILE [--name NAME] [--keep-going] [--log-dir DIR] [--log FILE]\n"
    "       asnr --help | --version\n";

const char kHelp[] =
    "\n"
    "The Build-a-Dude registry: holds one skill network (one dude), registers its\n"
    "sensor, goal, skill and control agents, spreads activation step by step, tells\n"
    "the selected skill to execute, and logs every step. Normally started by asnd.\n"
    "\n"
    "  --name NAME            the registry's name; its logs are NAME.log and NAME.jsonl\n"
    "                         (letters, digits, '-', '_' and '.', at most 64, as asnd takes them)\n"
    "  --listen HOST:PORT     where agents connect (default 127.0.0.1:0, a free port);\n"
    "                         'asnr NAME listening on HOST:PORT' is printed once it listens\n"
    "  --daemon HOST:PORT     the asnd to register with (and to register with again\n"
    "                         whenever that connection breaks)\n"
    "  --log-dir DIR          where the logs go (default $ASN_LOG_DIR, else ./asn-logs;\n"
    "                         created if missing)\n"
    "  --log FILE             the process log, with wall-clock times (default stderr)\n"
    "  --max-connections N    connections held at once (default 1024, lowered to fit\n"
    "                         the descriptor limit); more are closed with a log line\n"
    "  --frame-timeout SECS   drop a peer that leaves a frame unfinished this long\n"
    "                         (default 10)\n"
    "  --secret-file FILE     a shared secret (mode 0600 or 0400) every connection must\n"
    "                         prove it holds; required to listen beyond loopback\n"
    "  --script FILE          no network: evaluate FILE's registry-side commands in\n"
    "                         order, print what they answer, write the same logs\n"
    "                         (NAME defaults to FILE's base name without extension)\n"
    "  --keep-going           (with --script) report a failing command and go on\n"
    "  --help                 show this text\n"
    "  --version              show the version\n"
    "Every --opt VALUE may be written --opt=VALUE.\n"
    "\n"
    "Exit status: 0 ok; 1 a runtime failure or (with --script) a failing command,\n"
    "reported as FILE:LINE: message; 2 a usage error. SIGINT and SIGTERM stop it cleanly;\n"
    "SIGHUP is ignored (logged) by a served registry and stops a --script run.\n"
    "The commands agents send (ASNR-register-skill, ASNR-spread-for, ASNR-set, ...)\n"
    "are listed in docs/asnr.md.\n";

bool parse_options(int argc, char** argv, Options& out, std::string& err) {
  const char* env = std::getenv("ASN_LOG_DIR");
  out.log_dir = env && *env ? env : "./asn-logs";
  bool listen_given = false;
  std::vector<std::string> seen;  // the options given, for those that need a server
  auto given = [&](const char* option) { return std::find(seen.begin(), seen.end(), option) != seen.end(); };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    // --opt=VALUE is --opt VALUE, as asnd and asna take it.
    std::optional<std::string> inline_value;
    if (const auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = a.substr(eq + 1);
      a.resize(eq);
    }
    seen.push_back(a);
    auto value = [&](std::string& dst) {
      if (inline_value) {
        dst = *inline_value;
        inline_value.reset();
        return true;
      }
      if (i + 1 >= argc) {
        err = "option " + a + " needs a value";
        return false;
      }
      dst = argv[++i];
      return true;
    };
    // An empty word names no file, folder or address (an unset variable, say), as asnd says.
    auto nonempty = [&](std::string& dst) {
      if (!value(dst)) return false;
      if (!dst.empty()) return true;
      err = "option " + a + " needs a non-empty value";
      return false;
    };
    auto endpoint = [&](appcom::Endpoint& dst) {
      std::string text;
      if (!nonempty(text)) return false;
      std::string why;
      if (!appcom::parse_endpoint(text, dst, why)) {
        err = "bad address for " + a + ": " + why;
        return false;
      }
      return true;
    };
    if (a == "--help" || a == "-h") {
      out.help = true;
    } else if (a == "--version") {
      out.version = true;
    } else if (a == "--keep-going") {
      out.keep_going = true;
    } else if (a == "--name") {
      if (!value(out.name)) return false;
      if (out.name.empty()) {
        err = "option --name needs a name, not an empty word";
        return false;
      }
    } else if (a == "--log-dir") {
      if (!nonempty(out.log_dir)) return false;
    } else if (a == "--log") {
      if (!nonempty(out.log_file)) return false;
    } else if (a == "--secret-file") {
      if (!nonempty(out.secret_file)) return false;
    } else if (a == "--script") {
      if (!nonempty(out.script)) return false;
    } else if (a == "--listen") {
      if (!endpoint(out.listen)) return false;
      listen_given = true;
    } else if (a == "--max-connections") {
      std::string text;
      if (!value(text)) return false;
      char* end = nullptr;
      unsigned long long n = std::strtoull(text.c_str(), &end, 10);
      if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || *end != '\0' || n < 1 ||
          n > 1000000) {
        err = "--max-connections expects a whole number from 1 to 1000000, not \"" + text + "\"";
        return false;
      }
      out.max_connections = static_cast<std::size_t>(n);
    } else if (a == "--frame-timeout") {
      std::string text;
      if (!value(text)) return false;
      char* end = nullptr;
      double v = std::strtod(text.c_str(), &end);
      if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || *end != '\0' || !(v > 0) ||
          v > 86400) {
        err = "--frame-timeout expects seconds above 0 and at most 86400, not \"" + text + "\"";
        return false;
      }
      out.frame_timeout = v;
    } else if (a == "--daemon") {
      appcom::Endpoint d;
      if (!endpoint(d)) return false;
      out.daemon = d;
    } else {
      err = "unknown argument \"" + std::string(argv[i]) + "\"";
      return false;
    }
    if (inline_value) {
      err = "option " + a + " takes no value";
      return false;
    }
  }
  if (out.help || out.version) return true;
  if (out.script.empty() && out.name.empty()) {
    err = "--name NAME is required (or --script FILE)";
    return false;
  }
  // (--listen HOST:0, a port of the system's choice, used to pass unnoticed.)
  if (!out.script.empty() && (out.daemon || listen_given)) {
    err = "--script runs with no network: --daemon and --listen do not apply";
    return false;
  }
  for (const char* served : {"--max-connections", "--frame-timeout", "--secret-file"})
    if (!out.script.empty() && given(served)) {
      err = std::string("--script runs with no network: ") + served + " does not apply";
      return false;
    }
  std::string unresolved;
  if (out.script.empty() && out.secret_file.empty() && !appcom::is_loopback_host(out.listen.host, &unresolved)) {
    // A mistyped name is not a reason to ask for a secret.
    if (!unresolved.empty()) {
      err = "cannot listen on " + appcom::format_endpoint(out.listen.host, out.listen.port) + ": " + unresolved;
      return false;
    }
    err = "listening on " + appcom::format_endpoint(out.listen.host, out.listen.port) +
          ", beyond loopback, needs --secret-file FILE: every connection must then prove it holds the secret";
    return false;
  }
  if (out.script.empty() && out.keep_going) {
    err = "--keep-going applies only to --script";
    return false;
  }
  // A served registry is found by its name through asnd, so it takes asnd's rule; a script's
  // name only names its log files.
  if (std::string why; out.script.empty() && !appcom::valid_registry_name(out.name, why)) {
    err = "bad registry name \"" + out.name + "\": " + why;
    return false;
  }
  // A script's name may be anything FILE's base name may be: its logs stay in the log folder.
  if (out.name.find('/') != std::string::npos) {
    err = "--name \"" + out.name + "\": a script's NAME names its logs in the log folder, so it "
          "may not contain '/' (--log-dir says where the logs go)";
    return false;
  }
  return true;
}

}  // namespace asn::reg
