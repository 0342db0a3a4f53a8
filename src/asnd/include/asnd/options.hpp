// asnd's command line.
#pragma once

#include <cstddef>
#include <string>

namespace asnd {

struct Options {
  enum class Action { run, help, version, bad };
  Action action = Action::run;
  std::string error;  // for Action::bad

  std::string listen = "127.0.0.1:9500";
  bool foreground = false;
  std::string log_file;       // empty: stderr (nowhere once daemonized)
  std::string log_level = "info";
  std::string pidfile;
  std::string config;
  std::string asnr;           // empty: the asnr beside the asnd executable
  std::string log_dir;        // empty: leave ASN_LOG_DIR as inherited
  double spawn_timeout = 10;  // seconds
  double info_timeout = 5;
  double frame_timeout = 10;         // seconds a peer may stay mid-frame
  std::size_t max_connections = 1024;
  std::size_t max_registries = 256;  // live or being started at once
  std::string secret_file;           // required to listen beyond loopback
};

// Options may be given as "--opt VALUE" or "--opt=VALUE".
Options parse_options(int argc, char** argv);
const char* usage();

}  // namespace asnd
