// asnd's configuration file: which host each registry is spawned on, and the
// command that spawns a registry on a host. docs/asnd.md gives the format:
//
//   registry PATTERN on HOST     names matching PATTERN run on HOST
//   spawn HOST|* CMD ARG...      how to start a registry there ({name}, ...)
//   advertise HOST               the host remote registries call asnd back at
#pragma once

#include <map>
#include <string>
#include <vector>

namespace asnd {

// The host that means "this machine": registries are started with execv of
// the asnr executable, no template, unless a "spawn local" line gives one.
inline constexpr const char* kLocalHost = "local";

struct Placement {
  std::string pattern;  // glob over registry names (*, ?, [...])
  std::string host;
  int line = 0;
};

struct Config {
  std::vector<Placement> placements;                        // first match wins
  std::map<std::string, std::vector<std::string>> spawns;   // host (or "*") -> template
  std::string advertise;                                    // empty: decided at run time

  // The host registry `name` is spawned on: the first matching placement, else local.
  std::string host_for(const std::string& name) const;
  // The template for host: its own "spawn" line, else "spawn *", else the
  // default (ssh). Empty for the local host without a "spawn local" line.
  std::vector<std::string> template_for(const std::string& host) const;
  // The first host (or "*") whose template passes {secret-file}, the default
  // template included for hosts that take it; "" if none does.
  std::string host_passing_secret_file() const;
};

// `ssh {host} asnr --name {name} --daemon {daemon} --listen 0.0.0.0:0 --secret-file {secret-file}`
std::vector<std::string> default_remote_template();

// Parses the text of a configuration file; source names it in errors
// ("FILE:LINE: ..."). On failure returns false and sets err.
bool parse_config(const std::string& text, const std::string& source, Config& out, std::string& err);
bool load_config(const std::string& path, Config& out, std::string& err);

// Values of the placeholders a template may use.
struct SpawnVars {
  std::string name, host, daemon, daemon_host, daemon_port, asnr, log_dir, secret_file;
};

// Replaces every {placeholder} in every word of tmpl.
std::vector<std::string> expand_template(const std::vector<std::string>& tmpl, const SpawnVars& v);

// Checks that every {...} in word is a known placeholder; else sets err.
bool check_placeholders(const std::string& word, std::string& err);

}  // namespace asnd
