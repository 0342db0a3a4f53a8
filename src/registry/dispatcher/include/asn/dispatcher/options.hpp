// asnr's command line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "appcom/endpoint.hpp"

namespace asn::reg {

struct Options {
  std::string name;
  appcom::Endpoint listen{"127.0.0.1", 0};
  std::optional<appcom::Endpoint> daemon;
  std::string log_dir;   // default: $ASN_LOG_DIR, else ./asn-logs
  std::string log_file;  // process log; empty = stderr
  std::string script;
  std::string secret_file;  // required to listen beyond loopback
  bool keep_going = false;
  std::size_t max_connections = 1024;  // agents' connections at once
  double frame_timeout = 10;           // seconds a peer may stay mid-frame
  bool help = false;
  bool version = false;
};

// False with err set (a usage error: exit status 2) when argv is wrong.
bool parse_options(int argc, char** argv, Options& out, std::string& err);

extern const char kUsage[];
extern const char kHelp[];  // what --help adds after kUsage

}  // namespace asn::reg
