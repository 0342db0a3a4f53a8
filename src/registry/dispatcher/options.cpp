#include "asn/dispatcher/options.hpp"

#include <cstdlib>
#include <cstring>

#include "appcom/secret.hpp"

namespace asn::reg {

const char kUsage[] =
    "usage: asnr --name NAME [--listen HOST:PORT] [--daemon HOST:PORT] [--log-dir DIR] [--log FILE]\n"
    "            [--max-connections N] [--frame-timeout SECS] [--secret-file FILE]\n"
    "       asnr --script FILE [--name NAME] [--keep-going] [--log-dir DIR] [--log FILE]\n"
    "       asnr --help | --version\n";

bool parse_options(int argc, char** argv, Options& out, std::string& err) {
  const char* env = std::getenv("ASN_LOG_DIR");
  out.log_dir = env && *env ? env : "./asn-logs";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= argc) {
        err = "option " + a + " needs a value";
        return false;
      }
      dst = argv[++i];
      return true;
    };
    auto endpoint = [&](appcom::Endpoint& dst) {
      std::string text;
      if (!value(text)) return false;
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
    } else if (a == "--log-dir") {
      if (!value(out.log_dir)) return false;
    } else if (a == "--log") {
      if (!value(out.log_file)) return false;
    } else if (a == "--secret-file") {
      if (!value(out.secret_file)) return false;
    } else if (a == "--script") {
      if (!value(out.script)) return false;
    } else if (a == "--listen") {
      if (!endpoint(out.listen)) return false;
    } else if (a == "--max-connections") {
      std::string text;
      if (!value(text)) return false;
      char* end = nullptr;
      unsigned long long n = std::strtoull(text.c_str(), &end, 10);
      if (text.empty() || text[0] == '-' || *end != '\0' || n < 1 || n > 1000000) {
        err = "--max-connections expects a whole number from 1 to 1000000, not \"" + text + "\"";
        return false;
      }
      out.max_connections = static_cast<std::size_t>(n);
    } else if (a == "--frame-timeout") {
      std::string text;
      if (!value(text)) return false;
      char* end = nullptr;
      double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(v > 0) || v > 86400) {
        err = "--frame-timeout expects seconds above 0 and at most 86400, not \"" + text + "\"";
        return false;
      }
      out.frame_timeout = v;
    } else if (a == "--daemon") {
      appcom::Endpoint d;
      if (!endpoint(d)) return false;
      out.daemon = d;
    } else {
      err = "unknown argument \"" + a + "\"";
      return false;
    }
  }
  if (out.help || out.version) return true;
  if (out.script.empty() && out.name.empty()) {
    err = "--name NAME is required (or --script FILE)";
    return false;
  }
  if (!out.script.empty() && (out.daemon || out.listen.port != 0)) {
    err = "--script runs with no network: --daemon and --listen do not apply";
    return false;
  }
  if (out.script.empty() && out.secret_file.empty() && !appcom::is_loopback_host(out.listen.host)) {
    err = "listening on " + appcom::format_endpoint(out.listen.host, out.listen.port) +
          ", beyond loopback, needs --secret-file FILE: every connection must then prove it holds the secret";
    return false;
  }
  if (out.script.empty() && out.keep_going) {
    err = "--keep-going applies only to --script";
    return false;
  }
  if (!out.name.empty() && out.name.find_first_of(" \t\n/{}\\") != std::string::npos) {
    err = "registry name \"" + out.name + "\" may not contain spaces, braces, slashes or backslashes";
    return false;
  }
  return true;
}

}  // namespace asn::reg
