// A line format small enough to read at a glance: one directive per line,
// words split at blanks, "double quotes" to keep blanks inside a word, '#'
// starting a comment. Templates are argument vectors, never shell strings.
#include "asnd/config.hpp"

#include <fnmatch.h>

#include <cstring>
#include <sstream>

#include "appcom/text_file.hpp"
#include "asnd/names.hpp"

namespace asnd {
namespace {

const char* const kPlaceholders[] = {"name", "host", "daemon", "daemon-host", "daemon-port", "asnr", "log-dir", "secret-file"};

bool split_words(const std::string& line, std::vector<std::string>& words, std::string& err) {
  std::size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') break;
    std::string word;
    bool quoted = false;
    while (i < line.size() && (quoted || (line[i] != ' ' && line[i] != '\t' && line[i] != '\r'))) {
      if (line[i] == '"') {
        quoted = !quoted;
      } else {
        word += line[i];
      }
      ++i;
    }
    if (quoted) {
      err = "unmatched double quote";
      return false;
    }
    words.push_back(word);
  }
  return true;
}

bool valid_host(const std::string& host) {
  if (host.empty() || host[0] == '-') return false;
  for (unsigned char c : host)
    if (c <= ' ' || c >= 0x7f || c == '{' || c == '}') return false;
  return true;
}

}  // namespace

std::string Config::host_for(const std::string& name) const {
  for (const Placement& p : placements)
    if (fnmatch(p.pattern.c_str(), name.c_str(), 0) == 0) return p.host;
  return kLocalHost;
}

std::vector<std::string> Config::template_for(const std::string& host) const {
  if (auto it = spawns.find(host); it != spawns.end()) return it->second;
  if (host == kLocalHost) return {};
  if (auto it = spawns.find("*"); it != spawns.end()) return it->second;
  return default_remote_template();
}

std::vector<std::string> default_remote_template() {
  // Listening beyond loopback, the registry needs the secret; the other host holds it at the same path.
  return {"ssh", "{host}", "asnr", "--name", "{name}", "--daemon", "{daemon}",
          "--listen", "0.0.0.0:0", "--secret-file", "{secret-file}"};
}

std::string Config::host_passing_secret_file() const {
  auto passes = [](const std::vector<std::string>& tmpl) {
    for (const std::string& word : tmpl)
      if (word.find("{secret-file}") != std::string::npos) return true;
    return false;
  };
  for (const auto& [host, tmpl] : spawns)
    if (passes(tmpl)) return host;
  for (const Placement& p : placements)
    if (passes(template_for(p.host))) return p.host;
  return "";
}

bool check_placeholders(const std::string& word, std::string& err) {
  std::size_t pos = 0;
  while ((pos = word.find('{', pos)) != std::string::npos) {
    std::size_t end = word.find('}', pos);
    if (end == std::string::npos) {
      err = "unmatched '{' in \"" + word + "\"";
      return false;
    }
    std::string key = word.substr(pos + 1, end - pos - 1);
    bool known = false;
    for (const char* k : kPlaceholders) known = known || key == k;
    if (!known) {
      err = "unknown placeholder {" + key +
            "}: use {name}, {host}, {daemon}, {daemon-host}, {daemon-port}, {asnr}, {log-dir} or "
            "{secret-file}";
      return false;
    }
    pos = end + 1;
  }
  if (word.find('}') != std::string::npos && word.find('{') == std::string::npos) {
    err = "unmatched '}' in \"" + word + "\"";
    return false;
  }
  return true;
}

bool parse_config(const std::string& text, const std::string& source, Config& out, std::string& err) {
  Config cfg;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    auto fail = [&](const std::string& why) {
      err = source + ":" + std::to_string(number) + ": " + why;
      return false;
    };
    std::vector<std::string> w;
    std::string why;
    if (!split_words(line, w, why)) return fail(why);
    if (w.empty()) continue;
    if (w[0] == "registry") {
      if (w.size() != 4 || w[2] != "on") return fail("expected \"registry PATTERN on HOST\"");
      if (!valid_host(w[3])) return fail("bad host \"" + printable(w[3]) + "\"");
      cfg.placements.push_back({w[1], w[3], number});
    } else if (w[0] == "spawn") {
      if (w.size() < 3) return fail("expected \"spawn HOST COMMAND ARG...\"");
      if (w[1] != "*" && !valid_host(w[1])) return fail("bad host \"" + printable(w[1]) + "\"");
      std::vector<std::string> tmpl(w.begin() + 2, w.end());
      for (const std::string& word : tmpl)
        if (!check_placeholders(word, why)) return fail(why);
      if (tmpl[0].empty()) return fail("the command of a spawn line cannot be empty");
      if (cfg.spawns.count(w[1])) return fail("a second spawn line for host " + w[1]);
      cfg.spawns[w[1]] = tmpl;
    } else if (w[0] == "advertise") {
      if (w.size() != 2 || !valid_host(w[1])) return fail("expected \"advertise HOST\"");
      cfg.advertise = w[1];
    } else {
      return fail("unknown directive \"" + printable(w[0], 40) +
                  "\": expected registry, spawn or advertise");
    }
  }
  out = std::move(cfg);
  return true;
}

bool load_config(const std::string& path, Config& out, std::string& err) {
  std::string text, why;
  if (!appcom::read_text_file(path, text, why)) {
    err = "cannot read config file " + path + ": " + why;
    return false;
  }
  return parse_config(text, path, out, err);
}

std::vector<std::string> expand_template(const std::vector<std::string>& tmpl, const SpawnVars& v) {
  const std::pair<const char*, const std::string*> vars[] = {
      {"{name}", &v.name},     {"{host}", &v.host}, {"{daemon}", &v.daemon},   {"{daemon-host}", &v.daemon_host},
      {"{daemon-port}", &v.daemon_port}, {"{asnr}", &v.asnr}, {"{log-dir}", &v.log_dir},
      {"{secret-file}", &v.secret_file}};
  std::vector<std::string> argv;
  for (const std::string& word : tmpl) {
    std::string out;
    std::size_t i = 0;
    while (i < word.size()) {
      bool replaced = false;
      if (word[i] == '{') {
        for (auto& [key, value] : vars) {
          std::size_t n = std::strlen(key);
          if (word.compare(i, n, key) == 0) {
            out += *value;
            i += n;
            replaced = true;
            break;
          }
        }
      }
      if (!replaced) out += word[i++];
    }
    argv.push_back(out);
  }
  return argv;
}

}  // namespace asnd
